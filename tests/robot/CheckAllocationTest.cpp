// SPDX-License-Identifier: BSD-3-Clause
// A state check must not touch the heap once a thread has warmed up (planners call it millions
// of times). Counted by support/AllocationCounter.
#include "RobotFiles.h"
#include "support/AllocationCounter.h"

#include "ompl_portfolio/robot/GroupStateSpace.h"
#include "ompl_portfolio/robot/RobotCollisionChecker.h"

#include <gtest/gtest.h>
#include <ompl/base/SpaceInformation.h>

using ompl_portfolio::test::allocationCount;

class StateCheck : public ::testing::TestWithParam<std::string>
{
};

TEST_P(StateCheck, AllocatesNothingAfterWarmUp)
{
    using namespace ompl_portfolio::robot;
    const std::string name = GetParam();
    const auto robot = ompl_portfolio::test::loadShippedRobot(name);
    const PlanningGroup group = robot.srdf.groups.size() > 1
                                    ? robot.srdf.planningGroup(robot.model, "arm_with_torso")
                                    : robot.srdf.planningGroup(robot.model, "arm");
    // Boxes, a cylinder and a sphere, so every primitive pair FCL dispatches to is exercised.
    std::vector<CollisionShape> scene(3);
    scene[0].size = Eigen::Vector3d(1.2, 2.0, 0.04);
    scene[0].origin = Eigen::Isometry3d(Eigen::Translation3d(0.6, 0.0, 0.5));
    scene[1].kind = CollisionShape::Kind::Cylinder;
    scene[1].size = Eigen::Vector3d(0.05, 0.4, 0.0);
    scene[1].origin = Eigen::Isometry3d(Eigen::Translation3d(0.4, 0.3, 0.8));
    scene[2].kind = CollisionShape::Kind::Sphere;
    scene[2].size = Eigen::Vector3d(0.1, 0.0, 0.0);
    scene[2].origin = Eigen::Isometry3d(Eigen::Translation3d(0.4, -0.3, 0.9));
    // Allowed contacts (a MoveIt allowed collision matrix) take the masked loop: no allocation either.
    const int lastLink = static_cast<int>(robot.model.links().size()) - 1;
    const bool masked = name == "panda";
    auto checker = std::make_shared<const RobotCollisionChecker>(
        robot.model, robot.srdf.disabledCollisions, scene, group.jointIndices(), nullptr,
        masked ? std::vector<std::pair<int, std::size_t>>{{lastLink, 0}, {lastLink, 2}}
               : std::vector<std::pair<int, std::size_t>>{});
    auto space = std::make_shared<GroupStateSpace>(robot.model, group);
    auto si = std::make_shared<ompl::base::SpaceInformation>(space);
    si->setStateValidityChecker(
        std::make_shared<RobotValidityChecker>(si, checker, group, robot.model.defaultConfiguration()));
    si->setup();
    auto sampler = space->allocStateSampler();
    std::vector<ompl::base::State *> states(2000);
    for (auto &s : states)
    {
        s = space->allocState();
        sampler->sampleUniform(s);
    }
    int invalid = 0;
    for (auto *s : states) // warm-up: this thread's scratch space grows once
        invalid += !si->isValid(s);
    EXPECT_GT(invalid, 100);
    EXPECT_LT(invalid, 1900);

    const long before = allocationCount();
    for (auto *s : states)
        si->isValid(s);
    EXPECT_EQ(allocationCount() - before, 0) << name;
    for (auto *s : states)
        space->freeState(s);
}

INSTANTIATE_TEST_SUITE_P(Robots, StateCheck, ::testing::Values("fetch", "panda"));
