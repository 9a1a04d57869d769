// SPDX-License-Identifier: BSD-3-Clause
// What the arm predictor reads from an arm problem (Scene::robot, the arm's hand-made features,
// the joint branch's inputs) and what the PortfolioPlanner does with an arm no model knows.
#include "ompl_portfolio/core/Strings.h"
#include "ompl_portfolio/dataset/RuntimeDataset.h"
#include "ompl_portfolio/graph/ProblemFeatures.h"
#include "ompl_portfolio/nn/train/Calibration.h"
#include "ompl_portfolio/nn/GnnModel.h"
#include "ompl_portfolio/nn/DefaultModel.h"
#include "ompl_portfolio/nn/ModelRegistry.h"
#include "ompl_portfolio/planning/PortfolioPlanner.h"
#include "ompl_portfolio/problems/ArmFamily.h"
#include "ompl_portfolio/problems/ArmMoveIt.h"
#include "ompl_portfolio/problems/ProblemFamily.h"
#include "ompl_portfolio/robot/ArmSceneProvider.h"
#include "support/ErrorOf.h"
#include "support/TempDirectory.h"

#include <ompl/base/goals/GoalSpace.h>
#include <ompl/base/terminationconditions/IterationTerminationCondition.h>

#include <gtest/gtest.h>

#include <cmath>

namespace
{
    using namespace ompl_portfolio;
    using test::errorOf;

    const ArmFamilyProblem &armProblem(std::uint64_t index)
    {
        static const std::vector<ProblemPtr> problems = []
        {
            std::vector<ProblemPtr> out;
            for (std::uint64_t i = 0; i < 2; ++i) // index 0: Fetch, 1: Panda (ArmGenerator's order)
                out.push_back(problemFamilies().get("arm").generate(11, i));
            return out;
        }();
        return dynamic_cast<const ArmFamilyProblem &>(*problems.at(index));
    }

    /// A PortfolioPlanner set up on `problem` with its own scene provider; the model registry
    /// picks the model.
    std::shared_ptr<PortfolioPlanner> portfolioFor(const Problem &problem)
    {
        const PlanningContext context = problem.planningContext();
        auto planner = std::make_shared<PortfolioPlanner>(context.si);
        planner->setSceneProvider(problem.sceneProvider());
        planner->setProblemDefinition(context.pdef);
        planner->setup();
        return planner;
    }

    TEST(ArmPredictionInputs, SceneCarriesRobotJointsAndTips)
    {
        for (std::uint64_t i = 0; i < 2; ++i)
        {
            const ArmFamilyProblem &arm = armProblem(i);
            const Scene scene = arm.scene();
            ASSERT_TRUE(scene.robot.has_value());
            EXPECT_EQ(scene.robot->robot, arm.robot().model.name());
            EXPECT_EQ(sceneKind(scene), "arm:" + arm.robot().model.name());
            EXPECT_EQ(scene.robot->start, arm.start());
            EXPECT_EQ(scene.robot->goal, arm.goal());
            // The start tip is the last group joint's child link, posed by forward kinematics.
            const robot::RobotModel &model = arm.robot().model;
            const int tip = model.joints()[arm.group().jointIndices().back()].childLink;
            const Eigen::Vector3d expected =
                model.forwardKinematics(arm.fullConfiguration(arm.start()))[static_cast<std::size_t>(tip)]
                    .translation();
            EXPECT_LT((scene.robot->startTip - expected).norm(), 1e-12);
            EXPECT_GT((scene.robot->goalTip - scene.robot->startTip).norm(), 0.0);
        }
    }

