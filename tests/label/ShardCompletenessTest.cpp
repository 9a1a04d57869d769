// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_portfolio/label/ShardCompleteness.h"

#include "ompl_portfolio/core/Error.h"
#include "ompl_portfolio/problems/Nav2dGenerator.h"
#include "support/ErrorOf.h"
#include "support/Problems.h"
#include "support/TempDirectory.h"

#include <nlohmann/json.hpp>
#include <ompl/util/Console.h>

#include <gtest/gtest.h>

#include <functional>

namespace
{
    using namespace ompl_portfolio;
    using test::errorOf;
    using test::recordsOf;
    using test::TempDirectory;

    std::vector<ProblemRecord> generatedProblems(std::size_t count)
    {
        return test::generatedRecords(33, count);
    }

    LabelOptions shardOptions(int index, int count)
    {
        LabelOptions options;
        options.planners = {"RRTConnect", "RRT"};
        options.runs = 3;
        options.timeoutSeconds = 0.5;
        options.jobs = 2;
        options.shardIndex = index;
        options.shardCount = count;
        options.progress = ProgressStyle::None;
        return options;
    }

    std::vector<ProblemRecord> shardOf(const std::vector<ProblemRecord> &problems,
                                       const LabelOptions &options)
    {
        std::vector<ProblemRecord> shard;
        for (const ProblemRecord &record : problems)
            if (inShard(record.problem->id(), options.shardIndex, options.shardCount))
                shard.push_back(record);
        return shard;
    }

    RunRecord runOf(const std::string &problemId, const std::string &planner, int runIndex, double timeout)
    {
        RunRecord run;
        run.problemId = problemId;
        run.planner = planner;
        run.runIndex = runIndex;
        run.seed = runSeed(problemId, planner, runIndex);
        run.status = RunStatus::Exact;
        run.wallSeconds = 0.01;
        run.cpuSeconds = 0.01;
        run.validityChecks = 100;
        run.timeoutSeconds = timeout;
        return run;
    }

    /// A database as `label` leaves it for these options, written directly (no planner runs),
    /// with the runs that `keep` accepts.
    void writeShard(
        const std::string &path, const std::vector<ProblemRecord> &problems, const LabelOptions &options,
        const std::function<bool(const RunRecord &)> &keep = [](const RunRecord &) { return true; })
    {
        LabelDatabase db(path, LabelDatabase::Mode::Create);
        db.setMeta("timeout_s", std::to_string(options.timeoutSeconds));
        db.setMeta("censor_after", std::to_string(options.censorAfter));
        const auto shard = shardOf(problems, options);
        db.addProblems(shard);
        db.begin();
        for (const ProblemRecord &record : shard)
            for (const std::string &planner : options.planners)
                for (int r = 0; r < options.runs; ++r)
                {
                    const RunRecord run = runOf(record.problem->id(), planner, r, options.timeoutSeconds);
                    if (keep(run))
                        db.insertRun(run);
                }
        db.commit();
    }

    ShardCompleteness checkFile(const std::string &path, const std::vector<ProblemRecord> &problems,
                                const LabelOptions &options)
    {
        const LabelDatabase db(path, LabelDatabase::Mode::ReadOnly);
        return checkShardCompleteness(problems, db, options);
    }

    TEST(ShardCompleteness, ProblemsSplitOverBothShards)
    {
        // The fixture the other tests rely on: both shards of 2 hold problems.
        const auto problems = generatedProblems(8);
        EXPECT_GT(shardOf(problems, shardOptions(1, 2)).size(), 0U);
        EXPECT_GT(shardOf(problems, shardOptions(2, 2)).size(), 0U);
    }

    TEST(ShardCompleteness, EveryRunOfTheShardIsComplete)
    {
        const TempDirectory dir;
        const auto problems = generatedProblems(8);
        const LabelOptions options = shardOptions(2, 2);
        writeShard(dir.file("shard.db"), problems, options);

        const ShardCompleteness result = checkFile(dir.file("shard.db"), problems, options);
        const std::size_t shardSize = shardOf(problems, options).size();
        EXPECT_TRUE(result.complete());
        EXPECT_EQ(result.problems, shardSize);
        EXPECT_EQ(result.storedProblems, shardSize);
        EXPECT_EQ(result.expectedRuns, shardSize * 2 * 3);
        EXPECT_EQ(result.presentRuns, result.expectedRuns);
        EXPECT_EQ(result.summary(), "shard 2/2 complete: " + std::to_string(shardSize) + " problems, " +
                                        std::to_string(shardSize * 6) + " runs");
    }

