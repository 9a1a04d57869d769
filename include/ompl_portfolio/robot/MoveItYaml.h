// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include "ompl_portfolio/robot/RobotModel.h"

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace ompl_portfolio::robot
{
    /// A `moveit_msgs/CollisionObject` as the collision checker sees it.
    struct MoveItCollisionObject
    {
        std::string id;
        /// `header.frame_id`: the frame the poses are given in ("" when absent).
        std::string frameId;
        /// Where the object is in the file, e.g. "world.collision_objects[2]" (for messages).
        std::string field;
        /// Primitives and meshes; each `origin` is the pose in frame `frameId` (the object `pose`,
        /// when given, composed with the primitive or mesh pose). A cone is its bounding cylinder.
        std::vector<CollisionShape> shapes;
    };

    /// A `moveit_msgs/AllowedCollisionMatrix` as MoveIt's collision_detection::AllowedCollisionMatrix
    /// reads it: entry (i, k) is set from row i, then from row k (so for i < k row k's value holds,
    /// in both directions), and per-name default entries hold for pairs without an entry.
    struct MoveItAllowedCollisions
    {
        std::vector<std::string> entryNames;                ///< entry_names, each once
        std::vector<std::vector<bool>> entries;             ///< symmetric, resolved as above
        std::vector<std::pair<std::string, bool>> defaults; ///< default_entry_names / _values

        /// MoveIt's AllowedCollisionMatrix::getAllowedCollision for two names: the entry when
        /// both are entry names; else the default entries (one name's alone, or both: allowed
        /// only when both are); false when neither has one.
        bool allows(const std::string &a, const std::string &b) const;
        /// Every name the matrix mentions (entries and defaults), sorted, each once.
        std::vector<std::string> names() const;
    };

    /// What this project reads of a `moveit_msgs/PlanningScene` YAML file.
    struct MoveItPlanningScene
    {
        std::string name, robotModelName;
        std::vector<std::pair<std::string, double>> jointPositions;         ///< robot_state.joint_state
        std::vector<MoveItCollisionObject> objects;                         ///< world.collision_objects (ADD)
        std::vector<std::pair<std::string, std::string>> allowedCollisions; ///< ACM entries that are true
        MoveItAllowedCollisions allowedCollisionMatrix;                     ///< the whole ACM
        /// Fields read but not used, or not known: "FILE: FIELD.PATH: why". The reader does not log
        /// them; a caller shows them (OMPL_WARN) where a user is listening.
        std::vector<std::string> warnings;
    };

    /// Reads a PlanningScene YAML file (yaml-cpp: block and flow styles, anchors, keys in any
    /// order). Unknown fields are ignored with a warning; a malformed field throws
    /// ompl_portfolio::Error with one line naming the file and the field path, e.g.
    /// `scene.yaml: world.collision_objects[2].primitives[0].dimensions: box needs 3 values, got 2`.
    ///
    /// Kept: joint_state names/positions, collision objects with operation ADD (others are
    /// skipped with a warning) with primitives (box, sphere, cylinder, cone, or the codes 1-4;
    /// dimensions by shape_msgs/SolidPrimitive index: cylinder and cone [height, radius]) and
    /// meshes (vertices as [x, y, z] or {x:, y:, z:}), poses with quaternions x, y, z, w, and the
    /// allowed collision matrix (rows as lists of booleans or `{enabled: [...]}`). Planes, octomaps,
    /// attached objects, multi-DOF joint states and fixed frame transforms are skipped with a warning.
    MoveItPlanningScene readPlanningSceneYaml(const std::string &path);

    /// The same from text; `source` names it in errors and warnings.
    MoveItPlanningScene planningSceneFromYaml(const std::string &text, const std::string &source);

    /// A pose goal for one link: `goal_constraints[0]`'s position constraint and/or orientation
    /// constraint (moveit_msgs/PositionConstraint, OrientationConstraint), as read; turned into a
    /// joint goal by problems/ArmMoveIt (inverse kinematics).
    struct MoveItPoseGoal
    {
        std::string link; ///< link_name (the same in both constraints)
        /// Position: the link's point `targetPointOffset` (link frame) must lie in one of the
        /// `region` shapes (constraint_region.primitives at their primitive_poses, frame
        /// `positionFrame`). Empty region: no position constraint.
        std::string positionFrame;
        Eigen::Vector3d targetPointOffset{Eigen::Vector3d::Zero()};
        std::vector<CollisionShape> region;
        /// Orientation: the link's rotation R with R_target^T R as XYZ Euler angles within
        /// `orientationTolerance` (absolute_x/y/z_axis_tolerance, rad), frame `orientationFrame`.
        bool hasOrientation = false;
        std::string orientationFrame;
        Eigen::Quaterniond orientation{Eigen::Quaterniond::Identity()};
        Eigen::Vector3d orientationTolerance{Eigen::Vector3d::Zero()};
        std::string field; ///< "goal_constraints[0]" (for messages)
    };

    /// What this project reads of a `moveit_msgs/MotionPlanRequest` YAML file: a joint-space query,
    /// or a pose goal for one link.
    struct MotionPlanRequest
    {
        std::string groupName, plannerId;
        double allowedPlanningTime = 0.0;                        ///< s; 0 when absent
        std::vector<std::pair<std::string, double>> startJoints; ///< start_state.joint_state
        std::vector<std::pair<std::string, double>> goalJoints;  ///< goal_constraints[0].joint_constraints
        std::optional<MoveItPoseGoal> poseGoal; ///< or a pose goal (then goalJoints is empty)
        std::vector<std::string> warnings;                       ///< as MoveItPlanningScene::warnings
    };

    /// Reads a MotionPlanRequest YAML file; errors and warnings as readPlanningSceneYaml. The goal
    /// is the first goal constraint's joint_constraints (their positions; tolerances are ignored
    /// with a warning), or its position_constraints / orientation_constraints: at most one of
    /// each, for one link, the region of primitives (meshes in a region are an error), never
    /// together with joint_constraints.
    MotionPlanRequest readMotionPlanRequestYaml(const std::string &path);

    /// The same from text; `source` names it in errors and warnings.
    MotionPlanRequest motionPlanRequestFromYaml(const std::string &text, const std::string &source);
} // namespace ompl_portfolio::robot
