// SPDX-License-Identifier: BSD-3-Clause
// One contract, run against every planner the PortfolioPlanner can run (each as the portfolio
// runs it: its only child and its fallback) and against the PortfolioPlanner and RacePlanner
// themselves: what OMPL's own planner tests (tests/base/PlannerTest.h) and its users rely on.

#include "ompl_portfolio/core/Error.h"
#include "ompl_portfolio/planning/PlannerRegistry.h"
#include "ompl_portfolio/planning/PortfolioPlanner.h"
#include "ompl_portfolio/planning/RacePlanner.h"
#include "ompl_portfolio/problems/Nav2dSetup.h"
#include "ompl_portfolio/scene/RigidBodySceneProvider.h"
#include "support/Problems.h"

#include <ompl/base/PlannerData.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/util/Console.h>
#include <ompl/util/Time.h>

#include <gtest/gtest.h>

#include <set>

using namespace ompl_portfolio;

namespace
{
    /// "Portfolio" and "Race" themselves; any other name is that planner as the portfolio's only
    /// child, run as its fallback (the model does not know most of them).
    ompl::base::PlannerPtr plannerUnderTest(const std::string &name,
                                            const ompl::base::SpaceInformationPtr &si)
    {
        if (name == kPortfolioPlannerName || name == kRacePlannerName)
            return plannerFactories().get(name)(si);
        auto portfolio = std::make_shared<PortfolioPlanner>(si);
        EXPECT_TRUE(portfolio->params().setParam("children", name));
        EXPECT_TRUE(portfolio->params().setParam("fallback", name));
        return portfolio;
    }

    std::vector<std::string> plannersToTest()
    {
        std::vector<std::string> names = plannerFactories().names(); // every built-in, Portfolio and Race
        return names;
    }

    ompl::base::ScopedState<> blockAt(const ompl::base::SpaceInformationPtr &si, double x, double y)
    {
        ompl::base::ScopedState<ompl::base::SE2StateSpace> state(si);
        state->setX(x);
        state->setY(y);
        state->setYaw(0.0);
        return ompl::base::ScopedState<>(state);
    }

    class PlannerContract : public ::testing::TestWithParam<std::string>
    {
    protected:
        void SetUp() override { ompl::msg::setLogLevel(ompl::msg::LOG_NONE); }
        void TearDown() override { ompl::msg::setLogLevel(ompl::msg::LOG_ERROR); }

        /// A fresh planner for `problem`'s context.
        ompl::base::PlannerPtr make(const Nav2dPlanningContext &context) const
        {
            return plannerUnderTest(GetParam(), context.si);
        }

        Nav2dProblem easy{test::easyProblem("easy")};
        Nav2dProblem blocked{test::infeasibleProblem("blocked")};
        // Generous: only a planner that ignores its termination condition takes seconds.
        static constexpr double kLimitMargin = 1.5;
    };
} // namespace

TEST_P(PlannerContract, SetupBeforeAProblemDefinitionThenSolves)
{
    const Nav2dPlanningContext context = makePlanningContext(easy);
    const ompl::base::PlannerPtr planner = make(context);
    ASSERT_NO_THROW(planner->setup()); // MoveIt calls setup() before it has a problem
    planner->setProblemDefinition(context.pdef);
    const ompl::base::PlannerStatus status = planner->solve(1.0);
    EXPECT_NE(status, ompl::base::PlannerStatus::CRASH);
    EXPECT_EQ(context.pdef->hasExactSolution(), status == ompl::base::PlannerStatus::EXACT_SOLUTION);
}

TEST_P(PlannerContract, SolveWithoutAProblemDefinitionThrowsInsteadOfCrashing)
{
    const Nav2dPlanningContext context = makePlanningContext(easy);
    const ompl::base::PlannerPtr planner = make(context);
    EXPECT_THROW(planner->solve(0.1), std::exception);
}

TEST_P(PlannerContract, APreTerminatedConditionFindsNothing)
{
    const Nav2dPlanningContext context = makePlanningContext(easy);
    const ompl::base::PlannerPtr planner = make(context);
    planner->setProblemDefinition(context.pdef);
    const ompl::base::PlannerStatus status = planner->solve(ompl::base::plannerAlwaysTerminatingCondition());
    EXPECT_NE(status, ompl::base::PlannerStatus::EXACT_SOLUTION);
    EXPECT_FALSE(context.pdef->hasExactSolution());
}

TEST_P(PlannerContract, AnInvalidStartOrGoalEndsWithoutASolutionAndWithoutHanging)
{
    for (const bool invalidStart : {true, false})
    {
        const Nav2dPlanningContext context = makePlanningContext(easy);
        const auto inObstacle =
            blockAt(context.si, easy.obstacles.front().pose.x, easy.obstacles.front().pose.y);
        if (invalidStart)
        {
            context.pdef->clearStartStates();
            context.pdef->addStartState(inObstacle);
        }
        else
            context.pdef->setGoalState(inObstacle);
        const ompl::base::PlannerPtr planner = make(context);
        planner->setProblemDefinition(context.pdef);
        // Only an exact solution would stop this condition, but for the test's own safety net.
        const auto condition = ompl::base::plannerOrTerminationCondition(
            ompl::base::exactSolnPlannerTerminationCondition(context.pdef),
            ompl::base::timedPlannerTerminationCondition(1.0));
        const ompl::base::PlannerStatus status = planner->solve(condition);
        EXPECT_NE(status, ompl::base::PlannerStatus::EXACT_SOLUTION) << (invalidStart ? "start" : "goal");
        EXPECT_NE(status, ompl::base::PlannerStatus::CRASH) << (invalidStart ? "start" : "goal");
        EXPECT_FALSE(context.pdef->hasExactSolution());
    }
}

