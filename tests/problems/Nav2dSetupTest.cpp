// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_portfolio/problems/Nav2dSetup.h"

#include "ompl_portfolio/problems/Nav2dGenerator.h"
#include "support/ConcurrentChecks.h"

#include <ompl/base/goals/GoalState.h>
#include <ompl/base/spaces/SE2StateSpace.h>

#include <gtest/gtest.h>

#include <cmath>

using namespace ompl_portfolio;

// Concurrent calls must give the serial answers and lose no count.
TEST(BlockValidityChecker, ConcurrentChecksGiveTheSerialAnswersAndCountEveryCall)
{
    const Nav2dPlanningContext context = makePlanningContext(Nav2dGenerator().generate(2026, 0));
    const int perThread = 4000;
    test::expectConcurrentChecksGiveTheSerialAnswers(context.si, *context.checker, perThread,
                                                     [&] { context.checker->resetChecks(); });
    EXPECT_EQ(context.checker->checks(), 2U * perThread);
}

// Problem lines hold headings in (-pi, pi], OMPL's SO(2) accepts [-pi, pi): pi is the same heading
// as -pi and must give a valid start, and any other heading reaches OMPL unchanged.
TEST(MakePlanningContext, AHeadingOfPiIsAValidStartAndOtherHeadingsStayExact)
{
    Nav2dProblem problem = Nav2dGenerator().generate(2026, 0);
    problem.obstacles.clear();
    problem.start.theta = M_PI;
    problem.goal.theta = 0.3;
    const Nav2dPlanningContext context = makePlanningContext(problem);
    const auto *start = context.pdef->getStartState(0)->as<ompl::base::SE2StateSpace::StateType>();
    EXPECT_TRUE(context.si->isValid(start));
    EXPECT_DOUBLE_EQ(start->getYaw(), -M_PI);
    EXPECT_EQ(start->getX(), problem.start.x);
    const auto goal = context.pdef->getGoal()->as<ompl::base::GoalState>()->getState();
    EXPECT_EQ(goal->as<ompl::base::SE2StateSpace::StateType>()->getYaw(), 0.3);
}
