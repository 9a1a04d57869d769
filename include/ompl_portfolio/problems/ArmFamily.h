// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include "ompl_portfolio/geometry/OctreeCollisionModel.h"
#include "ompl_portfolio/problems/Problem.h"
#include "ompl_portfolio/robot/ArmSceneProvider.h"
#include "ompl_portfolio/robot/PlanningGroup.h"
#include "ompl_portfolio/robot/RobotModel.h"
#include "ompl_portfolio/robot/RobotSelfFilter.h"
#include "ompl_portfolio/robot/SemanticDescription.h"
#include "ompl_portfolio/scene/DepthCamera.h"
#include "ompl_portfolio/scene/OctomapSceneProvider.h"

#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace ompl_portfolio
{
    /// A robot description as an arm problem names it: URDF and SRDF paths as written in the
    /// problem line (absolute, or relative to a robot folder: see resolveRobotFile), read once
    /// per process and shared.
    struct ArmRobot
    {
        std::string urdf; ///< as written in the problem line
        std::string srdf;
        robot::RobotModel model;
        robot::SemanticDescription semantics;

        /// The robot of these two files; equal paths give the same object. Throws Error naming a
        /// file that cannot be found or read.
        static std::shared_ptr<const ArmRobot> load(const std::string &urdf, const std::string &srdf);
    };

    /// Where a robot file named in a problem line is: an absolute path as is; a relative one in
    /// the current directory, then in each folder of $OMPL_PORTFOLIO_ROBOT_PATH (':'-separated),
    /// then in the shipped data/robots/ of this source tree. Throws Error listing the places
    /// tried.
    std::string resolveRobotFile(const std::string &path);

    /// Family "arm": a robot arm (URDF + SRDF) planning in the joint space of one group among
    /// obstacles (box, cylinder, sphere, triangle mesh; poses in the robot's root frame), from a
    /// start to a goal joint vector. Joints outside the group keep `baseValues` (default: zero
    /// clamped into the limits). The scene is the paper's 3D workspace graph input: the obstacles
    /// and the robot's links at the start (ArmSceneProvider).
    ///
    /// `allowedCollisions` (a MoveIt allowed collision matrix, as armProblemFromMoveIt reads it):
    /// name pairs whose contact is not checked, a link with a link (a self-collision pair on top
    /// of the SRDF's disabled ones) or a link with an obstacle (every obstacle of that name).
    class ArmFamilyProblem final : public Problem
    {
    public:
        /// Throws Error for an empty id, an unknown group or joint, start/goal of the wrong size
        /// or outside the joint limits, an allowed pair whose first name is not a link or whose
        /// second is neither a link nor an obstacle.
        ArmFamilyProblem(std::string id, std::shared_ptr<const ArmRobot> robot, std::string group,
                         std::vector<std::pair<std::string, double>> baseValues,
                         std::vector<ArmObstacle> obstacles, std::vector<double> start,
                         std::vector<double> goal, std::optional<double> longestValidSegmentFraction = {},
                         std::string generatorJson = "{}",
                         std::vector<std::pair<std::string, std::string>> allowedCollisions = {});

        static constexpr const char *kFamily = "arm";

        const std::string &id() const override { return id_; }
        const std::string &family() const override { return family_; }
        Scene scene() const override;
        PlanningContext planningContext() const override;
        SceneProviderPtr sceneProvider() const override;
        std::string toJsonLine() const override;

        const ArmRobot &robot() const { return *robot_; }
        const robot::PlanningGroup &group() const { return group_; }
        const std::vector<std::pair<std::string, double>> &baseValues() const { return baseValues_; }
        const std::vector<ArmObstacle> &obstacles() const { return obstacles_; }
        const std::vector<double> &start() const { return start_; }
        const std::vector<double> &goal() const { return goal_; }
        /// (link, link or obstacle) name pairs not checked; see the class comment.
        const std::vector<std::pair<std::string, std::string>> &allowedCollisions() const
        {
            return allowedCollisions_;
        }
        /// Field `generator` of the line (a JSON object, compact).
        const std::string &generatorJson() const { return generatorJson_; }

        /// One value per model joint: the base values with `groupValues` scattered in.
        std::vector<double> fullConfiguration(const std::vector<double> &groupValues) const;

        /// As planningContext(), the links checked against `octree` (in the robot's root frame;
        /// only occupied voxels collide) instead of the problem's primitive obstacles, or beside
        /// them with `keepObstacles`. Self-collision is checked as always. describeCollision
        /// names an octree contact "LINK and octree". Throws Error for a null octree.
        PlanningContext octreePlanningContext(std::shared_ptr<const OctreeCollisionModel> octree,
                                              bool keepObstacles = false) const;

        /// What a portfolio sees when the problem is planned against `world`: the world's
        /// segmented obstacles and the robot's links at the start (an OctomapSceneProvider over
        /// this problem's ArmSceneProvider without its obstacles); with `keepObstacles` (the
        /// match of octreePlanningContext's) the problem's own obstacles go before the world's.
        /// Throws Error for a null world.
        std::shared_ptr<OctomapSceneProvider>
        octomapSceneProvider(std::shared_ptr<const OctreeWorld> world, bool keepObstacles = false) const;

        /// Parses a problem line of this family; throws Error naming the field.
        static std::shared_ptr<const ArmFamilyProblem> fromJsonLine(const std::string &line);

    private:
        PlanningContext makeContext(const std::vector<ArmObstacle> &obstacles,
                                    std::shared_ptr<const OctreeCollisionModel> octree) const;

        std::string id_;
        std::string family_{kFamily};
        std::shared_ptr<const ArmRobot> robot_;
        robot::PlanningGroup group_;
        std::vector<std::pair<std::string, double>> baseValues_;
        std::vector<double> base_; ///< one value per model joint
        std::vector<ArmObstacle> obstacles_;
        std::vector<double> start_, goal_;
        std::optional<double> longestValidSegmentFraction_;
        std::string generatorJson_;
        std::vector<std::pair<std::string, std::string>> allowedCollisions_;
    };

    /// The obstacles of an arm problem as a depth sensor sees them, for planning from sensor data
    /// alone: its scene's obstacles scanned by senseScene (the robot's links are not in the
    /// simulated images), the points within `selfFilterPadding` of the robot at the start removed
    /// (removeRobotPoints: what it stands on), inserted into an octree of `resolution`
    /// (octreeFromScans) and segmented (makeOctreeWorld). Use with octreePlanningContext (its
    /// `collision`) and octomapSceneProvider. Errors as those.
    std::shared_ptr<const OctreeWorld>
    senseArmWorld(const ArmFamilyProblem &problem, const SensingParameters &sensing, double resolution,
                  double selfFilterPadding = robot::kDefaultSelfFilterPadding,
                  const SegmentationParameters &segmentation = {});

    /// What an arm configuration collides with: "LINK and OBSTACLE" or "LINK and LINK" (self
    /// collision) for the first colliding pair found by FCL, "" when collision-free; the pairs of
    /// `allowedCollisions` (as ArmFamilyProblem's) are not contacts. For error messages and tests,
    /// not for planning (it allocates).
    std::string
    describeArmCollision(const ArmRobot &robot, const std::vector<int> &movingJoints,
                         const std::vector<ArmObstacle> &obstacles, const std::vector<double> &full,
                         const std::vector<std::pair<std::string, std::string>> &allowedCollisions = {});
} // namespace ompl_portfolio
