// SPDX-License-Identifier: BSD-3-Clause
#include "RobotFiles.h"

#include "ompl_portfolio/core/Error.h"
#include "ompl_portfolio/robot/GroupStateSpace.h"
#include "ompl_portfolio/robot/RobotCollisionChecker.h"

#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <gtest/gtest.h>

#include <cmath>

using namespace ompl_portfolio;
using namespace ompl_portfolio::robot;
namespace ob = ompl::base;
namespace og = ompl::geometric;

TEST(GroupStateSpace, BoundedJointsAsRealVectorAndContinuousAsSO2)
{
    const test::ShippedRobot fetch = test::loadShippedRobot("fetch");
    const PlanningGroup group = fetch.srdf.planningGroup(fetch.model, "arm_with_torso");
    auto space = std::make_shared<GroupStateSpace>(fetch.model, group);
    EXPECT_EQ(space->getSubspaceCount(), 4u); // 5 bounded joints + 3 continuous
    EXPECT_EQ(space->getSubspace(0)->getDimension(), 5u);
    EXPECT_EQ(space->getDimension(), 8u);
    EXPECT_DOUBLE_EQ(space->getLongestValidSegmentFraction(), 0.005);
    EXPECT_DOUBLE_EQ(GroupStateSpace(fetch.model, group, 0.01).getLongestValidSegmentFraction(), 0.01);
    EXPECT_THROW(GroupStateSpace(fetch.model, group, 0.0), Error);

    // Round trip in group order; continuous values wrap into [-pi, pi).
    const std::vector<double> in{0.1, 1.32, 1.4, 4.0, 1.72, -0.5, 1.66, 0.25};
    ob::ScopedState<> s(space);
    space->setFromGroupValues(s.get(), in.data());
    std::vector<double> out(8);
    space->copyToGroupValues(s.get(), out.data());
    for (std::size_t i = 0; i < 8; ++i)
        EXPECT_NEAR(out[i], i == 3 ? 4.0 - 2 * M_PI : in[i], 1e-12) << i;

    // Samples respect the joint limits.
    auto sampler = space->allocStateSampler();
    for (int i = 0; i < 200; ++i)
    {
        sampler->sampleUniform(s.get());
        space->copyToGroupValues(s.get(), out.data());
        for (std::size_t k = 0; k < 8; ++k)
        {
            const Joint &joint = fetch.model.joints()[static_cast<std::size_t>(group.jointIndices()[k])];
            const double lo = joint.type == Joint::Type::Continuous ? -M_PI : joint.lower;
            const double hi = joint.type == Joint::Type::Continuous ? M_PI : joint.upper;
            EXPECT_GE(out[k], lo);
            EXPECT_LE(out[k], hi);
        }
    }
}

TEST(GroupStateSpace, InterpolatesContinuousJointsTheShortWayAround)
{
    const test::ShippedRobot fetch = test::loadShippedRobot("fetch");
    const PlanningGroup group = fetch.srdf.planningGroup(fetch.model, "arm");
    auto space = std::make_shared<GroupStateSpace>(fetch.model, group);
    std::vector<double> a{0, 0, 3.0, 0, 0, 0, 0}, b{0, 0, -3.0, 0, 0, 0, 0}, mid(7);
    ob::ScopedState<> sa(space), sb(space), sm(space);
    space->setFromGroupValues(sa.get(), a.data());
    space->setFromGroupValues(sb.get(), b.data());
    EXPECT_NEAR(space->distance(sa.get(), sb.get()), 2 * M_PI - 6.0, 1e-9);
    space->interpolate(sa.get(), sb.get(), 0.5, sm.get());
    space->copyToGroupValues(sm.get(), mid.data());
    EXPECT_NEAR(std::abs(mid[2]), M_PI, 1e-9); // through pi, not through 0
}

TEST(GroupStateSpace, RRTConnectPlansAroundABoxBetweenTwoConfigurations)
{
    const test::ShippedRobot panda = test::loadShippedRobot("panda");
    const RobotModel &model = panda.model;
    const PlanningGroup group = panda.srdf.planningGroup(model, "arm");
    const std::vector<double> base = panda.srdf.configuration(model, "ready", model.defaultConfiguration());

    // A wall in front of the robot, in the plane y = 0: swinging joint 1 from -1.2 to 1.2 in the
    // ready pose sweeps the hand through it.
    CollisionShape wall;
    wall.size = Eigen::Vector3d(0.6, 0.05, 0.5);
    wall.origin = Eigen::Isometry3d(Eigen::Translation3d(0.45, 0.0, 0.35));
    auto checker = std::make_shared<const RobotCollisionChecker>(
        model, panda.srdf.disabledCollisions, std::vector<CollisionShape>{wall}, group.jointIndices());

    auto space = std::make_shared<GroupStateSpace>(model, group);
    og::SimpleSetup ss(space);
    ss.setStateValidityChecker(
        std::make_shared<RobotValidityChecker>(ss.getSpaceInformation(), checker, group, base));
    std::vector<double> startValues(7), goalValues(7);
    for (std::size_t i = 0; i < 7; ++i)
        startValues[i] = goalValues[i] = base[static_cast<std::size_t>(group.jointIndices()[i])];
    startValues[0] = -1.2;
    goalValues[0] = 1.2;
    ob::ScopedState<> start(space), goal(space);
    space->setFromGroupValues(start.get(), startValues.data());
    space->setFromGroupValues(goal.get(), goalValues.data());
    ss.setStartAndGoalStates(start, goal);
    ss.setPlanner(std::make_shared<og::RRTConnect>(ss.getSpaceInformation()));
    ss.setup();

    const auto &si = ss.getSpaceInformation();
    ASSERT_TRUE(si->isValid(start.get()));
    ASSERT_TRUE(si->isValid(goal.get()));
    ASSERT_FALSE(si->checkMotion(start.get(), goal.get())) << "the wall must block the direct motion";

    // The limit only stops a hang; the problem takes RRTConnect well under a second.
    ASSERT_EQ(ss.solve(30.0), ob::PlannerStatus::EXACT_SOLUTION);
    og::PathGeometric &path = ss.getSolutionPath();
    EXPECT_GT(path.getStateCount(), 2u);
    EXPECT_TRUE(path.check());
    for (std::size_t i = 0; i + 1 < path.getStateCount(); ++i)
        EXPECT_TRUE(si->checkMotion(path.getState(i), path.getState(i + 1)));
}

TEST(GroupStateSpace, ValidityCheckerRejectsAMismatchedSpace)
{
    const test::ShippedRobot panda = test::loadShippedRobot("panda");
    const PlanningGroup group = panda.srdf.planningGroup(panda.model, "arm");
    auto checker = std::make_shared<const RobotCollisionChecker>(panda.model, panda.srdf.disabledCollisions,
                                                                 std::vector<CollisionShape>{});
    auto si = std::make_shared<ob::SpaceInformation>(std::make_shared<ob::RealVectorStateSpace>(7));
    EXPECT_THROW(RobotValidityChecker(si, checker, group, panda.model.defaultConfiguration()), Error);
    auto groupSi =
        std::make_shared<ob::SpaceInformation>(std::make_shared<GroupStateSpace>(panda.model, group));
    EXPECT_THROW(RobotValidityChecker(groupSi, checker, group, {0.0}), Error);
}
