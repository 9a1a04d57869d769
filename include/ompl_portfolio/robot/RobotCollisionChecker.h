// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include "ompl_portfolio/robot/RobotModel.h"

#include <Eigen/Geometry>
#include <fcl/geometry/collision_geometry.h>

#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace ompl_portfolio::robot
{
    /// Collision test of a robot configuration against itself and a static scene of primitives:
    /// a per-shape axis-aligned bounding box pre-test, then GJK from libccd (FCL's default narrow
    /// phase, called directly with our support functions because fcl::collide allocates per pair).
    /// The tests cross-check it against plain fcl::collide on random configurations.
    ///
    /// Self-collision skips: adjacent links (a link and its nearest ancestor that has geometry),
    /// the pairs given as disabled (an SRDF's `<disable_collisions>`), and links that no moving
    /// joint separates (they form one rigid body, so their relation never changes).
    ///
    /// `inCollision` is const and thread-safe: the scratch space (link poses, shape boxes, the FCL
    /// result) is per thread and reused, so a check allocates nothing once a thread has warmed up.
    class RobotCollisionChecker
    {
    public:
        /// `obstacles`: scene primitives, `origin` = pose in the robot's root frame.
        /// `movingJoints`: joint indices that may change between checks (a planning group); empty
        /// means every movable joint. Unknown link names in `disabledPairs` throw.
        RobotCollisionChecker(RobotModel model,
                              const std::vector<std::pair<std::string, std::string>> &disabledPairs,
                              const std::vector<CollisionShape> &obstacles,
                              const std::vector<int> &movingJoints = {});

        /// True when the configuration (one value per model joint) is in self- or scene collision.
        bool inCollision(const double *jointValues) const;
        bool inCollision(const std::vector<double> &jointValues) const;

        /// The link pairs tested for self-collision (link indices, first < second).
        std::vector<std::pair<int, int>> selfCheckedLinkPairs() const;

        const RobotModel &model() const { return model_; }
        std::size_t obstacleCount() const { return obstacles_.size(); }

        /// FCL geometry of a primitive (for FCL users, e.g. the brute-force cross-check in the tests).
        static std::shared_ptr<fcl::CollisionGeometryd> makeGeometry(const CollisionShape &shape);
        /// Half extents, in the shape frame, of the primitive's bounding box.
        static Eigen::Vector3d halfExtents(const CollisionShape &shape);

    private:
        struct RobotShape
        {
            int link;
            CollisionShape::Kind kind;
            Eigen::Isometry3d origin; ///< in the link frame
            Eigen::Vector3d half;     ///< halfExtents() of the shape
        };
        struct SceneShape
        {
            CollisionShape::Kind kind;
            Eigen::Isometry3d pose;
            Eigen::Vector3d half;
            Eigen::AlignedBox3d box; ///< world bounding box
        };

        RobotModel model_;
        std::vector<RobotShape> shapes_;
        std::vector<SceneShape> obstacles_;
        std::vector<std::pair<int, int>> selfShapePairs_; ///< indices into shapes_
    };
} // namespace ompl_portfolio::robot
