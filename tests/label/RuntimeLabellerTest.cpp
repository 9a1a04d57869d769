// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_portfolio/label/RuntimeLabeller.h"

#include "ompl_portfolio/core/Error.h"
#include "ompl_portfolio/problems/Nav2dGenerator.h"
#include "support/Problems.h"
#include "support/Sqlite.h"
#include "support/TempDirectory.h"

#include <ompl/util/Console.h>

#include <gtest/gtest.h>

#include <set>

namespace
{
    using namespace ompl_portfolio;
    using test::recordOf;
    using test::recordsOf;
    using test::TempDirectory;

    std::vector<ProblemRecord> generatedProblems(std::size_t count)
    {
        return test::generatedRecords(21, count);
    }

    LabelOptions smallOptions()
    {
        LabelOptions options;
        options.planners = {"RRTConnect", "RRT"};
        options.runs = 2;
        options.timeoutSeconds = 0.5;
        options.jobs = 2;
        options.progress = ProgressStyle::None;
        return options;
    }

    std::string validationError(const LabelOptions &options)
    {
        try
        {
            validate(options);
        }
        catch (const Error &e)
        {
            return e.what();
        }
        return "";
    }

    /// Every (problem, planner) of the database has exactly the run indices 0 .. runs-1.
    void expectCompleteRuns(const LabelDatabase &db, const std::vector<ProblemRecord> &problems,
                            const std::vector<std::string> &planners, int runs)
    {
        const auto index = db.runIndex();
        EXPECT_EQ(index.size(), problems.size() * planners.size());
        for (const ProblemRecord &record : problems)
            for (const std::string &planner : planners)
            {
                SCOPED_TRACE(record.problem->id() + " / " + planner);
                const auto it = index.find({record.problem->id(), planner});
                ASSERT_NE(it, index.end());
                ASSERT_EQ(it->second.size(), static_cast<std::size_t>(runs));
                for (int r = 0; r < runs; ++r)
                    EXPECT_EQ(it->second[static_cast<std::size_t>(r)].first, r);
            }
    }

    TEST(RuntimeLabeller, LabelsEveryRunOnceAndResumesWithoutRepeating)
    {
        const TempDirectory dir;
        const std::string path = dir.file("labels.db");
        const auto problems = generatedProblems(3);
        LabelOptions options = smallOptions();

        const LabelReport first = labelProblems(problems, path, options);
        EXPECT_EQ(first.problems, 3U);
        // Two runs cannot reach the default budget rule (3 timeouts), so every run executes.
        EXPECT_EQ(first.executed, 3U * 2U * 2U);
        EXPECT_EQ(first.censored, 0U);
        EXPECT_EQ(first.alreadyDone, 0U);
        EXPECT_FALSE(first.interrupted);
        std::map<test::RunKey, test::RunValues> afterFirst;
        {
            const LabelDatabase db(path, LabelDatabase::Mode::ReadOnly);
            EXPECT_EQ(db.problemCount(), 3U);
            EXPECT_EQ(db.runCount(), 3U * 2U * 2U);
            expectCompleteRuns(db, problems, options.planners, 2);
            EXPECT_EQ(db.meta("timeout_s"), std::to_string(0.5));
            for (const RunRecord &run : db.runs())
            {
                EXPECT_EQ(run.seed, runSeed(run.problemId, run.planner, run.runIndex));
                EXPECT_EQ(run.timeoutSeconds, 0.5);
            }
            afterFirst = test::readRuns(path);
        }

        const LabelReport again = labelProblems(problems, path, options);
        EXPECT_EQ(again.executed, 0U);
        EXPECT_EQ(again.censored, 0U);
        EXPECT_EQ(again.alreadyDone, 3U * 2U * 2U);
        EXPECT_EQ(test::readRuns(path), afterFirst);

        options.runs = 3;
        const LabelReport more = labelProblems(problems, path, options);
        EXPECT_EQ(more.executed, 3U * 2U);
        EXPECT_EQ(more.censored, 0U);
        EXPECT_EQ(more.alreadyDone, 3U * 2U * 2U);
        const LabelDatabase db(path, LabelDatabase::Mode::ReadOnly);
        EXPECT_EQ(db.runCount(), 3U * 2U * 3U);
        expectCompleteRuns(db, problems, options.planners, 3);
        // The earlier runs are kept as they were.
        const auto afterMore = test::readRuns(path);
        for (const auto &[key, values] : afterFirst)
            EXPECT_EQ(afterMore.at(key), values);
    }

