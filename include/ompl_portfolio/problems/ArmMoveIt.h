// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include "ompl_portfolio/problems/ArmFamily.h"

#include <memory>
#include <string>
#include <vector>

namespace ompl_portfolio
{
    /// One arm problem from the files a MoveIt user already has: the robot (URDF + SRDF, paths as
    /// ArmRobot::load takes them), a `moveit_msgs/PlanningScene` YAML file and a
    /// `moveit_msgs/MotionPlanRequest` YAML file (robot/MoveItYaml.h). An empty `sceneYaml` is no
    /// planning scene: no obstacles, no robot state (for a problem whose world is an octree).
    ///
    /// - group: the request's `group_name` (an SRDF group).
    /// - start: the request's `start_state.joint_state` by joint name; a group joint it does not
    ///   name comes from the scene's `robot_state.joint_state`. Named joints outside the group
    ///   (scene first, request overriding) become the problem's base values.
    /// - goal: `goal_constraints[0].joint_constraints` by joint name; every group joint needed.
    /// - obstacles: every primitive of every collision object, named "ID" (one shape) or
    ///   "ID/INDEX" (several), posed in the scene frame (taken to be the robot's root frame).
    ///
    /// The allowed collision matrix cannot be applied (an arm problem's self-collision pairs are
    /// its SRDF's; obstacles are always checked): its entries are named in a warning. Warnings of
    /// both readers and of this function (joints the robot does not have, ignored ACM entries)
    /// are appended to `warnings` when given. Throws Error with one line naming the file and
    /// field: an unknown group, a group joint with no start or goal value, a mesh object (arm
    /// problems hold primitive obstacles only), values outside the joint limits.
    std::shared_ptr<const ArmFamilyProblem>
    armProblemFromMoveIt(const std::string &id, const std::string &urdf, const std::string &srdf,
                         const std::string &sceneYaml, const std::string &requestYaml,
                         std::vector<std::string> *warnings = nullptr);
} // namespace ompl_portfolio
