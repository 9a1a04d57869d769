// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_portfolio/benchmark/BenchmarkExperiments.h"
#include "ompl_portfolio/core/Error.h"
#include "ompl_portfolio/planning/PortfolioPlanner.h"
#include "support/ErrorOf.h"
#include "support/Problems.h"
#include "support/Sqlite.h"
#include "support/TempDirectory.h"

#include "ompl_portfolio/problems/ProblemFile.h"

#include <ompl/base/goals/GoalRegion.h>
#include <ompl/util/Console.h>

#include <gtest/gtest.h>

#include <filesystem>

using namespace ompl_portfolio;

namespace
{
    using test::errorOf;

    class BenchmarkRunnerTest : public ::testing::Test
    {
    protected:
        void SetUp() override { ompl::msg::setLogLevel(ompl::msg::LOG_ERROR); }

        std::vector<BenchmarkExperiment> experiments{problemExperiment(Nav2dFamilyProblem(test::easyProblem("easy-1"))),
                                                     problemExperiment(Nav2dFamilyProblem(test::easyProblem("easy-2")))};
        std::vector<PlannerInstance> planners{
            {kPortfolioPlannerName, "", {}, "bench.cfg:8"},
            {"RRTConnect", "", {}, "bench.cfg:9"},
            {"RRT", "RRT-short", {{"range", "0.2", "bench.cfg:11"}}, "bench.cfg:10"}};
        BenchmarkLimits limits{2.0, 4096.0, 2, false};
        test::TempDirectory dir;
    };
} // namespace

TEST_F(BenchmarkRunnerTest, LogsBecomeAPlannerArenaDatabaseWithThePortfolioDecision)
{
    std::vector<std::string> messages;
    const auto logs = runBenchmarks(experiments, planners, limits, dir.file("out"),
                                    [&](const std::string &m) { messages.push_back(m); });
    ASSERT_EQ(logs.size(), 2u);
    ASSERT_TRUE(test::fileExists(dir.file("out/easy-1.log")));
    const std::string log = test::readBytes(dir.file("out/easy-1.log"));
    EXPECT_NE(log.find("chosen planner VARCHAR(128)"), std::string::npos);
    EXPECT_NE(log.find("validity checks INTEGER"), std::string::npos);
    EXPECT_NE(log.find("RRT-short"), std::string::npos);

    // The real Debian tool reads our logs.
    writeStatisticsDatabase(logs, dir.file("out/benchmark.db"));
    test::SqliteConnection db(dir.file("out/benchmark.db"), true);
    EXPECT_EQ(db.integer("SELECT count(*) FROM experiments"), 2);
    EXPECT_EQ(db.integer("SELECT count(*) FROM runs"), 12);
    EXPECT_EQ(db.integer("SELECT count(*) FROM runs WHERE chosen_planner IS NOT NULL"), 4);
    EXPECT_EQ(db.rows("SELECT problem_id FROM experiments ORDER BY id LIMIT 1").at(0).at(0), "easy-1");
    // Process CPU time per run, carried into the database by ompl_benchmark_statistics.
    EXPECT_EQ(db.integer("SELECT count(*) FROM runs WHERE cpu_time > 0"), 12);

    const auto summaries = summarizeStatisticsDatabase(dir.file("out/benchmark.db"));
    ASSERT_EQ(summaries.size(), 3u);
    EXPECT_EQ(summaries[0].planner, "geometric_Portfolio"); // OMPL Benchmark's prefix
    int chosen = 0;
    for (const PlannerSummary &s : summaries)
    {
        EXPECT_EQ(s.runs, 4) << s.planner;
        EXPECT_EQ(s.solved, 4) << s.planner;
        EXPECT_GE(s.par10Seconds, s.totalSeconds);
        EXPECT_LE(s.medianSeconds, limits.timeLimitSeconds);
    }
    for (const auto &choice : summaries[0].chosen)
        chosen += choice.second;
    EXPECT_EQ(chosen, 4);
    EXPECT_GT(summaries[0].meanSelectionMicros, 0.0);
    EXPECT_GT(summaries[0].p99SelectionMicros, 0.0);
    EXPECT_DOUBLE_EQ(summaries[0].meanChildrenRun, 1.0);
    for (const PlannerSummary &s : summaries)
    {
        ASSERT_TRUE(s.totalCpuSeconds.has_value()) << s.planner;
        EXPECT_GT(*s.totalCpuSeconds, 0.0) << s.planner;
    }
    const std::string table = summaryTable(summaries);
    EXPECT_NE(table.find("CPU s"), std::string::npos) << table;
    EXPECT_NE(table.find("geometric_Portfolio chose:"), std::string::npos) << table;
    EXPECT_NE(table.find("RRT-short"), std::string::npos) << table;
    EXPECT_NE(table.find("x the best single planner"), std::string::npos) << table;

    const std::string pdf = writeStatisticsPlots(dir.file("out/benchmark.db"));
    EXPECT_EQ(pdf, dir.file("out/benchmark.pdf"));
    EXPECT_EQ(test::readBytes(pdf).substr(0, 5), "%PDF-");
}