    TEST(ShardCompleteness, ListsTheMissingRunsInProblemPlannerRunOrder)
    {
        const TempDirectory dir;
        const auto problems = generatedProblems(8);
        const LabelOptions options = shardOptions(1, 2);
        const auto shard = shardOf(problems, options);
        // As a task killed mid-run leaves it: the first problem's RRT runs from index 1 on are missing.
        const std::string first = shard.front().problem->id();
        writeShard(dir.file("shard.db"), problems, options,
                   [&](const RunRecord &run)
                   { return !(run.problemId == first && run.planner == "RRT" && run.runIndex >= 1); });

        const ShardCompleteness result = checkFile(dir.file("shard.db"), problems, options);
        EXPECT_FALSE(result.complete());
        ASSERT_EQ(result.missing.size(), 2U);
        EXPECT_EQ(result.missing[0].problemId, first);
        EXPECT_EQ(result.missing[0].planner, "RRT");
        EXPECT_EQ(result.missing[0].runIndex, 1);
        EXPECT_EQ(result.missing[1].runIndex, 2);
        EXPECT_EQ(result.presentRuns, result.expectedRuns - 2);
        EXPECT_TRUE(result.mismatches.empty());
        EXPECT_NE(result.summary().find("shard 1/2 incomplete: 2 of " + std::to_string(result.expectedRuns) +
                                        " runs missing, 0 of " + std::to_string(shard.size()) +
                                        " problems not stored (first missing: problem '" + first +
                                        "' planner RRT run 1;"),
                  std::string::npos)
            << result.summary();
    }

    TEST(ShardCompleteness, AnEmptyDatabaseMissesEverything)
    {
        const TempDirectory dir;
        const auto problems = generatedProblems(8);
        const LabelOptions options = shardOptions(1, 2);
        {
            LabelDatabase created(dir.file("empty.db"), LabelDatabase::Mode::Create);
        }

        const ShardCompleteness result = checkFile(dir.file("empty.db"), problems, options);
        EXPECT_FALSE(result.complete());
        EXPECT_EQ(result.storedProblems, 0U);
        EXPECT_EQ(result.missing.size(), result.expectedRuns);
        EXPECT_TRUE(result.mismatches.empty()) << result.mismatches.front();
    }

    TEST(ShardCompleteness, AnotherShardsDatabaseIsNotComplete)
    {
        const TempDirectory dir;
        const auto problems = generatedProblems(8);
        writeShard(dir.file("shard1.db"), problems, shardOptions(1, 2));

        const ShardCompleteness result = checkFile(dir.file("shard1.db"), problems, shardOptions(2, 2));
        EXPECT_FALSE(result.complete());
        EXPECT_EQ(result.mismatches.size(), shardOf(problems, shardOptions(1, 2)).size());
        EXPECT_NE(result.mismatches.front().find("is not in shard 2/2 of the problem file"),
                  std::string::npos)
            << result.mismatches.front();
    }

    TEST(ShardCompleteness, RunsTheCommandWouldNotStoreAreMismatches)
    {
        const TempDirectory dir;
        const auto problems = generatedProblems(8);
        const LabelOptions options = shardOptions(1, 2);
        const std::string path = dir.file("shard.db");
        writeShard(path, problems, options);
        const std::string id = shardOf(problems, options).front().problem->id();
        {
            LabelDatabase db(path, LabelDatabase::Mode::ReadWrite);
            db.begin();
            db.insertRun(runOf(id, "RRTConnect", 3, 0.5)); // beyond --runs 3
            db.insertRun(runOf(id, "TRRT", 0, 0.5));       // an unlisted planner
            db.commit();
        }
        const ShardCompleteness result = checkFile(path, problems, options);
        EXPECT_TRUE(result.missing.empty());
        ASSERT_EQ(result.mismatches.size(), 2U);
        const std::string all = result.mismatches[0] + "\n" + result.mismatches[1];
        EXPECT_NE(all.find("planner RRTConnect run 3 is outside --runs 3"), std::string::npos) << all;
        EXPECT_NE(all.find("planner TRRT run 0 is of a planner not listed in --planners"), std::string::npos)
            << all;
        // The same database is complete for the command that made it.
        LabelOptions wider = options;
        wider.runs = 4;
        wider.planners = {"RRTConnect", "RRT", "TRRT"};
        EXPECT_FALSE(checkFile(path, problems, wider).complete()); // now runs are missing instead
        EXPECT_TRUE(checkFile(path, problems, wider).mismatches.empty());
    }

    TEST(ShardCompleteness, AForeignSeedIsAMismatch)
    {
        const TempDirectory dir;
        const auto problems = generatedProblems(8);
        const LabelOptions options = shardOptions(1, 2);
        const std::string path = dir.file("shard.db");
        const std::string id = shardOf(problems, options).front().problem->id();
        writeShard(path, problems, options,
                   [&](const RunRecord &run)
                   { return !(run.problemId == id && run.planner == "RRT" && run.runIndex == 0); });
        {
            LabelDatabase db(path, LabelDatabase::Mode::ReadWrite);
            RunRecord run = runOf(id, "RRT", 0, 0.5);
            run.seed += 1;
            db.begin();
            db.insertRun(run);
            db.commit();
        }
        const ShardCompleteness result = checkFile(path, problems, options);
        ASSERT_EQ(result.missing.size(), 1U); // a run with the wrong seed is not the command's run
        ASSERT_EQ(result.mismatches.size(), 1U);
        EXPECT_NE(result.mismatches[0].find("planner RRT run 0 has seed"), std::string::npos)
            << result.mismatches[0];
    }

