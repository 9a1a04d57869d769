// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_portfolio/core/Error.h"
#include "ompl_portfolio/nn/DefaultModel.h"
#include "ompl_portfolio/nn/GnnModel.h"
#include "ompl_portfolio/problems/Nav2dSetup.h"
#include "ompl_portfolio/planning/PortfolioPlanner.h"
#include "ompl_portfolio/planning/RefusedParameter.h"
#include "ompl_portfolio/problems/Nav2dGenerator.h"
#include "ompl_portfolio/scene/RigidBodySceneProvider.h"
#include "support/Problems.h"
#include "support/TempDirectory.h"

#include <ompl/base/PlannerData.h>
#include <ompl/base/goals/GoalRegion.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/tools/config/SelfConfig.h>
#include <ompl/util/Console.h>
#include <ompl/util/Time.h>

#include <gtest/gtest.h>

#include <cmath>

using namespace ompl_portfolio;

namespace
{
    /// Registers a provider for the lifetime of a test, so tests never see each other's.
    class ScopedProvider
    {
    public:
        ScopedProvider(std::string name, SceneProviderPtr provider) : name_(std::move(name))
        {
            sceneProviders().add(name_, std::move(provider));
        }
        ~ScopedProvider() { sceneProviders().remove(name_); }

    private:
        std::string name_;
    };

    /// Fixed predicted seconds per planner, whatever the scene.
    class FixedPredictor : public RuntimePredictor
    {
    public:
        FixedPredictor(std::vector<std::string> planners, std::vector<double> seconds)
            : planners_(std::move(planners)), seconds_(std::move(seconds))
        {
        }
        const std::vector<std::string> &planners() const override { return planners_; }
        bool predictsTime() const override { return true; }
        std::vector<double> predict(const Scene &) const override
        {
            std::vector<double> logs;
            for (double s : seconds_)
                logs.push_back(std::log(s));
            return logs;
        }

    private:
        std::vector<std::string> planners_;
        std::vector<double> seconds_;
    };

    class ThrowingProvider : public SceneProvider
    {
    public:
        Scene sceneFor(const ompl::base::ProblemDefinition &) const override
        {
            throw Error("the depth camera is unplugged");
        }
    };

    class PortfolioPlannerTest : public ::testing::Test
    {
    protected:
        void SetUp() override { ompl::msg::setLogLevel(ompl::msg::LOG_ERROR); }

        // A problem like the default model's training data (the same generator and seed as
        // data/nav2d; every planner solves it in under a millisecond), so the model applies.
        Nav2dProblem problem{Nav2dGenerator().generate(2026, 2)};
        Nav2dPlanningContext context{makePlanningContext(problem)};
    };
} // namespace

TEST_F(PortfolioPlannerTest, DropInWithRegisteredBoxSceneSolvesWithThePredictedFastestChild)
{
    ScopedProvider provider("boxes", makeNav2dSceneProvider(problem));
    auto planner = std::make_shared<PortfolioPlanner>(context.si);
    planner->setProblemDefinition(context.pdef);
    ASSERT_EQ(planner->solve(5.0), ompl::base::PlannerStatus::EXACT_SOLUTION);

    const auto &selection = planner->lastSelection();
    EXPECT_TRUE(selection.fallbackReason.empty()) << selection.fallbackReason;
    ASSERT_EQ(selection.ranking.size(), 4u);
    EXPECT_GT(selection.selectionSeconds, 0.0);
    EXPECT_EQ(selection.ran, std::vector<std::string>{selection.ranking.front()});

    // The choice is the default model's argmin for this problem's scene.
    const auto model = defaultPredictor();
    const std::size_t best = model->ranking(problem.scene()).front();
    EXPECT_EQ(selection.ranking.front(), model->planners()[best]);
    EXPECT_NEAR(selection.predictedSeconds.front(), std::exp(model->predict(problem.scene())[best]), 1e-9);
    // The solution names the child that found it.
    EXPECT_EQ(context.pdef->getSolutions().front().plannerName_, selection.ranking.front());
}

TEST_F(PortfolioPlannerTest, SceneFromProviderEqualsTheProblemsOwnScene)
{
    const Scene fromPdef = makeNav2dSceneProvider(problem)->sceneFor(*context.pdef);
    const Scene own = problem.scene();
    ASSERT_EQ(fromPdef.objects.size(), own.objects.size());
    for (std::size_t i = 0; i < own.objects.size(); ++i)
    {
        EXPECT_EQ(fromPdef.objects[i].kind, own.objects[i].kind);
        EXPECT_TRUE(fromPdef.objects[i].pose.position.isApprox(own.objects[i].pose.position, 1e-12));
        EXPECT_NEAR(fromPdef.objects[i].pose.yaw(), own.objects[i].pose.yaw(), 1e-12);
        EXPECT_EQ(fromPdef.objects[i].extents, own.objects[i].extents);
    }
}