    TEST(ArmPredictionInputs, FingerprintTellsGoalsApart)
    {
        // Two problems in one scene from one start differ only by the goal: the PortfolioPlanner
        // caches decisions per fingerprint, so the goal must be in it.
        const Scene scene = armProblem(0).scene();
        ASSERT_TRUE(scene.robot.has_value());
        RobotQuery moved = scene.robot.value();
        moved.goal.at(0) += 0.1;
        Scene other = scene;
        other.robot = std::move(moved);
        EXPECT_NE(sceneFingerprint(scene), sceneFingerprint(other));
        Scene planar;
        planar.bounds = Eigen::AlignedBox3d(Eigen::Vector3d::Zero(), Eigen::Vector3d::Ones());
        EXPECT_EQ(sceneKind(planar), "planar");
        planar.dimension = 3;
        EXPECT_EQ(sceneKind(planar), "spatial");
    }

    TEST(ArmPredictionInputs, ArmFeaturesAreFiniteAndMeasureTheMove)
    {
        const ArmFamilyProblem &arm = armProblem(1);
        const Scene scene = arm.scene();
        EXPECT_EQ(featureSetOf(scene), FeatureSet::Arm);
        const std::vector<float> f = handMadeFeatures(scene);
        const std::vector<std::string> &names = handMadeFeatureNames(FeatureSet::Arm);
        ASSERT_EQ(f.size(), names.size());
        for (std::size_t i = 0; i < f.size(); ++i)
            EXPECT_TRUE(std::isfinite(f[i])) << names[i];
        auto at = [&](const std::string &name)
        { return f[static_cast<std::size_t>(std::find(names.begin(), names.end(), name) - names.begin())]; };
        EXPECT_EQ(at("obstacles"), static_cast<float>(arm.obstacles().size()));
        double squared = 0;
        for (std::size_t j = 0; j < arm.start().size(); ++j)
            squared += (arm.goal()[j] - arm.start()[j]) * (arm.goal()[j] - arm.start()[j]);
        EXPECT_NEAR(at("joint_distance"), std::sqrt(squared), 1e-5);
        EXPECT_NEAR(at("tip_travel"), (scene.robot->goalTip - scene.robot->startTip).norm(), 1e-5);
        // The tip lies outside every obstacle at a valid start: positive clearance, within reach.
        EXPECT_GT(at("start_tip_clearance"), 0.0f);
        EXPECT_LE(at("start_tip_clearance"), 1.2f);
        EXPECT_EQ(featureSetOfNames(names, "test"), FeatureSet::Arm);
        EXPECT_NE(errorOf([] { featureSetOfNames({"obstacles"}, "model 'x'"); }).find("model 'x'"),
                  std::string::npos);
    }

    TEST(ArmPredictionInputs, GoalRegionGivesNoGoalJointsAndClearErrors)
    {
        const ArmFamilyProblem &arm = armProblem(0);
        const PlanningContext context = arm.planningContext();
        // A goal that is not a state (a region of the joint space).
        auto region = std::make_shared<ompl::base::GoalSpace>(context.si);
        region->setSpace(context.si->getStateSpace());
        context.pdef->setGoal(region);
        const Scene scene = arm.sceneProvider()->sceneFor(*context.pdef);
        ASSERT_TRUE(scene.robot.has_value());
        EXPECT_TRUE(scene.robot->goal.empty());
        EXPECT_EQ(scene.robot->goalTip, scene.robot->startTip);
        EXPECT_NE(errorOf([&] { handMadeFeatures(scene); }).find("group 'arm'"), std::string::npos);

        GnnArchitecture a;
        a.nodeFeatures = featureCount(FeatureSchema::Spatial13);
        a.globalInputs = 14;
        a.globalBranch = {8};
        a.outputs = 2;
        const GnnModel model(a, GraphOptions{FeatureSchema::Spatial13, 4}, PredictionTask::Regress,
                             {"RRTConnect", "RRT"}, GlobalFeatures::Joints);
        EXPECT_NE(errorOf([&] { model.predict(scene); }).find("7 start and goal joint values"),
                  std::string::npos);
        const std::vector<float> inputs = model.globalInputsOf(arm.scene());
        ASSERT_EQ(inputs.size(), 14u);
        EXPECT_FLOAT_EQ(inputs[0], static_cast<float>(arm.start()[0]));
        EXPECT_FLOAT_EQ(inputs[7], static_cast<float>(arm.goal()[0]));
        EXPECT_EQ(model.predict(arm.scene()).size(), 2u);
        a.globalInputs = 13;
        EXPECT_NE(errorOf(
                      [&]
                      {
                          GnnModel(a, GraphOptions{FeatureSchema::Spatial13, 4}, PredictionTask::Regress,
                                   {"RRTConnect", "RRT"}, GlobalFeatures::Joints);
                      })
                      .find("positive even count"),
                  std::string::npos);
    }