TEST_F(BenchmarkRunnerTest, TheRaceRecordsItsWinnerAndTheCpuTimeOfAllItsThreads)
{
    // A winner where some child solves the problem, none where no child can; CPU time either way
    // (how it compares with wall time depends on the cores and the load, so it is not asserted).
    const std::vector<BenchmarkExperiment> both{problemExperiment(Nav2dFamilyProblem(test::easyProblem("easy"))),
                                                problemExperiment(Nav2dFamilyProblem(test::infeasibleProblem("blocked")))};
    const std::vector<PlannerInstance> race{
        {"Race", "", {{"children", "RRTConnect,RRT", "bench.cfg:5"}}, "bench.cfg:4"}};
    const BenchmarkLimits shortLimits{0.2, 4096.0, 2, false};
    const auto logs = runBenchmarks(both, race, shortLimits, dir.file("out"));
    writeStatisticsDatabase(logs, dir.file("out/benchmark.db"));
    test::SqliteConnection db(dir.file("out/benchmark.db"), true);
    EXPECT_EQ(db.integer("SELECT count(*) FROM runs"), 4);
    EXPECT_EQ(db.integer("SELECT count(*) FROM runs r JOIN experiments e ON r.experimentid = e.id WHERE "
                         "e.problem_id = 'easy' AND r.winner_planner IN ('RRTConnect', 'RRT') AND "
                         "r.winner_planner_index IN (0, 1) AND r.solved = 1"),
              2);
    EXPECT_EQ(db.integer("SELECT count(*) FROM runs r JOIN experiments e ON r.experimentid = e.id WHERE "
                         "e.problem_id = 'blocked' AND r.winner_planner IS NULL AND r.solved = 0 AND "
                         "r.children_run = 2 AND r.children_crashed = 0 AND r.cpu_time > 0"),
              2);

    const auto summaries = summarizeStatisticsDatabase(dir.file("out/benchmark.db"));
    ASSERT_EQ(summaries.size(), 1u);
    EXPECT_TRUE(summaries[0].race);
    int won = 0;
    for (const auto &winner : summaries[0].winners)
        won += winner.second;
    EXPECT_EQ(won, 2); // the two runs on the solvable problem
    EXPECT_NE(summaryTable(summaries).find("geometric_Race won by:"), std::string::npos);
}

TEST_F(BenchmarkRunnerTest, ASecondRunKeepsFinishedExperiments)
{
    runBenchmarks({experiments[0]}, planners, limits, dir.file("out"));
    const std::string before = test::readBytes(dir.file("out/easy-1.log"));
    std::vector<std::string> messages;
    const auto logs = runBenchmarks(experiments, planners, limits, dir.file("out"),
                                    [&](const std::string &m) { messages.push_back(m); });
    ASSERT_EQ(messages.size(), 2u);
    EXPECT_NE(messages[0].find("kept"), std::string::npos) << messages[0];
    EXPECT_NE(messages[1].find("wrote"), std::string::npos) << messages[1];
    EXPECT_EQ(test::readBytes(dir.file("out/easy-1.log")), before);
    EXPECT_EQ(logs.size(), 2u);
}