TEST_F(PortfolioPlannerTest, PlannerDataCarriesTheDecision)
{
    ScopedProvider provider("boxes", makeNav2dSceneProvider(problem));
    PortfolioPlanner planner(context.si);
    planner.setProblemDefinition(context.pdef);
    ASSERT_EQ(planner.solve(5.0), ompl::base::PlannerStatus::EXACT_SOLUTION);
    ompl::base::PlannerData data(context.si);
    planner.getPlannerData(data);
    EXPECT_GT(data.numVertices(), 0u); // the child's tree
    EXPECT_EQ(data.properties.at("chosen planner VARCHAR(128)"), planner.lastSelection().ranking.front());
    EXPECT_EQ(data.properties.at("fallback BOOLEAN"), "0");
    EXPECT_EQ(data.properties.at("children run INTEGER"), "1");
    EXPECT_EQ(data.properties.at("child solve calls INTEGER"), "1");
    EXPECT_GT(std::stod(data.properties.at("selection time us REAL")), 0.0);
    for (const std::string child : {"RRT", "RRTConnect", "TRRT", "LazyRRT"})
        EXPECT_EQ(data.properties.count("predicted time " + child + " REAL"), 1u) << child;

    planner.clear();
    EXPECT_TRUE(planner.lastSelection().ranking.empty());
    ompl::base::PlannerData cleared(context.si);
    planner.getPlannerData(cleared);
    EXPECT_EQ(cleared.properties.count("chosen planner VARCHAR(128)"), 0u);
}

TEST_F(PortfolioPlannerTest, ParametersAreDeclaredTheOmplWay)
{
    PortfolioPlanner planner(context.si);
    for (const char *name : {"model", "scene_provider", "children", "fallback", "schedule_factor"})
        EXPECT_TRUE(planner.params().hasParam(name)) << name;
    EXPECT_TRUE(planner.params().setParam("children", "RRTConnect,RRT"));
    EXPECT_EQ(planner.getChildren(), "RRTConnect,RRT");
    EXPECT_THROW(planner.setChildren("RRTConnect,RRTConect"), Error);
    EXPECT_THROW(planner.setChildren("RRT,RRT"), Error);
    EXPECT_THROW(planner.setChildren("RRT,Portfolio"), Error);
    EXPECT_THROW(planner.setFallback("Dijkstra"), Error);
    EXPECT_THROW(planner.setScheduleFactor(-1.0), Error);
    EXPECT_THROW(planner.setSceneProviderName("no-such-provider"), Error);

    // OMPL's contract: setParam() returns false for a refused value, never throws, and the
    // value stays as it was.
    EXPECT_FALSE(planner.params().setParam("schedule_factor", "-1"));
    EXPECT_FALSE(planner.params().setParam("schedule_factor", "nan"));
    EXPECT_FALSE(planner.params().setParam("schedule_factor", "2x"));
    EXPECT_EQ(planner.getScheduleFactor(), 0.0);
    EXPECT_TRUE(planner.params().setParam("schedule_factor", "2"));
    EXPECT_EQ(planner.getScheduleFactor(), 2.0);
    takeRefusedParameterReason();
    EXPECT_FALSE(planner.params().setParam("children", "Nope"));
    EXPECT_EQ(takeRefusedParameterReason().rfind("unknown planner 'Nope' (known: ", 0),
              0u); // for the .cfg runner
    EXPECT_EQ(takeRefusedParameterReason(), "");
    EXPECT_EQ(planner.getChildren(), "RRTConnect,RRT");
    EXPECT_FALSE(planner.params().setParam("fallback", "Nope"));
    EXPECT_FALSE(planner.params().setParam("fallback", "Portfolio"));
    EXPECT_EQ(planner.getFallback(), "");
    EXPECT_FALSE(planner.params().setParam("scene_provider", "no-such-provider"));
    EXPECT_EQ(planner.getSceneProviderName(), "");
}

TEST_F(PortfolioPlannerTest, SetupBeforeAProblemDefinitionExists)
{
    ScopedProvider provider("boxes", makeNav2dSceneProvider(problem));
    PortfolioPlanner planner(context.si);
    planner.setup(); // as MoveIt does: no problem definition yet
    EXPECT_EQ(planner.children().size(), 4u);
    planner.setProblemDefinition(context.pdef);
    EXPECT_EQ(planner.solve(5.0), ompl::base::PlannerStatus::EXACT_SOLUTION);
}

