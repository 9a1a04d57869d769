// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_portfolio/problems/RigidBodyFamily.h"

#include "ompl_portfolio/benchmark/BenchmarkExperiments.h"
#include "ompl_portfolio/core/Error.h"
#include "ompl_portfolio/dataset/LabelDatabase.h"
#include "ompl_portfolio/dataset/RuntimeDataset.h"
#include "ompl_portfolio/label/RuntimeLabeller.h"
#include "ompl_portfolio/problems/ProblemFamily.h"
#include "ompl_portfolio/problems/ProblemFile.h"
#include "support/TempDirectory.h"

#include <ompl/base/goals/GoalState.h>

#include <gtest/gtest.h>

#include <set>

namespace
{
    using namespace ompl_portfolio;
    using test::TempDirectory;

    std::string errorOf(const std::string &line)
    {
        try
        {
            problemFromLine(line);
        }
        catch (const Error &e)
        {
            return e.what();
        }
        return "";
    }

    TEST(RigidBodyFamily, GeneratorIsDeterministicPerSeedAndIndex)
    {
        const RigidBodyBoxGenerator generator;
        EXPECT_EQ(generator.generate(3, 1).toJsonLine(), generator.generate(3, 1).toJsonLine());
        EXPECT_NE(generator.generate(3, 1).toJsonLine(), generator.generate(3, 2).toJsonLine());
        EXPECT_NE(generator.generate(3, 1).toJsonLine(), generator.generate(4, 1).toJsonLine());
        EXPECT_EQ(generator.generate(3, 1).id(), "rigid-body-s3-000001");
    }

    TEST(RigidBodyFamily, IsRegisteredAndItsLinesRoundTrip)
    {
        const ProblemFamily family = problemFamilies().get("rigid-body");
        const ProblemPtr generated = family.generate(7, 0);
        EXPECT_EQ(generated->family(), "rigid-body");
        const ProblemPtr read = problemFromLine(generated->toJsonLine());
        EXPECT_EQ(read->id(), generated->id());
        EXPECT_EQ(read->family(), "rigid-body");
        EXPECT_EQ(read->toJsonLine(), generated->toJsonLine());
    }

    TEST(RigidBodyFamily, SceneHoldsTheBoxesAndTheRobotAtStartAndGoal)
    {
        const RigidBodyFamilyProblem problem = RigidBodyBoxGenerator().generate(1, 0);
        const Scene scene = problem.scene();
        EXPECT_EQ(scene.dimension, 3);
        EXPECT_EQ(scene.count(ObjectKind::Obstacle), problem.worldBoxes().size());
        EXPECT_GE(problem.worldBoxes().size(), 3U);
        EXPECT_EQ(scene.count(ObjectKind::StartPose), 1U);
        EXPECT_EQ(scene.count(ObjectKind::GoalPose), 1U);
    }

    TEST(RigidBodyFamily, GeneratedStartsAndGoalsAreCollisionFree)
    {
        const RigidBodyBoxGenerator generator;
        for (std::uint64_t i = 0; i < 6; ++i)
        {
            const RigidBodyFamilyProblem problem = generator.generate(2, i);
            const PlanningContext context = problem.planningContext();
            EXPECT_TRUE(context.si->isValid(context.pdef->getStartState(0))) << problem.id();
            const auto *goal = context.pdef->getGoal()->as<ompl::base::GoalState>();
            EXPECT_TRUE(context.si->isValid(goal->getState())) << problem.id();
            EXPECT_GT(context.validityChecks(), 0U);
            context.resetValidityChecks();
            EXPECT_EQ(context.validityChecks(), 0U);
        }
    }

    TEST(RigidBodyFamily, BadLinesNameTheFieldOrTheFamily)
    {
        const std::string line = RigidBodyBoxGenerator().generate(1, 0).toJsonLine();
        std::string badSpace = line;
        badSpace.replace(badSpace.find("\"se3\""), 5, "\"se4\"");
        EXPECT_NE(errorOf(badSpace).find("'space'"), std::string::npos) << errorOf(badSpace);
        std::string noGoal = line;
        noGoal.replace(noGoal.find("\"goal\""), 6, "\"gaol\"");
        EXPECT_NE(errorOf(noGoal).find("'goal'"), std::string::npos) << errorOf(noGoal);
        std::string otherFamily = line;
        otherFamily.replace(otherFamily.find("\"rigid-body\""), 12, "\"arm7\"");
        const std::string unknown = errorOf(otherFamily);
        EXPECT_NE(unknown.find("arm7"), std::string::npos) << unknown;
        EXPECT_NE(unknown.find("nav2d"), std::string::npos) << unknown;
        EXPECT_NE(unknown.find("rigid-body"), std::string::npos) << unknown;
        EXPECT_NE(errorOf("{\"id\":\"x\"}").find("'family'"), std::string::npos);
    }

    // Generate -> problem file -> label -> dataset -> benchmark experiment, with no family-specific
    // code on the way.
    TEST(RigidBodyFamily, LabelsAFewEndToEnd)
    {
        const TempDirectory dir;
        std::vector<ProblemPtr> generated;
        for (std::uint64_t i = 0; i < 3; ++i)
            generated.push_back(problemFamilies().get("rigid-body").generate(11, i));
        writeProblemFile(dir.file("problems.jsonl"), generated);
        const std::vector<ProblemRecord> records = readProblemFile(dir.file("problems.jsonl"));
        ASSERT_EQ(records.size(), 3U);

        LabelOptions options;
        options.planners = {"RRTConnect", "RRT"};
        options.runs = 1;
        options.timeoutSeconds = 0.5;
        options.jobs = 2;
        options.progress = ProgressStyle::None;
        const LabelReport report = labelProblems(records, dir.file("labels.db"), options);
        EXPECT_EQ(report.executed, 3U * 2U);

        const LabelDatabase db(dir.file("labels.db"), LabelDatabase::Mode::ReadOnly);
        EXPECT_EQ(db.runCount(), 3U * 2U);
        std::uint64_t checks = 0;
        for (const RunRecord &run : db.runs())
        {
            EXPECT_NE(run.status, RunStatus::Crash) << run.problemId << " " << run.planner;
            EXPECT_NE(run.status, RunStatus::InvalidStart) << run.problemId;
            checks += run.validityChecks;
        }
        EXPECT_GT(checks, 0U);
        const RuntimeDataset dataset = loadDataset(db);
        ASSERT_EQ(dataset.problems.size(), 3U);
        for (const LabelledProblem &lp : dataset.problems)
        {
            EXPECT_EQ(lp.problem->family(), "rigid-body");
            EXPECT_EQ(lp.problem->scene().dimension, 3);
        }
        const BenchmarkExperiment experiment = problemExperiment(*dataset.problems.front().problem);
        EXPECT_EQ(experiment.name, dataset.problems.front().problem->id());
        EXPECT_EQ(experiment.properties.at("family"), "rigid-body");
    }
} // namespace
