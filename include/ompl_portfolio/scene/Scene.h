// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <Eigen/Geometry>

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace fcl
{
    template <typename S> class CollisionGeometry;
}

namespace ompl_portfolio
{
    /// What a workspace object is to the planning problem. These are the node types of the
    /// workspace graph: 2D problems use Obstacle / StartPose / GoalPose (the moving body at its
    /// start and goal), arm problems use Obstacle / ActiveLink / InactiveLink.
    enum class ObjectKind
    {
        Obstacle,
        StartPose,
        GoalPose,
        ActiveLink,
        InactiveLink
    };

    /// Stable lower-case names ("obstacle", "start", "goal", "active_link", "inactive_link").
    const char *toString(ObjectKind kind);
    /// Inverse of toString; throws Error for an unknown name.
    ObjectKind objectKindFromString(const std::string &name);

    /// Rigid pose in the workspace frame. Planar poses live in z = 0 with a rotation about z.
    struct Pose
    {
        Eigen::Vector3d position{Eigen::Vector3d::Zero()};
        Eigen::Quaterniond orientation{Eigen::Quaterniond::Identity()};

        static Pose planar(double x, double y, double theta);
        /// Rotation about z in (-pi, pi] (exact for planar poses).
        double yaw() const;
        Eigen::Isometry3d isometry() const;
    };

    /// How an object's collision geometry is represented.
    enum class ShapeKind
    {
        Box,    ///< a box of size `extents` centred at the pose (no `geometry` needed)
        Mesh,   ///< triangle mesh (FCL BVH) in `geometry`
        OcTree, ///< OctoMap occupancy tree (FCL OcTree) in `geometry`
        Other   ///< any other FCL shape in `geometry`
    };

    /// One object of the workspace: an obstacle, the moving body at a pose, or a robot link.
    struct WorkspaceObject
    {
        std::string name;
        ObjectKind kind{ObjectKind::Obstacle};
        Pose pose;
        /// Size of the object's bounding box along its own axes (full lengths, not halves).
        /// For planar objects extents.z() is 0.
        Eigen::Vector3d extents{Eigen::Vector3d::Zero()};
        ShapeKind shape{ShapeKind::Box};
        /// Collision geometry in the object's frame; may be null for ShapeKind::Box.
        std::shared_ptr<const fcl::CollisionGeometry<double>> geometry;
    };

    /// The robot of an arm problem and where its planning group starts and ends. The workspace
    /// objects show the links at the start only (the paper's graph); the joint vectors feed the
    /// network's joint branch and the end-effector points the hand-made arm features.
    struct RobotQuery
    {
        std::string robot; ///< the URDF's robot name: models are registered per robot
        std::string group;
        std::vector<double> start, goal; ///< group joint values, in group order
        /// Origin of the group's last moving link at start and goal, in the workspace frame.
        Eigen::Vector3d startTip{Eigen::Vector3d::Zero()}, goalTip{Eigen::Vector3d::Zero()};
    };

    /// A set of workspace objects inside axis-aligned workspace bounds.
    struct Scene
    {
        /// 2 for planar scenes (z ignored), 3 otherwise.
        int dimension{2};
        Eigen::AlignedBox3d bounds;
        std::vector<WorkspaceObject> objects;
        /// Set for arm problems (a scene of a robot's links and obstacles), empty otherwise.
        std::optional<RobotQuery> robot;

        std::size_t count(ObjectKind kind) const;
    };

    /// What kind of scene a model must have been trained on to fit this one: "planar",
    /// "spatial" (a rigid body in 3D) or "arm:ROBOT" (the robot's name).
    std::string sceneKind(const Scene &scene);

    /// Content fingerprint of a scene (FNV-1a over the dimension, bounds and every object's
    /// kind, pose, extents and shape kind, in order, then an arm's robot, group, joint vectors
    /// and end-effector points; names and FCL geometry are not hashed).
    /// Equal scenes hash equally on every platform; it identifies a problem to label-keyed
    /// predictors such as the oracle.
    std::uint64_t sceneFingerprint(const Scene &scene);
} // namespace ompl_portfolio