TEST_F(PortfolioPlannerTest, ChildrenRestrictTheChoice)
{
    ScopedProvider provider("boxes", makeNav2dSceneProvider(problem));
    PortfolioPlanner planner(context.si);
    planner.setChildren("RRT,TRRT");
    planner.setProblemDefinition(context.pdef);
    ASSERT_EQ(planner.solve(5.0), ompl::base::PlannerStatus::EXACT_SOLUTION);
    const auto &ranking = planner.lastSelection().ranking;
    ASSERT_EQ(ranking.size(), 2u);
    EXPECT_TRUE(ranking.front() == "RRT" || ranking.front() == "TRRT");
}

TEST_F(PortfolioPlannerTest, WithoutSceneProviderFallsBackToTheSingleBestPlanner)
{
    PortfolioPlanner planner(context.si);
    planner.setProblemDefinition(context.pdef);
    ASSERT_EQ(planner.solve(5.0), ompl::base::PlannerStatus::EXACT_SOLUTION);
    const auto &selection = planner.lastSelection();
    EXPECT_NE(selection.fallbackReason.find("no scene provider"), std::string::npos)
        << selection.fallbackReason;
    EXPECT_EQ(selection.ranking.front(), defaultPredictor()->singleBestPlanner());
    EXPECT_EQ(defaultPredictor()->singleBestPlanner(), "RRTConnect"); // recorded in the shipped model
    ompl::base::PlannerData data(context.si);
    planner.getPlannerData(data);
    EXPECT_EQ(data.properties.at("fallback BOOLEAN"), "1");
    EXPECT_NE(data.properties.at("fallback reason VARCHAR(512)").find("no scene provider"),
              std::string::npos);
}

TEST_F(PortfolioPlannerTest, OmplDefaultFallbackRunsWhatSimpleSetupWouldRun)
{
    PortfolioPlanner planner(context.si);
    ASSERT_TRUE(planner.params().setParam("fallback", kOmplDefaultFallback));
    planner.setProblemDefinition(context.pdef);
    ASSERT_EQ(planner.solve(5.0), ompl::base::PlannerStatus::EXACT_SOLUTION);
    // What SimpleSetup would run without a planner: LBKPIECE1 for SE(2) with a goal state.
    const std::string omplDefault =
        ompl::tools::SelfConfig::getDefaultPlanner(context.pdef->getGoal())->getName();
    EXPECT_EQ(omplDefault, "LBKPIECE1");
    EXPECT_EQ(planner.lastSelection().ran, std::vector<std::string>{omplDefault});
    EXPECT_EQ(context.pdef->getSolutions().front().plannerName_, omplDefault);
}

TEST_F(PortfolioPlannerTest, UnreadableModelIsRefusedWhenSetAndTheOldModelStays)
{
    ScopedProvider provider("boxes", makeNav2dSceneProvider(problem));
    test::TempDirectory dir;
    test::writeBytes(dir.file("model.json"), "{\"format\": \"ompl_portfolio.model/1\", \"kind\"");
    PortfolioPlanner planner(context.si);
    try
    {
        planner.setModel(dir.file("model.json"));
        ADD_FAILURE() << "a truncated model was accepted";
    }
    catch (const Error &e)
    {
        EXPECT_NE(std::string(e.what()).find(dir.file("model.json")), std::string::npos) << e.what();
    }
    EXPECT_FALSE(planner.params().setParam("model", dir.file("model.json")));
    EXPECT_FALSE(planner.params().setParam("model", dir.file("missing.json")));
    EXPECT_EQ(planner.getModel(), "");
    planner.setProblemDefinition(context.pdef);
    ASSERT_EQ(planner.solve(5.0), ompl::base::PlannerStatus::EXACT_SOLUTION);
    EXPECT_TRUE(planner.lastSelection().fallbackReason.empty()) << planner.lastSelection().fallbackReason;
}