    TEST(ShardCompleteness, AnotherBudgetIsAMismatch)
    {
        const TempDirectory dir;
        const auto problems = generatedProblems(8);
        const LabelOptions options = shardOptions(1, 2);
        writeShard(dir.file("shard.db"), problems, options);

        LabelOptions otherTimeout = options;
        otherTimeout.timeoutSeconds = 1.0;
        const ShardCompleteness timeout = checkFile(dir.file("shard.db"), problems, otherTimeout);
        EXPECT_FALSE(timeout.complete());
        EXPECT_NE(timeout.mismatches.front().find("labelled with --timeout 0.500000, not 1.000000"),
                  std::string::npos)
            << timeout.mismatches.front();

        LabelOptions otherRule = options;
        otherRule.censorAfter = 0;
        const ShardCompleteness rule = checkFile(dir.file("shard.db"), problems, otherRule);
        ASSERT_EQ(rule.mismatches.size(), 1U);
        EXPECT_EQ(rule.mismatches[0], "labelled with --censor-after 3, not 0");
    }

    TEST(ShardCompleteness, AChangedProblemDefinitionIsAMismatch)
    {
        const TempDirectory dir;
        auto problems = generatedProblems(8);
        const LabelOptions options = shardOptions(1, 2);
        writeShard(dir.file("shard.db"), problems, options);
        const std::string id = shardOf(problems, options).front().problem->id();
        for (ProblemRecord &record : problems)
            if (record.problem->id() == id)
                record.line += " ";

        const ShardCompleteness result = checkFile(dir.file("shard.db"), problems, options);
        EXPECT_FALSE(result.complete());
        ASSERT_GE(result.mismatches.size(), 1U);
        EXPECT_EQ(result.mismatches[0],
                  "problem '" + id + "' is stored with another definition than the problem file's");
    }

    TEST(ShardCompleteness, BadOptionsAreErrors)
    {
        const TempDirectory dir;
        const auto problems = generatedProblems(2);
        {
            LabelDatabase created(dir.file("empty.db"), LabelDatabase::Mode::Create);
        }
        LabelOptions options = shardOptions(3, 2);
        EXPECT_EQ(errorOf([&] { checkFile(dir.file("empty.db"), problems, options); }),
                  "--shard must be I/N with 1 <= I <= N, got 3/2");
        options = shardOptions(1, 1);
        options.runs = 0;
        EXPECT_EQ(errorOf([&] { checkFile(dir.file("empty.db"), problems, options); }),
                  "--runs must be at least 1, got 0");
    }

    TEST(ShardCompleteness, JsonCountsAndListsWhatIsMissing)
    {
        const TempDirectory dir;
        const auto problems = generatedProblems(8);
        const LabelOptions options = shardOptions(1, 2);
        writeShard(dir.file("shard.db"), problems, options,
                   [](const RunRecord &run) { return run.runIndex != 2; });

        const ShardCompleteness result = checkFile(dir.file("shard.db"), problems, options);
        const auto j = nlohmann::json::parse(result.toJson());
        EXPECT_EQ(j.at("shard"), "1/2");
        EXPECT_EQ(j.at("complete"), false);
        EXPECT_EQ(j.at("expected_runs"), result.expectedRuns);
        EXPECT_EQ(j.at("present_runs"), result.expectedRuns * 2 / 3);
        EXPECT_EQ(j.at("missing_runs"), result.expectedRuns / 3);
        EXPECT_EQ(j.at("first_missing").at(0).at("run_index"), 2);
        EXPECT_EQ(j.at("mismatches"), 0);
    }

    TEST(ShardCompleteness, LabelledShardsAreCompleteAndSoIsTheirMerge)
    {
        ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
        const TempDirectory dir;
        const auto problems = generatedProblems(4);
        LabelDatabase merged(dir.file("merged.db"), LabelDatabase::Mode::Create);
        for (int shard = 1; shard <= 2; ++shard)
        {
            LabelOptions options = shardOptions(shard, 2);
            options.runs = 2;
            options.timeoutSeconds = 0.2;
            const std::string path = dir.file("shard" + std::to_string(shard) + ".db");
            labelProblems(problems, path, options);
            EXPECT_TRUE(checkFile(path, problems, options).complete())
                << checkFile(path, problems, options).summary();
            merged.mergeFrom(path);
        }
        LabelOptions whole = shardOptions(1, 1);
        whole.runs = 2;
        whole.timeoutSeconds = 0.2;
        const ShardCompleteness result = checkShardCompleteness(problems, merged, whole);
        EXPECT_TRUE(result.complete()) << result.summary();
        EXPECT_EQ(result.presentRuns, 4U * 2 * 2);
    }
} // namespace
