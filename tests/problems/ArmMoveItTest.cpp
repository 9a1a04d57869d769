// SPDX-License-Identifier: BSD-3-Clause
// One arm problem from a URDF + SRDF + MoveIt planning scene + motion plan request.
#include "ompl_portfolio/problems/ArmMoveIt.h"

#include "ompl_portfolio/robot/MoveItYaml.h"
#include "support/ErrorOf.h"
#include "support/TempDirectory.h"

#include <gtest/gtest.h>
#include <ompl/base/goals/GoalState.h>

#include <cmath>
#include <map>

namespace
{
    using namespace ompl_portfolio;
    using test::errorOf;

    const std::string kMoveIt = std::string(OMPL_PORTFOLIO_SOURCE_DIR) + "/data/moveit/";
    const std::string kScene = kMoveIt + "panda_table_scene.yaml";
    const std::string kRequest = kMoveIt + "panda_table_request.yaml";
    const std::string kUrdf = "panda/panda_arm.urdf", kSrdf = "panda/panda_arm.srdf";

    const std::string kRequestHead =
        "group_name: arm\n"
        "start_state:\n"
        "  joint_state:\n"
        "    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, "
        "panda_joint5, panda_joint6, panda_joint7]\n"
        "    position: [0.0, -0.785398, 0.0, -2.356194, 0.0, 1.570796, 0.785398]\n";

    TEST(ArmMoveIt, TheShippedSceneAndRequestAreOneArmProblem)
    {
        std::vector<std::string> warnings;
        const auto problem = armProblemFromMoveIt("table", kUrdf, kSrdf, kScene, kRequest, &warnings);
        EXPECT_EQ(problem->id(), "table");
        EXPECT_EQ(problem->family(), "arm");
        EXPECT_EQ(problem->group().name(), "arm");
        const robot::MotionPlanRequest request = robot::readMotionPlanRequestYaml(kRequest);
        ASSERT_EQ(problem->start().size(), 7u);
        ASSERT_EQ(problem->goal().size(), 7u);
        for (std::size_t i = 0; i < 7; ++i)
        {
            EXPECT_EQ(problem->start()[i], request.startJoints[i].second) << i;
            EXPECT_EQ(problem->goal()[i], request.goalJoints[i].second) << i;
        }

        // The table's three primitives and the two boxes, in the scene frame.
        const std::vector<ArmObstacle> &obstacles = problem->obstacles();
        ASSERT_EQ(obstacles.size(), 5u);
        std::map<std::string, const ArmObstacle *> byName;
        for (const ArmObstacle &o : obstacles)
            byName[o.name] = &o;
        for (const char *name : {"table/0", "table/1", "table/2", "box_left", "box_right"})
            ASSERT_EQ(byName.count(name), 1u) << name;
        const ArmObstacle &top = *byName["table/0"];
        EXPECT_EQ(top.kind, robot::CollisionShape::Kind::Box);
        EXPECT_TRUE(top.size.isApprox(Eigen::Vector3d(0.6, 1.2, 0.04)));
        EXPECT_LT((top.pose.position - Eigen::Vector3d(0.65, 0.0, 0.18)).norm(),
                  1e-12); // object pose composed
        EXPECT_LT((byName["table/2"]->pose.position - Eigen::Vector3d(0.9, -0.55, 0.09)).norm(), 1e-12);
        const ArmObstacle &left = *byName["box_left"];
        EXPECT_LT((left.pose.position - Eigen::Vector3d(0.55, 0.3, 0.3)).norm(), 1e-12);
        EXPECT_NEAR(std::abs(left.pose.orientation.dot(Eigen::Quaterniond(0.9238795, 0, 0, 0.3826834))), 1.0,
                    1e-7);
        EXPECT_TRUE(byName["box_right"]->size.isApprox(Eigen::Vector3d(0.15, 0.1, 0.12)));

        // It plans like any arm problem: start and goal are valid, the straight line between them
        // is not (the boxes are in the way, as the request's comment says).
        const PlanningContext context = problem->planningContext();
        const ompl::base::State *start = context.pdef->getStartState(0);
        const ompl::base::State *goal = context.pdef->getGoal()->as<ompl::base::GoalState>()->getState();
        EXPECT_TRUE(context.si->isValid(start));
        EXPECT_TRUE(context.si->isValid(goal));
        EXPECT_FALSE(context.si->checkMotion(start, goal));
    }