TEST_F(PortfolioPlannerTest, ABadModelThenTheDefaultLeavesNoStaleError)
{
    ScopedProvider provider("boxes", makeNav2dSceneProvider(problem));
    PortfolioPlanner planner(context.si);
    planner.setProblemDefinition(context.pdef);
    EXPECT_FALSE(planner.params().setParam("model", "/bad"));
    EXPECT_TRUE(planner.params().setParam("model", ""));
    ASSERT_EQ(planner.solve(5.0), ompl::base::PlannerStatus::EXACT_SOLUTION);
    EXPECT_TRUE(planner.lastSelection().fallbackReason.empty()) << planner.lastSelection().fallbackReason;
    // A good file after a bad one, then back to the default.
    test::TempDirectory dir;
    test::writeBytes(dir.file("model.json"), defaultModelText());
    EXPECT_TRUE(planner.params().setParam("model", dir.file("model.json")));
    EXPECT_EQ(planner.getModel(), dir.file("model.json"));
    planner.clear();
    context.pdef->clearSolutionPaths();
    ASSERT_EQ(planner.solve(5.0), ompl::base::PlannerStatus::EXACT_SOLUTION);
    EXPECT_TRUE(planner.lastSelection().fallbackReason.empty()) << planner.lastSelection().fallbackReason;
}

TEST_F(PortfolioPlannerTest, ModelOfAnotherFeatureSchemaFallsBack)
{
    ScopedProvider provider("boxes", makeNav2dSceneProvider(problem));
    GnnArchitecture architecture;
    architecture.nodeFeatures = featureCount(FeatureSchema::Spatial13);
    GraphOptions spatial{FeatureSchema::Spatial13, 4};
    auto model = std::make_shared<GnnModel>(architecture, spatial, PredictionTask::Regress,
                                            std::vector<std::string>{"RRT", "RRTConnect", "TRRT", "LazyRRT"});
    model->network().initialize(3);
    model->featureMean = Eigen::VectorXf::Zero(13);
    model->featureScale = Eigen::VectorXf::Ones(13);
    model->outputOffset = Eigen::VectorXf::Zero(4);
    model->outputScale = Eigen::VectorXf::Ones(4);
    PortfolioPlanner planner(context.si, model);
    planner.setProblemDefinition(context.pdef);
    ASSERT_EQ(planner.solve(5.0), ompl::base::PlannerStatus::EXACT_SOLUTION);
    EXPECT_FALSE(planner.lastSelection().fallbackReason.empty());
    EXPECT_EQ(planner.lastSelection().ranking.front(), "RRT"); // no "sbs" recorded: first planner
}

TEST_F(PortfolioPlannerTest, ThrowingSceneProviderFallsBack)
{
    PortfolioPlanner planner(context.si);
    planner.setSceneProvider(std::make_shared<ThrowingProvider>());
    planner.setProblemDefinition(context.pdef);
    ASSERT_EQ(planner.solve(5.0), ompl::base::PlannerStatus::EXACT_SOLUTION);
    EXPECT_NE(planner.lastSelection().fallbackReason.find("depth camera"), std::string::npos);
}

TEST_F(PortfolioPlannerTest, GoalRegionIsNotASceneButStillSolves)
{
    // A goal that is not a single state has no goal pose for the graph: fall back, don't fail.
    class NearGoal : public ompl::base::GoalRegion
    {
    public:
        NearGoal(const ompl::base::SpaceInformationPtr &si, ompl::base::ScopedState<> goal)
            : GoalRegion(si), goal_(std::move(goal))
        {
            setThreshold(0.05);
        }
        double distanceGoal(const ompl::base::State *state) const override
        {
            return si_->distance(state, goal_.get());
        }

    private:
        ompl::base::ScopedState<> goal_;
    };
    ompl::base::ScopedState<> goal(context.si);
    goal = context.pdef->getGoal()->as<ompl::base::GoalState>()->getState();
    context.pdef->setGoal(std::make_shared<NearGoal>(context.si, goal));
    PortfolioPlanner planner(context.si);
    planner.setSceneProvider(makeNav2dSceneProvider(problem));
    planner.setProblemDefinition(context.pdef);
    EXPECT_NE(planner.solve(5.0), ompl::base::PlannerStatus::CRASH);
    EXPECT_NE(planner.lastSelection().fallbackReason.find("single state"), std::string::npos);
}

