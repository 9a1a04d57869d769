// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_portfolio/planning/RacePlanner.h"

#include "ompl_portfolio/benchmark/BenchmarkConfig.h"
#include "ompl_portfolio/core/Error.h"
#include "ompl_portfolio/problems/Nav2dSetup.h"
#include "ompl_portfolio/planning/PlannerRegistry.h"
#include "ompl_portfolio/problems/Nav2dGenerator.h"
#include "support/Problems.h"

#include <ompl/base/PlannerData.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Console.h>
#include <ompl/util/Time.h>

#include <gtest/gtest.h>

#include <stdexcept>
#include <thread>

using namespace ompl_portfolio;

namespace
{
    /// Registers a planner for the lifetime of a test.
    class ScopedPlanner
    {
    public:
        ScopedPlanner(std::string name, PlannerFactory factory) : name_(std::move(name))
        {
            plannerFactories().add(name_, std::move(factory));
        }
        ~ScopedPlanner() { plannerFactories().remove(name_); }

    private:
        std::string name_;
    };

    /// Finds nothing and returns only when its termination condition says so.
    class WaitsForTheEnd : public ompl::base::Planner
    {
    public:
        explicit WaitsForTheEnd(const ompl::base::SpaceInformationPtr &si) : Planner(si, "WaitsForTheEnd") {}
        ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition &ptc) override
        {
            while (!ptc())
                std::this_thread::sleep_for(std::chrono::milliseconds(1));
            return ompl::base::PlannerStatus::TIMEOUT;
        }
    };

    /// Throws from solve(), as a buggy plugin planner might.
    class Throws : public ompl::base::Planner
    {
    public:
        explicit Throws(const ompl::base::SpaceInformationPtr &si) : Planner(si, "Throws") {}
        ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition &) override
        {
            throw std::runtime_error("the planner fell over");
        }
    };

    /// At once reports the start state as an approximate solution.
    class Approximates : public ompl::base::Planner
    {
    public:
        explicit Approximates(const ompl::base::SpaceInformationPtr &si) : Planner(si, "Approximates") {}
        ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition &) override
        {
            auto path = std::make_shared<ompl::geometric::PathGeometric>(si_, pdef_->getStartState(0));
            pdef_->addSolutionPath(path, true, 0.5, getName());
            return ompl::base::PlannerStatus::APPROXIMATE_SOLUTION;
        }
    };

    template <typename P> PlannerFactory factoryOf()
    {
        return [](const ompl::base::SpaceInformationPtr &si) -> ompl::base::PlannerPtr
        { return std::make_shared<P>(si); };
    }

    class RacePlannerTest : public ::testing::Test
    {
    protected:
        void SetUp() override { ompl::msg::setLogLevel(ompl::msg::LOG_NONE); }

        Nav2dProblem problem{test::easyProblem("easy")};
        Nav2dPlanningContext context{makePlanningContext(problem)};
    };

    /// The caller's solution: exact, valid (every state and motion checked), from start to goal.
    void expectValidExactSolution(const Nav2dPlanningContext &context, const std::string &planner)
    {
        ASSERT_TRUE(context.pdef->hasExactSolution());
        const auto solutions = context.pdef->getSolutions();
        EXPECT_EQ(solutions.front().plannerName_, planner);
        const auto &path =
            static_cast<const ompl::geometric::PathGeometric &>(*context.pdef->getSolutionPath());
        EXPECT_TRUE(path.check());
        EXPECT_TRUE(context.si->equalStates(path.getState(0), context.pdef->getStartState(0)));
        EXPECT_TRUE(context.pdef->getGoal()->isSatisfied(path.getState(path.getStateCount() - 1)));
    }
} // namespace

TEST_F(RacePlannerTest, IsRegisteredForConfigsAndTheCommandLine)
{
    EXPECT_TRUE(plannerFactories().contains(kRacePlannerName));
    EXPECT_EQ(plannerFactories().get("Race")(context.si)->getName(), "Race");
    bool inCfgTable = false;
    for (const CfgPlannerName &entry : cfgPlannerNames())
        inCfgTable =
            inCfgTable || (std::string(entry.cfgName) == "race" && std::string(entry.registryName) == "Race");
    EXPECT_TRUE(inCfgTable);
}

TEST_F(RacePlannerTest, SolvesNav2dProblemsWithAValidPathFromTheWinner)
{
    const Nav2dGenerator generator;
    for (std::uint64_t index = 0; index < 4; ++index) // labelled as solved by RRT, RRTConnect, TRRT
    {
        const Nav2dProblem generated = generator.generate(2026, index);
        Nav2dPlanningContext generatedContext = makePlanningContext(generated);
        RacePlanner race(generatedContext.si);
        race.setProblemDefinition(generatedContext.pdef);
        ASSERT_EQ(race.solve(10.0), ompl::base::PlannerStatus::EXACT_SOLUTION) << generated.id;

        const RacePlanner::Race &outcome = race.lastRace();
        ASSERT_EQ(outcome.children.size(), 4u);
        ASSERT_GE(outcome.winner, 0);
        const RacePlanner::ChildResult &winner = outcome.children[static_cast<std::size_t>(outcome.winner)];
        EXPECT_EQ(winner.status, ompl::base::PlannerStatus::EXACT_SOLUTION);
        EXPECT_EQ(winner.planner, race.children()[static_cast<std::size_t>(outcome.winner)]->getName());
        expectValidExactSolution(generatedContext, winner.planner);
        EXPECT_EQ(generatedContext.pdef->getSolutionCount(), 1u); // only the winner's path
    }
}

