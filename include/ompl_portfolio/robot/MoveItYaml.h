// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include "ompl_portfolio/robot/RobotModel.h"

#include <string>
#include <utility>
#include <vector>

namespace ompl_portfolio::robot
{
    /// A `moveit_msgs/CollisionObject` as the collision checker sees it.
    struct MoveItCollisionObject
    {
        std::string id;
        /// Primitives and meshes; each `origin` is the pose in the scene frame (the object `pose`,
        /// when given, composed with the primitive or mesh pose). A cone is its bounding cylinder.
        std::vector<CollisionShape> shapes;
    };

    /// What this project reads of a `moveit_msgs/PlanningScene` YAML file.
    struct MoveItPlanningScene
    {
        std::string name, robotModelName;
        std::vector<std::pair<std::string, double>> jointPositions;         ///< robot_state.joint_state
        std::vector<MoveItCollisionObject> objects;                         ///< world.collision_objects (ADD)
        std::vector<std::pair<std::string, std::string>> allowedCollisions; ///< ACM entries that are true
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

    /// What this project reads of a `moveit_msgs/MotionPlanRequest` YAML file: a joint-space query.
    struct MotionPlanRequest
    {
        std::string groupName, plannerId;
        double allowedPlanningTime = 0.0;                        ///< s; 0 when absent
        std::vector<std::pair<std::string, double>> startJoints; ///< start_state.joint_state
        std::vector<std::pair<std::string, double>> goalJoints;  ///< goal_constraints[0].joint_constraints
        std::vector<std::string> warnings;                       ///< as MoveItPlanningScene::warnings
    };

    /// Reads a MotionPlanRequest YAML file; errors and warnings as readPlanningSceneYaml. The goal
    /// is the first goal constraint's joint_constraints (their positions; tolerances are ignored
    /// with a warning). A goal with position or orientation constraints throws ("pose goals are
    /// not supported yet; give joint_constraints").
    MotionPlanRequest readMotionPlanRequestYaml(const std::string &path);

    /// The same from text; `source` names it in errors and warnings.
    MotionPlanRequest motionPlanRequestFromYaml(const std::string &text, const std::string &source);
} // namespace ompl_portfolio::robot