    TEST(ArmMoveIt, MissingStartJointsComeFromTheSceneAndUnknownJointsAreWarnings)
    {
        const test::TempDirectory dir;
        test::writeBytes(dir.file("request.yaml"),
                         "group_name: arm\n"
                         "start_state: {joint_state: {name: [panda_joint1, nope], position: [0.3, 1.0]}}\n"
                         "goal_constraints:\n"
                         "  - joint_constraints:\n"
                         "      - {joint_name: panda_joint1, position: -0.6}\n"
                         "      - {joint_name: panda_joint2, position: 0.6}\n"
                         "      - {joint_name: panda_joint3, position: 0.0}\n"
                         "      - {joint_name: panda_joint4, position: -1.6}\n"
                         "      - {joint_name: panda_joint5, position: 0.0}\n"
                         "      - {joint_name: panda_joint6, position: 2.4}\n"
                         "      - {joint_name: panda_joint7, position: 0.785398}\n");
        std::vector<std::string> warnings;
        const auto problem =
            armProblemFromMoveIt("p", kUrdf, kSrdf, kScene, dir.file("request.yaml"), &warnings);
        EXPECT_EQ(problem->start()[0], 0.3);       // the request's
        EXPECT_EQ(problem->start()[3], -2.356194); // the scene's robot_state
        bool named = false;
        for (const std::string &w : warnings)
            named = named || w.find("has no joint 'nope'") != std::string::npos;
        EXPECT_TRUE(named);
    }

    TEST(ArmMoveIt, ErrorsNameTheFileAndField)
    {
        const test::TempDirectory dir;
        const std::string request = dir.file("request.yaml"), scene = dir.file("scene.yaml");

        test::writeBytes(request, "group_name: hand\n" + kRequestHead.substr(kRequestHead.find('\n') + 1) +
                                      "goal_constraints: [{joint_constraints: [{joint_name: panda_joint1, "
                                      "position: 0.1}]}]\n");
        const std::string group = errorOf([&] { armProblemFromMoveIt("p", kUrdf, kSrdf, kScene, request); });
        EXPECT_EQ(group.find(request + ": group_name: 'hand' is not a group of " + kSrdf + " (groups: "), 0u)
            << group;

        test::writeBytes(request, kRequestHead + "goal_constraints:\n  - joint_constraints:\n"
                                                 "      - {joint_name: panda_joint1, position: 0.1}\n"
                                                 "      - {joint_name: panda_joint2, position: 0.1}\n");
        const std::string goal = errorOf([&] { armProblemFromMoveIt("p", kUrdf, kSrdf, kScene, request); });
        EXPECT_EQ(goal, request +
                            ": goal_constraints[0].joint_constraints: no position for group 'arm' joints "
                            "'panda_joint3', 'panda_joint4', 'panda_joint5', 'panda_joint6', 'panda_joint7'");

        test::writeBytes(scene, "world:\n  collision_objects:\n    - id: bowl\n      meshes:\n"
                                "        - vertices: [[0, 0, 0], [1, 0, 0], [0, 1, 0]]\n"
                                "          triangles: [{vertex_indices: [0, 1, 2]}]\n"
                                "      mesh_poses: [{position: [1, 0, 0], orientation: [0, 0, 0, 1]}]\n"
                                "      operation: ADD\n");
        const std::string mesh = errorOf([&] { armProblemFromMoveIt("p", kUrdf, kSrdf, scene, kRequest); });
        EXPECT_EQ(mesh, scene + ": world.collision_objects: object 'bowl' has a mesh; arm problems hold "
                                "primitive obstacles only (box, cylinder, sphere)");
        for (const std::string &message : {group, goal, mesh})
            EXPECT_EQ(message.find('\n'), std::string::npos) << message;
    }

    TEST(ArmMoveIt, AllowedCollisionEntriesAreNamedInAWarning)
    {
        const test::TempDirectory dir;
        const std::string scene = dir.file("scene.yaml");
        test::writeBytes(scene,
                         "world:\n  collision_objects:\n    - id: b\n      primitives: [{type: sphere, "
                         "dimensions: [0.05]}]\n      primitive_poses: [{position: [2, 0, 0], orientation: "
                         "[0, 0, 0, 1]}]\n      operation: ADD\n"
                         "allowed_collision_matrix:\n  entry_names: [panda_link0, b]\n"
                         "  entry_values:\n    - enabled: [false, true]\n    - enabled: [true, false]\n");
        std::vector<std::string> warnings;
        const auto problem = armProblemFromMoveIt("p", kUrdf, kSrdf, scene, kRequest, &warnings);
        ASSERT_EQ(problem->obstacles().size(), 1u);
        EXPECT_EQ(problem->obstacles()[0].name, "b");
        EXPECT_EQ(problem->obstacles()[0].kind, robot::CollisionShape::Kind::Sphere);
        bool named = false;
        for (const std::string &w : warnings)
            named = named || (w.find(scene + ": allowed_collision_matrix:") == 0 &&
                              w.find("panda_link0 - b") != std::string::npos);
        EXPECT_TRUE(named);
    }
} // namespace