TEST_F(RacePlannerTest, DefaultChildrenAreThePortfolios)
{
    RacePlanner race(context.si);
    EXPECT_EQ(race.getChildren(), joinPlannerNames(defaultPortfolio()));
    race.setup(); // no problem definition yet, as MoveIt may do
    ASSERT_EQ(race.children().size(), 4u);
    for (std::size_t i = 0; i < 4; ++i)
        EXPECT_EQ(race.children()[i]->getName(), defaultPortfolio()[i]);
    EXPECT_THROW(race.solve(1.0), Error); // no problem definition to race on
    race.setProblemDefinition(context.pdef);
    EXPECT_EQ(race.solve(5.0), ompl::base::PlannerStatus::EXACT_SOLUTION);
}

TEST_F(RacePlannerTest, ParametersAreDeclaredTheOmplWay)
{
    RacePlanner race(context.si);
    EXPECT_TRUE(race.params().hasParam("children"));
    EXPECT_TRUE(race.params().setParam("children", "RRTConnect, RRT"));
    EXPECT_EQ(race.getChildren(), "RRTConnect,RRT");
    race.setup();
    EXPECT_EQ(race.children().size(), 2u);
    EXPECT_THROW(race.setChildren("RRTConnect,RRTConect"), Error);
    EXPECT_THROW(race.setChildren("RRT,RRT"), Error);
    EXPECT_THROW(race.setChildren("RRT,Race"), Error);
    EXPECT_EQ(race.getChildren(), "RRTConnect,RRT"); // a rejected value changes nothing
}

TEST_F(RacePlannerTest, TheFirstExactSolutionStopsTheOtherChildren)
{
    // The caller's condition never ends: solve() returns only because the winner's exact
    // solution ends the race for the child that would otherwise wait forever.
    ScopedPlanner waits("WaitsForTheEnd", factoryOf<WaitsForTheEnd>());
    RacePlanner race(context.si);
    race.setChildren("WaitsForTheEnd,RRTConnect");
    race.setProblemDefinition(context.pdef);
    ASSERT_EQ(race.solve(ompl::base::plannerNonTerminatingCondition()),
              ompl::base::PlannerStatus::EXACT_SOLUTION);
    EXPECT_EQ(race.lastRace().winner, 1);
    EXPECT_EQ(race.lastRace().children[0].status, ompl::base::PlannerStatus::TIMEOUT);
    expectValidExactSolution(context, "RRTConnect");
}

TEST_F(RacePlannerTest, AnApproximateSolutionDoesNotEndTheRace)
{
    // Approximates returns at once; had that ended the race, RRTConnect would have been stopped
    // (the caller's condition never ends) before finding its exact solution.
    ScopedPlanner approximates("Approximates", factoryOf<Approximates>());
    RacePlanner race(context.si);
    race.setChildren("Approximates,RRTConnect");
    race.setProblemDefinition(context.pdef);
    ASSERT_EQ(race.solve(ompl::base::plannerNonTerminatingCondition()),
              ompl::base::PlannerStatus::EXACT_SOLUTION);
    EXPECT_EQ(race.lastRace().children[0].status, ompl::base::PlannerStatus::APPROXIMATE_SOLUTION);
    EXPECT_EQ(race.lastRace().winner, 1);
    expectValidExactSolution(context, "RRTConnect");
}

TEST_F(RacePlannerTest, WithoutAnExactSolutionTheClosestApproximateOneIsPassedOn)
{
    const Nav2dProblem blocked = test::infeasibleProblem("blocked");
    Nav2dPlanningContext blockedContext = makePlanningContext(blocked);
    ScopedPlanner approximates("Approximates", factoryOf<Approximates>());
    RacePlanner race(blockedContext.si);
    race.setChildren("Approximates,RRTConnect");
    race.setProblemDefinition(blockedContext.pdef);
    EXPECT_EQ(race.solve(0.2), ompl::base::PlannerStatus::APPROXIMATE_SOLUTION);
    EXPECT_EQ(race.lastRace().winner, -1);
    EXPECT_FALSE(blockedContext.pdef->hasExactSolution());
    ASSERT_TRUE(blockedContext.pdef->hasApproximateSolution());
    // RRTConnect's approximate solution (it reports one on timeout) is closer than 0.5 or not:
    // either way the caller gets the closest one.
    double closest = 0.5;
    for (const auto &child : race.children())
        if (child->getProblemDefinition()->hasApproximateSolution())
            closest = std::min(closest, child->getProblemDefinition()->getSolutionDifference());
    EXPECT_DOUBLE_EQ(blockedContext.pdef->getSolutionDifference(), closest);
}