TEST_F(PortfolioPlannerTest, ScheduleHandsOverToTheNextChildWhenTheFirstOverruns)
{
    const Nav2dProblem blocked = test::infeasibleProblem("blocked");
    Nav2dPlanningContext blockedContext = makePlanningContext(blocked);
    auto predictor =
        std::make_shared<FixedPredictor>(std::vector<std::string>{"RRT", "RRTConnect", "TRRT", "LazyRRT"},
                                         std::vector<double>{0.02, 0.01, 0.03, 0.04});
    PortfolioPlanner planner(blockedContext.si, predictor);
    planner.setSceneProvider(makeNav2dSceneProvider(blocked));
    planner.setScheduleFactor(2.0);
    planner.setProblemDefinition(blockedContext.pdef);
    EXPECT_NE(planner.solve(1.0), ompl::base::PlannerStatus::EXACT_SOLUTION);
    EXPECT_EQ(planner.lastSelection().ran,
              (std::vector<std::string>{"RRTConnect", "RRT", "TRRT", "LazyRRT"}));
    // Round 0 gives each of the four 2 x 0.01 s (the best prediction), round 1 0.04 s each: later
    // rounds (slices doubled, trees kept) start within the 1 s budget.
    EXPECT_GT(planner.lastSelection().slices, 8);

    // A child predicted more than 10 x slower than the best gets no slices.
    auto lopsided =
        std::make_shared<FixedPredictor>(std::vector<std::string>{"RRT", "RRTConnect", "TRRT", "LazyRRT"},
                                         std::vector<double>{0.02, 0.01, 0.03, 0.5});
    PortfolioPlanner cut(blockedContext.si, lopsided);
    cut.setSceneProvider(makeNav2dSceneProvider(blocked));
    cut.setScheduleFactor(2.0);
    cut.setProblemDefinition(blockedContext.pdef);
    EXPECT_NE(cut.solve(0.5), ompl::base::PlannerStatus::EXACT_SOLUTION);
    EXPECT_EQ(cut.lastSelection().ran, (std::vector<std::string>{"RRTConnect", "RRT", "TRRT"}));

    planner.setScheduleFactor(0.0); // off: only the predicted-fastest child runs
    planner.clear();
    blockedContext.pdef->clearSolutionPaths();
    EXPECT_NE(planner.solve(0.2), ompl::base::PlannerStatus::EXACT_SOLUTION);
    EXPECT_EQ(planner.lastSelection().ran, std::vector<std::string>{"RRTConnect"});
    EXPECT_EQ(planner.lastSelection().slices, 1);
}

TEST_F(PortfolioPlannerTest, AnAlreadyTerminatedConditionReturnsAtOnce)
{
    ScopedProvider provider("boxes", makeNav2dSceneProvider(problem));
    PortfolioPlanner planner(context.si);
    planner.setProblemDefinition(context.pdef);
    const auto status = planner.solve(ompl::base::plannerAlwaysTerminatingCondition());
    EXPECT_EQ(status, ompl::base::PlannerStatus::TIMEOUT);
    EXPECT_TRUE(planner.lastSelection().ran.empty()); // no child was started
    EXPECT_FALSE(context.pdef->hasSolution());
}

TEST_F(PortfolioPlannerTest, AShortLimitIsHonouredAndOnlyExactSolutionsCount)
{
    const Nav2dProblem blocked = test::infeasibleProblem("blocked");
    Nav2dPlanningContext blockedContext = makePlanningContext(blocked);
    PortfolioPlanner planner(blockedContext.si);
    planner.setSceneProvider(makeNav2dSceneProvider(blocked));
    planner.setProblemDefinition(blockedContext.pdef);
    const ompl::time::point start = ompl::time::now();
    const auto status = planner.solve(0.1);
    // Generous bound: only a planner ignoring the condition would take seconds.
    EXPECT_LT(ompl::time::seconds(ompl::time::now() - start), 2.0);
    EXPECT_NE(status, ompl::base::PlannerStatus::EXACT_SOLUTION);
    EXPECT_FALSE(blockedContext.pdef->hasExactSolution());
}

TEST_F(PortfolioPlannerTest, ClearBetweenRunsStartsAFreshChild)
{
    ScopedProvider provider("boxes", makeNav2dSceneProvider(problem));
    PortfolioPlanner planner(context.si);
    planner.setProblemDefinition(context.pdef);
    for (int run = 0; run < 3; ++run)
    {
        planner.clear();
        context.pdef->clearSolutionPaths();
        ASSERT_EQ(planner.solve(5.0), ompl::base::PlannerStatus::EXACT_SOLUTION) << run;
        ompl::base::PlannerData data(context.si);
        planner.getPlannerData(data);
        EXPECT_GT(data.numVertices(), 0u);
        EXPECT_EQ(planner.lastSelection().ran.size(), 1u);
    }
    planner.clear();
    for (const auto &child : planner.children())
    {
        ompl::base::PlannerData data(context.si);
        child->getPlannerData(data);
        EXPECT_EQ(data.numVertices(), 0u) << child->getName(); // every child's tree was dropped
    }
}