    TEST(RuntimeLabeller, OtherTimeoutOnTheSameDatabaseIsRejected)
    {
        const TempDirectory dir;
        const std::string path = dir.file("labels.db");
        const std::vector<ProblemRecord> problems{recordOf(test::easyProblem("easy"))};
        LabelOptions options = smallOptions();
        options.runs = 1;
        labelProblems(problems, path, options);
        options.timeoutSeconds = 0.25;
        EXPECT_THROW(labelProblems(problems, path, options), Error);
        const LabelDatabase db(path, LabelDatabase::Mode::ReadOnly);
        EXPECT_EQ(db.runCount(), 2U);
    }

    TEST(RuntimeLabeller, BudgetRuleCensorsRunsAfterConsecutiveTimeouts)
    {
        const TempDirectory dir;
        const std::string path = dir.file("labels.db");
        const std::vector<ProblemRecord> problems{recordOf(test::infeasibleProblem("walled"))};
        LabelOptions options = smallOptions();
        options.runs = 4;
        options.censorAfter = 2;
        options.timeoutSeconds = 0.2;

        const LabelReport report = labelProblems(problems, path, options);
        EXPECT_EQ(report.censored, 2U * 2U);
        EXPECT_EQ(report.executed, 2U * 2U);

        const LabelDatabase db(path, LabelDatabase::Mode::ReadOnly);
        const auto index = db.runIndex();
        for (const std::string &planner : options.planners)
        {
            SCOPED_TRACE(planner);
            const auto &runs = index.at({"walled", planner});
            ASSERT_EQ(runs.size(), 4U);
            for (int r = 0; r < 2; ++r)
            {
                const RunStatus status = runs[static_cast<std::size_t>(r)].second;
                EXPECT_TRUE(status == RunStatus::Timeout || status == RunStatus::Approximate ||
                            status == RunStatus::Killed)
                    << "run " << r << ": " << toString(status);
            }
            EXPECT_EQ(runs[2].second, RunStatus::Censored);
            EXPECT_EQ(runs[3].second, RunStatus::Censored);
            const PlannerStatistics statistics = db.statistics().at({"walled", planner});
            EXPECT_EQ(statistics.solved, 0);
            EXPECT_EQ(statistics.runs, 4);
            EXPECT_DOUBLE_EQ(statistics.meanSeconds, 0.2);
        }
    }

    TEST(RuntimeLabeller, ShardsPartitionTheProblems)
    {
        constexpr int kShards = 4;
        std::vector<int> sizes(kShards, 0);
        for (int i = 0; i < 1000; ++i)
        {
            const std::string id = "nav2d-s1-" + std::to_string(i);
            int owners = 0;
            for (int shard = 1; shard <= kShards; ++shard)
                if (inShard(id, shard, kShards))
                {
                    ++owners;
                    ++sizes[static_cast<std::size_t>(shard - 1)];
                }
            EXPECT_EQ(owners, 1) << id;
            EXPECT_TRUE(inShard(id, 1, 1)) << id;
        }
        int total = 0;
        for (int size : sizes)
        {
            EXPECT_GT(size, 150); // a hash, not a degenerate split
            total += size;
        }
        EXPECT_EQ(total, 1000);
    }

    TEST(RuntimeLabeller, ShardedLabellingCoversEachProblemOnce)
    {
        const TempDirectory dir;
        const auto problems = generatedProblems(4);
        LabelOptions options = smallOptions();
        options.runs = 1;
        options.timeoutSeconds = 0.2;
        options.shardCount = 2;
        std::size_t labelled = 0;
        for (int shard = 1; shard <= 2; ++shard)
        {
            options.shardIndex = shard;
            const std::string path = dir.file("shard" + std::to_string(shard) + ".db");
            const LabelReport report = labelProblems(problems, path, options);
            const LabelDatabase db(path, LabelDatabase::Mode::ReadOnly);
            EXPECT_EQ(db.problemCount(), report.problems);
            for (const ProblemRecord &record : db.problems())
                EXPECT_TRUE(inShard(record.problem->id(), shard, 2)) << record.problem->id();
            labelled += report.problems;
        }
        EXPECT_EQ(labelled, problems.size());
    }