TEST_F(RacePlannerTest, AShortLimitIsHonouredAndOnlyExactSolutionsCount)
{
    const Nav2dProblem blocked = test::infeasibleProblem("blocked");
    Nav2dPlanningContext blockedContext = makePlanningContext(blocked);
    RacePlanner race(blockedContext.si);
    race.setProblemDefinition(blockedContext.pdef);
    const ompl::time::point start = ompl::time::now();
    const auto status = race.solve(0.1);
    // Generous bound: only a race that ignored the condition would take seconds.
    EXPECT_LT(ompl::time::seconds(ompl::time::now() - start), 2.0);
    EXPECT_NE(status, ompl::base::PlannerStatus::EXACT_SOLUTION);
    EXPECT_FALSE(blockedContext.pdef->hasExactSolution());
    EXPECT_EQ(race.lastRace().winner, -1);
    for (const RacePlanner::ChildResult &child : race.lastRace().children)
    {
        EXPECT_TRUE(child.started) << child.planner;
        EXPECT_NE(child.status, ompl::base::PlannerStatus::EXACT_SOLUTION) << child.planner;
    }
    ompl::base::PlannerData data(blockedContext.si);
    race.getPlannerData(data);
    EXPECT_EQ(data.properties.count("winner planner VARCHAR(128)"), 0u);
    EXPECT_EQ(data.properties.at("children run INTEGER"), "4");
}

TEST_F(RacePlannerTest, AnAlreadyTerminatedConditionReturnsAtOnce)
{
    RacePlanner race(context.si);
    race.setProblemDefinition(context.pdef);
    EXPECT_EQ(race.solve(ompl::base::plannerAlwaysTerminatingCondition()),
              ompl::base::PlannerStatus::TIMEOUT);
    EXPECT_TRUE(race.lastRace().children.empty()); // no child was started
    EXPECT_FALSE(context.pdef->hasSolution());
    ompl::base::PlannerData data(context.si);
    race.getPlannerData(data);
    EXPECT_EQ(data.properties.count("children run INTEGER"), 0u);
}

TEST_F(RacePlannerTest, AChildThatThrowsIsReportedAndTheOthersRaceOn)
{
    ScopedPlanner throws("Throws", factoryOf<Throws>());
    RacePlanner race(context.si);
    race.setChildren("Throws,RRTConnect");
    race.setProblemDefinition(context.pdef);
    ASSERT_EQ(race.solve(5.0), ompl::base::PlannerStatus::EXACT_SOLUTION);
    const RacePlanner::ChildResult &thrower = race.lastRace().children[0];
    EXPECT_EQ(thrower.status, ompl::base::PlannerStatus::CRASH);
    EXPECT_EQ(thrower.error, "the planner fell over");
    expectValidExactSolution(context, "RRTConnect");
    ompl::base::PlannerData data(context.si);
    race.getPlannerData(data);
    EXPECT_EQ(data.properties.at("children crashed INTEGER"), "1");

    RacePlanner allThrow(context.si);
    allThrow.setChildren("Throws");
    allThrow.setProblemDefinition(context.pdef);
    context.pdef->clearSolutionPaths();
    EXPECT_EQ(allThrow.solve(1.0), ompl::base::PlannerStatus::CRASH);
    EXPECT_FALSE(context.pdef->hasSolution());
}

TEST_F(RacePlannerTest, PlannerDataCarriesTheWinnerAndClearStartsAfresh)
{
    RacePlanner race(context.si);
    race.setProblemDefinition(context.pdef);
    for (int run = 0; run < 3; ++run) // as ompl::tools::Benchmark runs it
    {
        race.clear();
        context.pdef->clearSolutionPaths();
        ASSERT_EQ(race.solve(5.0), ompl::base::PlannerStatus::EXACT_SOLUTION) << run;
        ompl::base::PlannerData data(context.si);
        race.getPlannerData(data);
        const int winner = race.lastRace().winner;
        ASSERT_GE(winner, 0);
        EXPECT_EQ(data.properties.at("winner planner VARCHAR(128)"),
                  race.children()[static_cast<std::size_t>(winner)]->getName());
        EXPECT_EQ(data.properties.at("winner planner index INTEGER"), std::to_string(winner));
        EXPECT_EQ(data.properties.at("children run INTEGER"), "4");
        EXPECT_EQ(data.properties.at("children crashed INTEGER"), "0");
        EXPECT_GT(data.numVertices(), 0u);
        EXPECT_EQ(context.pdef->getSolutionCount(), 1u);
    }
    race.clear();
    EXPECT_TRUE(race.lastRace().children.empty());
    for (const auto &child : race.children())
    {
        ompl::base::PlannerData data(context.si);
        child->getPlannerData(data);
        EXPECT_EQ(data.numVertices(), 0u) << child->getName(); // every child's tree was dropped
    }
}