namespace
{
    /// A state of the block inside the problem's first obstacle.
    ompl::base::ScopedState<> stateInFirstObstacle(const Nav2dPlanningContext &context,
                                                   const Nav2dProblem &problem)
    {
        ompl::base::ScopedState<ompl::base::SE2StateSpace> state(context.si);
        state->setX(problem.obstacles.front().pose.x);
        state->setY(problem.obstacles.front().pose.y);
        state->setYaw(0.0);
        return ompl::base::ScopedState<>(state);
    }

    std::vector<std::string> paperPlanners()
    {
        return {"RRT", "RRTConnect", "TRRT", "LazyRRT"};
    }
} // namespace

TEST_F(PortfolioPlannerTest, AFallbackSetAfterSetupRuns)
{
    PortfolioPlanner planner(context.si); // no scene provider: every solve falls back
    planner.setProblemDefinition(context.pdef);
    planner.setup();
    EXPECT_EQ(planner.children().size(), 4u);
    ASSERT_TRUE(planner.params().setParam("fallback", "PRM"));
    ASSERT_EQ(planner.solve(5.0), ompl::base::PlannerStatus::EXACT_SOLUTION);
    EXPECT_EQ(planner.lastSelection().ran, std::vector<std::string>{"PRM"});
    EXPECT_EQ(context.pdef->getSolutions().front().plannerName_, "PRM");
    ompl::base::PlannerData data(context.si);
    planner.getPlannerData(data);
    EXPECT_EQ(data.properties.at("chosen planner VARCHAR(128)"), "PRM");
    EXPECT_EQ(planner.childNames()[std::stoul(data.properties.at("chosen planner index INTEGER"))], "PRM");
}

TEST_F(PortfolioPlannerTest, AFallbackWhoseNameDiffersFromItsRegistryNameRuns)
{
    // AnytimePathShortening calls itself "APS": children are looked up by registry name.
    PortfolioPlanner planner(context.si);
    planner.setFallback("AnytimePathShortening");
    planner.setProblemDefinition(context.pdef);
    ASSERT_EQ(planner.solve(1.0), ompl::base::PlannerStatus::EXACT_SOLUTION); // APS uses all of its time
    EXPECT_EQ(planner.lastSelection().ran, std::vector<std::string>{"AnytimePathShortening"});
    std::vector<std::string> expected = defaultPredictor()->planners();
    expected.push_back("AnytimePathShortening"); // the fallback joins the model's children
    EXPECT_EQ(planner.childNames(), expected);
}

TEST_F(PortfolioPlannerTest, ScheduleWithAnInvalidStartStopsEvenIfOnlyASolutionWouldStopIt)
{
    auto predictor =
        std::make_shared<FixedPredictor>(paperPlanners(), std::vector<double>{0.02, 0.01, 0.03, 0.04});
    PortfolioPlanner planner(context.si, predictor);
    planner.setSceneProvider(makeNav2dSceneProvider(problem));
    planner.setScheduleFactor(2.0);
    context.pdef->clearStartStates();
    context.pdef->addStartState(stateInFirstObstacle(context, problem));
    planner.setProblemDefinition(context.pdef);
    // Only an exact solution (never possible) or, as a safety net for the test, 30 s end it.
    const auto condition = ompl::base::plannerOrTerminationCondition(
        ompl::base::exactSolnPlannerTerminationCondition(context.pdef),
        ompl::base::timedPlannerTerminationCondition(30.0));
    EXPECT_EQ(planner.solve(condition), ompl::base::PlannerStatus::INVALID_START);
    // Found before any child ran (as it is for an invalid goal, which crashes OMPL's FMT).
    EXPECT_EQ(planner.lastSelection().slices, 0);
    EXPECT_TRUE(planner.lastSelection().ran.empty());
    EXPECT_FALSE(planner.lastSelection().ranking.empty()); // the decision is still logged
}

TEST_F(PortfolioPlannerTest, APreTerminatedSolveReportsNoOldTree)
{
    ScopedProvider provider("boxes", makeNav2dSceneProvider(problem));
    PortfolioPlanner planner(context.si);
    planner.setProblemDefinition(context.pdef);
    ASSERT_EQ(planner.solve(5.0), ompl::base::PlannerStatus::EXACT_SOLUTION);
    context.pdef->clearSolutionPaths();
    EXPECT_EQ(planner.solve(ompl::base::plannerAlwaysTerminatingCondition()),
              ompl::base::PlannerStatus::TIMEOUT);
    ompl::base::PlannerData data(context.si);
    planner.getPlannerData(data);
    EXPECT_EQ(data.numVertices(), 0u);
    EXPECT_EQ(data.properties.at("children run INTEGER"), "0");
}