TEST_P(PlannerContract, TheTimeLimitIsHonouredWithinAMargin)
{
    const Nav2dPlanningContext context = makePlanningContext(blocked);
    const ompl::base::PlannerPtr planner = make(context);
    planner->setProblemDefinition(context.pdef);
    const ompl::time::point start = ompl::time::now();
    const ompl::base::PlannerStatus status = planner->solve(0.1);
    EXPECT_LT(ompl::time::seconds(ompl::time::now() - start), 0.1 + kLimitMargin);
    EXPECT_NE(status, ompl::base::PlannerStatus::EXACT_SOLUTION);
    EXPECT_FALSE(context.pdef->hasExactSolution());
}

TEST_P(PlannerContract, RepeatedSolvesWithAndWithoutClear)
{
    const Nav2dPlanningContext context = makePlanningContext(easy);
    const ompl::base::PlannerPtr planner = make(context);
    planner->setProblemDefinition(context.pdef);
    for (int run = 0; run < 2; ++run)
    {
        const ompl::base::PlannerStatus status = planner->solve(0.5);
        EXPECT_NE(status, ompl::base::PlannerStatus::CRASH) << run;
        EXPECT_EQ(context.pdef->hasExactSolution(), status == ompl::base::PlannerStatus::EXACT_SOLUTION ||
                                                        (run > 0 && context.pdef->hasExactSolution()))
            << run;
    }
    // As ompl::tools::Benchmark runs: clear, clear the solutions, solve.
    for (int run = 0; run < 2; ++run)
    {
        planner->clear();
        context.pdef->clearSolutionPaths();
        ompl::base::PlannerData cleared(context.si);
        planner->getPlannerData(cleared);
        EXPECT_EQ(cleared.numVertices(), 0u) << "clear() kept a tree";
        const ompl::base::PlannerStatus status = planner->solve(0.5);
        EXPECT_NE(status, ompl::base::PlannerStatus::CRASH) << run;
        EXPECT_EQ(context.pdef->hasExactSolution(), status == ompl::base::PlannerStatus::EXACT_SOLUTION)
            << run;
    }
}

TEST_P(PlannerContract, ParametersSetBeforeAndAfterSetupNeverThrow)
{
    const Nav2dPlanningContext context = makePlanningContext(easy);
    const ompl::base::PlannerPtr planner = make(context);
    planner->setProblemDefinition(context.pdef);
    std::map<std::string, std::string> values;
    planner->params().getParams(values);
    for (const bool afterSetup : {false, true})
    {
        if (afterSetup)
            planner->setup();
        for (const auto &[name, value] : values)
        {
            // Its own value is accepted again; garbage is refused (false), never thrown, and
            // leaves the value as it was.
            bool accepted = false;
            EXPECT_NO_THROW(accepted = planner->params().setParam(name, value)) << name;
            EXPECT_TRUE(accepted) << name << " = '" << value << "'";
            EXPECT_NO_THROW(accepted = planner->params().setParam(name, "Nope")) << name;
            EXPECT_FALSE(accepted) << name << " accepted 'Nope'";
            std::string now;
            planner->params().getParam(name, now);
            EXPECT_EQ(now, value) << name << ": a refused value changed it";
        }
    }
    EXPECT_NE(planner->solve(0.5), ompl::base::PlannerStatus::CRASH);
}

TEST_P(PlannerContract, TheChildsOwnParametersTakeTheirValuesBeforeAndAfterSetup)
{
    // OMPL 1.5.2's own parameters are not held to the garbage rule above: its real-valued
    // setters throw std::runtime_error for text ("Failed converting string to real number")
    // and some cannot read back their own "inf". The portfolio never passes text to them.
    if (GetParam() == kPortfolioPlannerName || GetParam() == kRacePlannerName)
        GTEST_SKIP() << "covered by ParametersSetBeforeAndAfterSetupNeverThrow";
    const Nav2dPlanningContext context = makePlanningContext(easy);
    const ompl::base::PlannerPtr child = plannerFactories().get(GetParam())(context.si);
    child->setProblemDefinition(context.pdef);
    std::map<std::string, std::string> values;
    child->params().getParams(values);
    for (const bool afterSetup : {false, true})
    {
        if (afterSetup)
            child->setup();
        for (const auto &[name, value] : values)
        {
            if (value == "inf")
                continue;
            EXPECT_TRUE(child->params().setParam(name, value)) << name << " = '" << value << "'";
        }
    }
}

INSTANTIATE_TEST_SUITE_P(EveryPlanner, PlannerContract, ::testing::ValuesIn(plannersToTest()),
                         [](const ::testing::TestParamInfo<std::string> &info) { return info.param; });