TEST_F(BenchmarkRunnerTest, BadPlannerInstancesNameTheirLine)
{
    const auto si = experiments[0].setup->getSpaceInformation();
    const auto scene = experiments[0].scene;
    EXPECT_EQ(errorOf(
                  [&] {
                      makeBenchmarkPlanner({"RTT", "", {}, "bench.cfg:9"}, si, scene);
                  })
                  .rfind("bench.cfg:9: unknown planner 'RTT'", 0),
              0u);
    const std::string unknown = errorOf(
        [&] {
            makeBenchmarkPlanner({"RRT", "", {{"rnage", "0.2", "bench.cfg:12"}}, "bench.cfg:9"}, si, scene);
        });
    EXPECT_EQ(unknown.rfind("bench.cfg:12: planner RRT has no parameter 'rnage' (known: ", 0), 0u) << unknown;
    EXPECT_NE(unknown.find("range"), std::string::npos) << unknown;
    EXPECT_EQ(errorOf(
                  [&] {
                      makeBenchmarkPlanner({"RRT", "", {{"range", "far", "bench.cfg:13"}}, ""}, si, scene);
                  }),
              "bench.cfg:13: invalid value 'far' for parameter range of RRT: Failed converting string to "
              "real number");
    const std::string child = errorOf(
        [&] {
            makeBenchmarkPlanner({"Portfolio", "", {{"children", "RRT,Foo", "bench.cfg:14"}}, ""}, si, scene);
        });
    EXPECT_EQ(child.rfind("bench.cfg:14: invalid value 'RRT,Foo' for parameter children of Portfolio: "
                          "unknown planner 'Foo'",
                          0),
              0u)
        << child;

    std::vector<PlannerInstance> twice{{"RRT", "", {}, "bench.cfg:8"}, {"RRT", "", {}, "bench.cfg:9"}};
    EXPECT_EQ(errorOf([&] { runBenchmarks({experiments[0]}, twice, limits, dir.file("out")); }),
              "bench.cfg:9: two planners are named 'RRT'; rename one");
    EXPECT_FALSE(test::fileExists(dir.file("out/easy-1.log")));
}

TEST_F(BenchmarkRunnerTest, ACorruptLogLeavesTheDatabaseAlone)
{
    const auto logs = runBenchmarks({experiments[0]}, {planners[1]}, limits, dir.file("out"));
    writeStatisticsDatabase(logs, dir.file("out/benchmark.db"));
    const std::string good = test::readBytes(dir.file("out/benchmark.db"));
    test::writeBytes(dir.file("out/broken.log"), "OMPL version 1.5.2\nExperiment\n");
    EXPECT_NE(
        errorOf([&] { writeStatisticsDatabase({dir.file("out/broken.log")}, dir.file("out/benchmark.db")); })
            .find("ompl_benchmark_statistics failed"),
        std::string::npos);
    EXPECT_EQ(test::readBytes(dir.file("out/benchmark.db")), good);
}

TEST(BenchmarkExperiments, ProblemSettingsTakeEffect)
{
    test::TempDirectory dir;
    writeProblemFile(dir.file("p.jsonl"), {test::easyProblem("easy")});
    const BenchmarkConfig config = parseBenchmarkConfig(
        "[problem]\nname = n\nproblems = p.jsonl\nlongest_valid_segment_fraction = 0.001\nthreshold = 0.01\n"
        "[planner]\nrrt =\n",
        dir.file("bench.cfg"));
    const auto experiments = experimentsOf(config);
    ASSERT_EQ(experiments.size(), 1u);
    const auto &space = experiments[0].setup->getSpaceInformation()->getStateSpace();
    // Applied after the space was set up: only a second setup makes the segment length follow.
    EXPECT_NEAR(space->getLongestValidSegmentLength(), 0.001 * space->getMaximumExtent(), 1e-12);
    EXPECT_DOUBLE_EQ(experiments[0].setup->getGoal()->as<ompl::base::GoalRegion>()->getThreshold(), 0.01);
}