    TEST(RuntimeLabeller, ValidateRejectsBadOptions)
    {
        LabelOptions options = smallOptions();
        EXPECT_EQ(validationError(options), "");

        options.planners = {"RRTConnect", "NoSuchPlanner"};
        std::string message = validationError(options);
        EXPECT_NE(message.find("unknown planner"), std::string::npos) << message;
        EXPECT_NE(message.find("NoSuchPlanner"), std::string::npos) << message;
        EXPECT_NE(message.find("RRTConnect"), std::string::npos) << message; // the known ones are listed

        options = smallOptions();
        options.planners = {"RRT", "RRTConnect", "RRT"};
        message = validationError(options);
        EXPECT_NE(message.find("RRT"), std::string::npos) << message;
        EXPECT_NE(message.find("twice"), std::string::npos) << message;

        options = smallOptions();
        options.planners.clear();
        EXPECT_NE(validationError(options), "");

        options = smallOptions();
        options.runs = 0;
        EXPECT_NE(validationError(options).find("--runs"), std::string::npos);

        options = smallOptions();
        options.timeoutSeconds = -1.0;
        EXPECT_NE(validationError(options).find("--timeout"), std::string::npos);
        options.timeoutSeconds = 0.0;
        EXPECT_NE(validationError(options).find("--timeout"), std::string::npos);

        options = smallOptions();
        options.shardIndex = 3;
        options.shardCount = 2;
        message = validationError(options);
        EXPECT_NE(message.find("--shard"), std::string::npos) << message;
        EXPECT_NE(message.find("3/2"), std::string::npos) << message;
        options.shardIndex = 0;
        EXPECT_NE(validationError(options).find("--shard"), std::string::npos);

        options = smallOptions();
        options.jobs = -1;
        EXPECT_NE(validationError(options).find("--jobs"), std::string::npos);

        options = smallOptions();
        options.censorAfter = -1;
        EXPECT_NE(validationError(options).find("--censor-after"), std::string::npos);
    }

    TEST(RuntimeLabeller, LabellingWithBadOptionsTouchesNoFile)
    {
        const TempDirectory dir;
        LabelOptions options = smallOptions();
        options.runs = 0;
        EXPECT_THROW(labelProblems(generatedProblems(1), dir.file("labels.db"), options), Error);
        EXPECT_FALSE(test::fileExists(dir.file("labels.db")));
    }

    TEST(RuntimeLabeller, RunSeedIsStableAndNeverZero)
    {
        EXPECT_EQ(runSeed("p", "RRT", 3), runSeed("p", "RRT", 3));
        std::set<std::uint32_t> seeds;
        for (int r = 0; r < 100; ++r)
        {
            const std::uint32_t seed = runSeed("p", "RRT", r);
            EXPECT_NE(seed, 0U);
            seeds.insert(seed);
        }
        EXPECT_EQ(seeds.size(), 100U);
        EXPECT_NE(runSeed("p", "RRT", 0), runSeed("p", "RRTConnect", 0));
        EXPECT_NE(runSeed("p", "RRT", 0), runSeed("q", "RRT", 0));
    }

    TEST(RuntimeLabeller, ExecuteRunIsReproducibleForTheSameRunIndex)
    {
        // A generous limit: the easy problem is solved long before it, so the result depends
        // on the seed only and not on how busy the machine is.
        ompl::msg::noOutputHandler();
        const Nav2dProblem problem = test::easyProblem("easy");
        const std::vector<std::string> planners{"RRTConnect", "RRT"};
        for (const std::string &planner : planners)
        {
            SCOPED_TRACE(planner);
            const RunRecord first = executeRun(Nav2dFamilyProblem(problem), planner, 1, 30.0);
            const RunRecord second = executeRun(Nav2dFamilyProblem(problem), planner, 1, 30.0);
            EXPECT_EQ(first.status, RunStatus::Exact);
            EXPECT_EQ(second.status, first.status);
            EXPECT_GT(first.validityChecks, 0U);
            EXPECT_EQ(second.validityChecks, first.validityChecks);
            EXPECT_EQ(first.seed, runSeed("easy", planner, 1));
            EXPECT_EQ(second.seed, first.seed);
            EXPECT_EQ(first.problemId, "easy");
            EXPECT_EQ(first.planner, planner);
            EXPECT_EQ(first.runIndex, 1);
            EXPECT_EQ(first.timeoutSeconds, 30.0);
            EXPECT_GE(first.wallSeconds, 0.0);
        }
    }

    TEST(RuntimeLabeller, ExecuteRunReportsTimeoutOnAnInfeasibleProblem)
    {
        ompl::msg::noOutputHandler();
        const RunRecord run = executeRun(Nav2dFamilyProblem(test::infeasibleProblem("walled")), "RRTConnect", 0, 0.1);
        EXPECT_FALSE(run.solved());
        EXPECT_TRUE(run.status == RunStatus::Timeout || run.status == RunStatus::Approximate)
            << toString(run.status);
    }

    TEST(RuntimeLabeller, ExecuteRunReportsAnInvalidStart)
    {
        ompl::msg::noOutputHandler();
        Nav2dProblem problem = test::easyProblem("bad-start");
        problem.start = PlanarPose{0.45, 0.0, 0.0}; // inside the barrier
        const RunRecord run = executeRun(Nav2dFamilyProblem(problem), "RRTConnect", 0, 0.2);
        EXPECT_EQ(run.status, RunStatus::InvalidStart);
    }
} // namespace