TEST_F(PortfolioPlannerTest, NonFiniteWeightsGiveTheFallbackNeverAChoice)
{
    ScopedProvider provider("boxes", makeNav2dSceneProvider(problem));
    auto model = std::make_shared<GnnModel>(GnnArchitecture{}, GraphOptions{}, PredictionTask::Regress,
                                            paperPlanners());
    model->network().initialize(3);
    for (float &w : model->network().parameters())
        w = 1e30f; // as a weight of 1e300 in a file becomes: overflowing sums, NaN scores
    PortfolioPlanner planner(context.si, model);
    planner.setProblemDefinition(context.pdef);
    ASSERT_EQ(planner.solve(5.0), ompl::base::PlannerStatus::EXACT_SOLUTION);
    const auto &selection = planner.lastSelection();
    EXPECT_TRUE(selection.fallbackReason.find("non-finite") != std::string::npos ||
                selection.fallbackReason.find("absurd") != std::string::npos)
        << selection.fallbackReason;
    EXPECT_TRUE(std::isnan(selection.predictedSeconds.front()));
}

TEST_F(PortfolioPlannerTest, AbsurdPredictionsFallBackWithoutARecord)
{
    ScopedProvider provider("boxes", makeNav2dSceneProvider(problem));
    auto predictor =
        std::make_shared<FixedPredictor>(paperPlanners(), std::vector<double>{1e-52, 0.01, 0.03, 1e269});
    PortfolioPlanner planner(context.si, predictor);
    planner.setProblemDefinition(context.pdef);
    ASSERT_EQ(planner.solve(5.0), ompl::base::PlannerStatus::EXACT_SOLUTION);
    EXPECT_NE(planner.lastSelection().fallbackReason.find("absurd"), std::string::npos)
        << planner.lastSelection().fallbackReason;
}

TEST_F(PortfolioPlannerTest, TheShippedModelKnowsWhatItWasTrainedOn)
{
    ScopedProvider provider("boxes", makeNav2dSceneProvider(problem));
    PortfolioPlanner planner(context.si);
    planner.setup();
    ASSERT_NE(planner.applicability(), nullptr) << "the compiled-in model has no applicability section";
    EXPECT_EQ(planner.applicability()->sceneKinds, std::vector<std::string>{"planar"});
    EXPECT_EQ(planner.applicability()->stateSpace, "SE2");

    // Ten barriers: more than the training data ever had.
    Nav2dProblem crowded = problem;
    crowded.id = "crowded";
    crowded.obstacles.clear();
    for (int i = 0; i < 10; ++i)
        crowded.obstacles.push_back(PlanarBox{PlanarPose{0.05 + 0.08 * i, 0.2, 0.0}, 0.02, 0.3});
    Nav2dPlanningContext crowdedContext = makePlanningContext(crowded);
    PortfolioPlanner outside(crowdedContext.si);
    outside.setSceneProvider(makeNav2dSceneProvider(crowded));
    outside.setProblemDefinition(crowdedContext.pdef);
    outside.solve(1.0);
    EXPECT_NE(outside.lastSelection().fallbackReason.find("outside the training range"), std::string::npos)
        << outside.lastSelection().fallbackReason;
}

TEST_F(PortfolioPlannerTest, PredictionsAreClampedToTheLabelRangeAndAbsurdOnesFallBack)
{
    ScopedProvider provider("boxes", makeNav2dSceneProvider(problem));
    auto record = std::make_shared<Applicability>();
    PortfolioPlanner probe(context.si);
    probe.setup();
    ASSERT_NE(probe.applicability(), nullptr);
    *record = *probe.applicability(); // the shipped model's record: labels up to 1 s
    ASSERT_EQ(record->labelMaxSeconds, 1.0);

    auto slow =
        std::make_shared<FixedPredictor>(paperPlanners(), std::vector<double>{0.02, 0.01, 0.03, 40.0});
    PortfolioPlanner clamped(context.si, slow);
    clamped.setApplicability(record);
    clamped.setProblemDefinition(context.pdef);
    ASSERT_EQ(clamped.solve(5.0), ompl::base::PlannerStatus::EXACT_SOLUTION);
    ASSERT_TRUE(clamped.lastSelection().fallbackReason.empty()) << clamped.lastSelection().fallbackReason;
    EXPECT_EQ(clamped.lastSelection().ranking.back(), "LazyRRT");
    EXPECT_NEAR(clamped.lastSelection().predictedSeconds.back(),
                record->labelMaxSeconds * record->clampMargin, 1e-9);

    auto absurd =
        std::make_shared<FixedPredictor>(paperPlanners(), std::vector<double>{0.02, 0.01, 0.03, 1e5});
    PortfolioPlanner refused(context.si, absurd);
    refused.setApplicability(record);
    context.pdef->clearSolutionPaths();
    refused.setProblemDefinition(context.pdef);
    ASSERT_EQ(refused.solve(5.0), ompl::base::PlannerStatus::EXACT_SOLUTION);
    EXPECT_NE(refused.lastSelection().fallbackReason.find("outside the label range"), std::string::npos)
        << refused.lastSelection().fallbackReason;
}