    TEST(ArmPredictionInputs, PortfolioFallsBackNamingTheRobotNoModelKnows)
    {
        // A user's own robot (the test robot boxbot, which no model is trained on) next to a box.
        const std::string robots = std::string(OMPL_PORTFOLIO_SOURCE_DIR) + "/tests/data/robots/";
        const ProblemPtr problem = problemFromLine(
            R"({"format":"ompl_portfolio.problem/1","id":"boxbot-0","family":"arm","robot":{"urdf":")" +
            robots + R"(boxbot.urdf","srdf":")" + robots +
            R"(boxbot.srdf"},"group":"arm","obstacles":[{"name":"crate","shape":"box","size":[0.2,0.2,0.2],)"
            R"("position":[-0.6,0,0.3],"orientation":[1,0,0,0]}],"start":[0,0,0,0],"goal":[1,0.5,0.5,0],"generator":{}})");
        const auto &arm = dynamic_cast<const ArmFamilyProblem &>(*problem);
        ASSERT_EQ(sceneKind(arm.scene()), "arm:boxbot");
        ASSERT_TRUE(ModelRegistry::instance().find("arm:boxbot", "JointGroup") == nullptr);
        const auto planner = portfolioFor(arm);
        planner->solve(ompl::base::IterationTerminationCondition(50));
        const std::string &reason = planner->lastSelection().fallbackReason;
        EXPECT_NE(reason.find("no registered model fits arm:boxbot scenes in JointGroup"), std::string::npos)
            << reason;
        EXPECT_NE(reason.find("the compiled-in default model: planar in SE2"), std::string::npos) << reason;
    }

    TEST(ModelRegistry, RefusesFilesItCannotChooseAndDescribesWhatItHas)
    {
        ModelRegistry &registry = ModelRegistry::instance();
        EXPECT_NE(errorOf([&] { registry.add("/nonexistent/arm.json"); }).find("/nonexistent/arm.json"),
                  std::string::npos);
        const std::string noRecord =
            std::string(OMPL_PORTFOLIO_SOURCE_DIR) + "/tests/data/gnn_model_without_aggregation_fields.json";
        EXPECT_NE(errorOf([&] { registry.add(noRecord); }).find("no applicability record"),
                  std::string::npos);
        EXPECT_NE(registry.describe().find("the compiled-in default model: planar in SE2"),
                  std::string::npos);
        EXPECT_EQ(registry.forSpace("SE2")->origin, "the compiled-in default model");
        EXPECT_TRUE(registry.find("planar", "SE2") != nullptr);
        EXPECT_TRUE(registry.find("arm:nobody", "JointGroup") == nullptr);
    }
    TEST(ModelRegistry, HoldsTheDefaultAndEveryFurtherCompiledInModelWithItsRecord)
    {
        std::vector<std::string> compiledOrigins;
        for (const RegisteredModel &model : ModelRegistry::instance().models())
            if (model.origin.rfind("the compiled-in", 0) == 0)
            {
                compiledOrigins.push_back(model.origin);
                EXPECT_TRUE(model.applicability != nullptr) << model.origin;
                EXPECT_TRUE(model.predictor != nullptr) << model.origin;
            }
        ASSERT_EQ(compiledOrigins.size(), 1 + compiledModels().size());
        EXPECT_EQ(compiledOrigins.back(), "the compiled-in default model"); // the last resort, asked last
        for (std::size_t i = 0; i < compiledModels().size(); ++i)
        {
            EXPECT_EQ(compiledOrigins[compiledModels().size() - 1 - i],
                      "the compiled-in model " + compiledModels()[i].fileName);
            EXPECT_FALSE(compiledModels()[i].text().empty());
        }
    }

    /// 24 generated arm problems (both robots) with made-up labels, split 16 / 8.
    struct ArmData
    {
        RuntimeDataset dataset;
        DatasetSplit split;
    };

    const ArmData &armData()
    {
        static const ArmData data = []
        {
            ArmData d;
            d.dataset.planners = {"RRTConnect", "RRT"};
            d.dataset.timeoutSeconds = 10.0;
            d.dataset.fingerprint = "00000000000000aa";
            for (std::uint64_t i = 0; i < 24; ++i)
            {
                LabelledProblem p;
                p.problem = problemFamilies().get("arm").generate(11, i);
                p.meanSeconds = {0.01 * static_cast<double>(i + 1), 1.0};
                p.solvedRuns = {1, 1};
                p.runs = {1, 1};
                d.dataset.problems.push_back(p);
                (i < 16 ? d.split.train : d.split.validation).push_back(i);
            }
            return d;
        }();
        return data;
    }

    TEST(ArmPredictionInputs, ApplicabilityRecordsTheRobotsAndRefusesOtherScenes)
    {
        const RuntimeDataset &dataset = armData().dataset;
        const DatasetSplit &split = armData().split;
        const Applicability record = calibrateApplicability(dataset, split, "JointGroup");
        EXPECT_EQ(record.sceneKinds, (std::vector<std::string>{"arm:fetch_arm", "arm:panda_arm"}));
        EXPECT_EQ(record.featureNames, handMadeFeatureNames(FeatureSet::Arm));
        for (std::size_t i : split.validation)
            EXPECT_EQ(record.outsideReason(dataset.problems[i].problem->scene(), "JointGroup"), "");
        const Applicability read = Applicability::fromJsonText(record.toJsonText(), "arm.json");
        EXPECT_EQ(read.sceneKinds, record.sceneKinds);
        EXPECT_EQ(read.featureNames, record.featureNames);

        Scene other = dataset.problems[0].problem->scene();
        other.robot->robot = "ur5";
        EXPECT_NE(
            record.outsideReason(other, "JointGroup").find("of robot 'ur5', which no training problem had"),
            std::string::npos)
            << record.outsideReason(other, "JointGroup");
        Scene planar;
        planar.bounds = Eigen::AlignedBox3d(Eigen::Vector3d::Zero(), Eigen::Vector3d::Ones());
        EXPECT_NE(record.outsideReason(planar, "SE2")
                      .find("trained on arm scenes of robot 'fetch_arm' and arm scenes of robot 'panda_arm'"),
                  std::string::npos);
        // A record whose robots field is malformed is a one-line error naming the field.
        std::string text = record.toJsonText();
        text.replace(text.find("\"robots\":["), 10, "\"robots\":[1,");
        EXPECT_NE(
            errorOf([&] { Applicability::fromJsonText(text, "arm.json"); }).find("'applicability.robots'"),
            std::string::npos);
    }
    TEST(ModelRegistry, ArmAndPlanarProblemsEachGetTheirModelInOneProcess)
    {
        // An installed arm model: a small joint-branch network with a record calibrated on arm data.
        GnnArchitecture a;
        a.nodeFeatures = featureCount(FeatureSchema::Spatial13);
        a.edgeConv = {{8}};
        a.globalInputs = 14;
        a.globalBranch = {8};
        a.head = {8};
        a.outputs = 2;
        GnnModel model(a, GraphOptions{FeatureSchema::Spatial13, 4}, PredictionTask::Regress,
                       {"SBL", "BiEST"}, GlobalFeatures::Joints);
        model.network().initialize(3);
        const Applicability record = calibrateApplicability(armData().dataset, armData().split, "JointGroup");
        const test::TempDirectory dir;
        test::writeBytes(dir.file("arm.json"), withApplicability(model.toText(), record, "arm test model"));
        ModelRegistry::instance().add(dir.file("arm.json"));
        EXPECT_EQ(ModelRegistry::instance().forSpace("JointGroup")->origin, dir.file("arm.json"));

        // An arm problem the record fits (a validation problem) runs the arm model's choice.
        const ProblemPtr &armProblem = armData().dataset.problems[armData().split.validation.front()].problem;
        const PlanningContext arm = armProblem->planningContext();
        PortfolioPlanner armPlanner(arm.si);
        armPlanner.setSceneProvider(armProblem->sceneProvider());
        armPlanner.setProblemDefinition(arm.pdef);
        armPlanner.setup();
        EXPECT_EQ(armPlanner.getChildren(), "SBL,BiEST");
        armPlanner.solve(ompl::base::IterationTerminationCondition(50));
        EXPECT_EQ(armPlanner.lastSelection().fallbackReason, "");
        EXPECT_EQ(armPlanner.lastSelection().ranking.size(), 2u);

        // A nav2d problem in the same process still gets the compiled-in planar model.
        const auto planarPlanner = portfolioFor(*problemFamilies().get("nav2d").generate(7, 0));
        EXPECT_NE(planarPlanner->getChildren(), "SBL,BiEST");
        planarPlanner->solve(ompl::base::IterationTerminationCondition(50));
        EXPECT_EQ(planarPlanner->lastSelection().fallbackReason, "");
        EXPECT_EQ(ModelRegistry::instance().forSpace("SE2")->origin, "the compiled-in default model");
    }

    // Issue 14's user story: a MoveIt scene + request of a user's own (the shipped Panda at a
    // table with clutter) planned through the public API with the compiled-in arm model, and a
    // planar problem with the planar model, in one process.
    TEST(ModelRegistry, CompiledInArmModelPlansAMoveItProblemBesideThePlanarModel)
    {
        const std::string source = OMPL_PORTFOLIO_SOURCE_DIR;
        const auto problem =
            armProblemFromMoveIt("panda_table_clutter", "panda/panda_arm.urdf", "panda/panda_arm.srdf",
                                 source + "/data/moveit/panda_table_clutter_scene.yaml",
                                 source + "/data/moveit/panda_table_request.yaml");
        const auto model = ModelRegistry::instance().find(sceneKind(problem->scene()), "JointGroup");
        if (model == nullptr || model->origin.rfind("the compiled-in model ", 0) != 0)
            GTEST_SKIP() << "built without a compiled-in Panda model (OMPL_PORTFOLIO_COMPILED_MODELS)";
        const auto armPlanner = portfolioFor(*problem);
        EXPECT_EQ(armPlanner->getChildren(), joined(model->predictor->planners(), ","));
        EXPECT_EQ(armPlanner->solve(10.0), ompl::base::PlannerStatus::EXACT_SOLUTION);
        EXPECT_EQ(armPlanner->lastSelection().fallbackReason, "");
        EXPECT_TRUE(std::isfinite(armPlanner->lastSelection().predictedSeconds.front()));

        const auto planarPlanner = portfolioFor(*problemFamilies().get("nav2d").generate(7, 0));
        EXPECT_EQ(planarPlanner->solve(5.0), ompl::base::PlannerStatus::EXACT_SOLUTION);
        EXPECT_EQ(planarPlanner->lastSelection().fallbackReason, "");
        EXPECT_EQ(ModelRegistry::instance().forSpace("SE2")->origin, "the compiled-in default model");
    }
} // namespace