TEST_F(PortfolioPlannerTest, TheSwitchMarginKeepsThePreferredPlannerUnlessAnotherIsClearlyFaster)
{
    ScopedProvider provider("boxes", makeNav2dSceneProvider(problem));
    PortfolioPlanner probe(context.si);
    probe.setup();
    ASSERT_NE(probe.applicability(), nullptr);
    auto record = std::make_shared<Applicability>(*probe.applicability());
    record->preferredPlanner = "TRRT";
    record->switchMargin = 3.0;
    // RRTConnect is predicted 2 x faster than TRRT: within the margin, TRRT runs.
    auto close = std::make_shared<FixedPredictor>(paperPlanners(), std::vector<double>{0.05, 0.01, 0.02, 0.04});
    PortfolioPlanner keeps(context.si, close);
    keeps.setApplicability(record);
    keeps.setProblemDefinition(context.pdef);
    ASSERT_EQ(keeps.solve(5.0), ompl::base::PlannerStatus::EXACT_SOLUTION);
    EXPECT_EQ(keeps.lastSelection().ranking, (std::vector<std::string>{"TRRT", "RRTConnect", "LazyRRT", "RRT"}));
    EXPECT_NEAR(keeps.lastSelection().predictedSeconds.front(), 0.02, 1e-12); // the model's own time
    // 4 x faster: beyond the margin, the prediction decides.
    auto clear = std::make_shared<FixedPredictor>(paperPlanners(), std::vector<double>{0.05, 0.005, 0.02, 0.04});
    PortfolioPlanner switches(context.si, clear);
    switches.setApplicability(record);
    context.pdef->clearSolutionPaths();
    switches.setProblemDefinition(context.pdef);
    ASSERT_EQ(switches.solve(5.0), ompl::base::PlannerStatus::EXACT_SOLUTION);
    EXPECT_EQ(switches.lastSelection().ranking.front(), "RRTConnect");
}

TEST_F(PortfolioPlannerTest, ADecisionIsCachedPerSceneAndReportedAsSuch)
{
    ScopedProvider provider("boxes", makeNav2dSceneProvider(problem));
    PortfolioPlanner planner(context.si);
    planner.setProblemDefinition(context.pdef);
    ASSERT_EQ(planner.solve(5.0), ompl::base::PlannerStatus::EXACT_SOLUTION);
    const PortfolioPlanner::Selection cold = planner.lastSelection();
    EXPECT_FALSE(cold.cached);
    for (int run = 0; run < 2; ++run)
    {
        planner.clear(); // as ompl::tools::Benchmark does before every run
        context.pdef->clearSolutionPaths();
        ASSERT_EQ(planner.solve(5.0), ompl::base::PlannerStatus::EXACT_SOLUTION);
        EXPECT_TRUE(planner.lastSelection().cached);
        EXPECT_EQ(planner.lastSelection().ranking, cold.ranking);
        EXPECT_EQ(planner.lastSelection().predictedSeconds, cold.predictedSeconds);
        ompl::base::PlannerData data(context.si);
        planner.getPlannerData(data);
        EXPECT_EQ(data.properties.at("selection cached BOOLEAN"), "1");
    }
    // Another goal is another problem.
    ompl::base::ScopedState<ompl::base::SE2StateSpace> goal(context.si);
    goal->setX(problem.goal.x);
    goal->setY(problem.goal.y);
    goal->setYaw(problem.goal.theta + 0.5);
    context.pdef->setGoalState(goal);
    planner.clear();
    planner.solve(5.0);
    EXPECT_FALSE(planner.lastSelection().cached);
    // A new model forgets every decision.
    planner.setModel("");
    planner.setChildren("RRT,RRTConnect");
    planner.clear();
    planner.solve(5.0);
    EXPECT_FALSE(planner.lastSelection().cached);
}

TEST_F(PortfolioPlannerTest, SolveWithoutAProblemDefinitionIsAnError)
{
    PortfolioPlanner planner(context.si);
    planner.setup();
    EXPECT_THROW(planner.solve(0.1), Error);
}
