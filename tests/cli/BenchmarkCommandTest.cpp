// SPDX-License-Identifier: BSD-3-Clause
// `ompl_portfolio benchmark CONFIG.cfg`: the whole path from a config file to the Planner Arena
// database, and its errors.
#include "cli/Subprocess.h"
#include "ompl_portfolio/problems/Nav2dGenerator.h"
#include "ompl_portfolio/problems/ProblemFile.h"
#include "support/Sqlite.h"
#include "support/TempDirectory.h"

#include <gtest/gtest.h>

using namespace ompl_portfolio;

namespace
{
    struct ConfigWorkspace
    {
        ConfigWorkspace()
        {
            Nav2dGenerator generator;
            std::vector<Nav2dProblem> problems;
            for (std::uint64_t i = 0; i < 3; ++i)
                problems.push_back(generator.generate(77, i));
            writeProblemFile(dir.file("problems.jsonl"), problems);
        }

        std::string config(const std::string &plannerSection, const std::string &extraProblemLines = "")
        {
            const std::string path = dir.file("bench.cfg");
            test::writeBytes(path, "[problem]\nname = tiny\nproblems = problems.jsonl\nproblems.count = 2\n" +
                                       extraProblemLines + "[benchmark]\ntime_limit = 0.5\nrun_count = 2\n" +
                                       "[planner]\n" + plannerSection);
            return path;
        }

        test::TempDirectory dir;
    };

    void expectOneLineError(const test::ProcessResult &r, const std::string &expected)
    {
        EXPECT_TRUE(r.exited);
        EXPECT_EQ(r.exitCode, 1);
        EXPECT_EQ(r.err, "ompl_portfolio: error: " + expected + "\n");
    }
} // namespace

TEST(BenchmarkCommand, ConfigToPlannerArenaDatabaseAndSummary)
{
    ConfigWorkspace w;
    const std::string cfg =
        w.config("portfolio =\nrrtconnect =\nrrt =\nrrt.range = 0.3\nrrt.name = RRT-0.3\n");
    const test::ProcessResult r = test::runCli({"benchmark", cfg, "--out", w.dir.file("out"), "--seed", "5"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.out.find("2 experiments x 3 planners x 2 runs"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("geometric_Portfolio chose:"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("RRT-0.3"), std::string::npos) << r.out;

    test::SqliteConnection db(w.dir.file("out/benchmark.db"), true);
    EXPECT_EQ(db.integer("SELECT count(*) FROM experiments"), 2);
    EXPECT_EQ(db.integer("SELECT count(*) FROM runs"), 12);
    EXPECT_EQ(db.integer("SELECT count(DISTINCT seed) FROM experiments"), 1);
    EXPECT_EQ(db.rows("SELECT seed FROM experiments LIMIT 1").at(0).at(0), "5");
    EXPECT_EQ(db.integer("SELECT count(*) FROM plannerConfigs WHERE settings LIKE '%range = 0.3%'"), 1);

    // Same command again: every experiment is kept, the database is rebuilt from the logs.
    const test::ProcessResult again = test::runCli({"benchmark", cfg, "--out", w.dir.file("out")});
    ASSERT_EQ(again.exitCode, 0) << again.err;
    EXPECT_NE(
        again.out.find("[2/2] " + readProblemFile(w.dir.file("problems.jsonl"))[1].problem->id() + ": kept"),
        std::string::npos)
        << again.out;
}

TEST(BenchmarkCommand, MistakesAreReportedWithTheirLine)
{
    ConfigWorkspace w;
    const std::string cfg = w.dir.file("bench.cfg");
    w.config("rrtconnect =\nrrtconnect.rnage = 0.2\n");
    const test::ProcessResult unknownParameter = test::runCli({"benchmark", cfg, "--out", w.dir.file("out")});
    EXPECT_EQ(unknownParameter.exitCode, 1);
    EXPECT_EQ(unknownParameter.err.rfind("ompl_portfolio: error: " + cfg +
                                             ":10: planner RRTConnect has no parameter 'rnage' (known: ",
                                         0),
              0u)
        << unknownParameter.err;

    w.config("rrtconect =\n");
    const test::ProcessResult unknownPlanner = test::runCli({"benchmark", cfg, "--out", w.dir.file("out")});
    EXPECT_EQ(unknownPlanner.exitCode, 1);
    EXPECT_EQ(unknownPlanner.err.rfind("ompl_portfolio: error: " + cfg + ":9: ", 0), 0u)
        << unknownPlanner.err;

    w.config("rrt =\n", "longest_valid_segment_fractoin = 0.01\n");
    expectOneLineError(test::runCli({"benchmark", cfg, "--out", w.dir.file("out")}),
                       cfg + ":5: unknown problem setting 'longest_valid_segment_fractoin' (known: "
                             "longest_valid_segment_fraction, projection.cellsize.0, projection.cellsize.1, "
                             "projection.cellsize_factor, valid_segment_count_factor, sampler)");

    w.config("rrt =\nportfolio =\nportfolio.children = RRT,RRTConect\n");
    const test::ProcessResult badChild = test::runCli({"benchmark", cfg, "--out", w.dir.file("out")});
    EXPECT_EQ(badChild.exitCode, 1);
    EXPECT_EQ(badChild.err.rfind(
                  "ompl_portfolio: error: " + cfg +
                      ":11: invalid value 'RRT,RRTConect' for parameter children of Portfolio: unknown "
                      "planner 'RRTConect'",
                  0),
              0u)
        << badChild.err;
    EXPECT_FALSE(test::fileExists(w.dir.file("out/benchmark.db")));
}

TEST(BenchmarkCommand, AnInvalidStartStopsTheBenchmarkUnlessItIsRecordedAsUnsolved)
{
    test::TempDirectory dir;
    Nav2dProblem problem;
    problem.id = "walled-in";
    problem.start = PlanarPose{0.45, 0.45, 0.0};
    problem.goal = PlanarPose{0.8, 0.8, 0.0};
    problem.obstacles.push_back(PlanarBox{PlanarPose{0.45, 0.45, 0.0}, 0.3, 0.04});
    writeProblemFile(dir.file("p.jsonl"), {problem});
    const std::string cfg = dir.file("bench.cfg");
    test::writeBytes(cfg,
                     "[problem]\nname = n\nproblems = p.jsonl\n[benchmark]\ntime_limit = 0.2\nrun_count = 1\n"
                     "[planner]\nportfolio =\nrrtconnect =\n");
    const std::string error =
        cfg + " (" + dir.file("p.jsonl") +
        "): problem 'walled-in': invalid start (x = 0.45, y = 0.45, theta = 0): in collision "
        "with obstacle 0 (centre 0.45, 0.45, size 0.3 x 0.04) (to run it anyway and record it "
        "as unsolved: --record-invalid)";
    expectOneLineError(test::runCli({"benchmark", cfg, "--out", dir.file("out")}), error);
    EXPECT_FALSE(test::fileExists(dir.file("out"))); // nothing written

    const test::ProcessResult recorded =
        test::runCli({"benchmark", cfg, "--out", dir.file("out"), "--record-invalid"});
    ASSERT_EQ(recorded.exitCode, 0) << recorded.err;
    EXPECT_NE(recorded.out.find("warning: " + cfg + " (" + dir.file("p.jsonl") +
                                "): problem 'walled-in': invalid start"),
              std::string::npos)
        << recorded.out;
    EXPECT_NE(recorded.out.find("geometric_Portfolio solved no run: no ratio"), std::string::npos)
        << recorded.out;
    EXPECT_EQ(recorded.out.find(" x the best"), std::string::npos) << recorded.out;
    test::SqliteConnection db(dir.file("out/benchmark.db"), true);
    EXPECT_EQ(db.integer("SELECT count(*) FROM runs WHERE solved = 0"), 2);
}

TEST(BenchmarkCommand, AnIdWithAnEscapedNewlineIsRefusedBeforeAnythingRuns)
{
    test::TempDirectory dir;
    Nav2dGenerator generator;
    Nav2dProblem problem = generator.generate(77, 0);
    problem.id = "two\nlines";
    writeProblemFile(dir.file("p.jsonl"), {problem});
    ASSERT_NE(test::readBytes(dir.file("p.jsonl")).find("two\\nlines"), std::string::npos); // escaped in JSON
    const std::string cfg = dir.file("bench.cfg");
    test::writeBytes(
        cfg, "[problem]\nname = n\nproblems = p.jsonl\n[benchmark]\nrun_count = 1\n[planner]\nrrt =\n");
    // The problem reader refuses the id already (issue 12); the benchmark's own check of experiment
    // names stays behind it for names from other sources.
    expectOneLineError(test::runCli({"benchmark", cfg, "--out", dir.file("out")}),
                       cfg + ":3: " + dir.file("p.jsonl") + ":1: field 'id' holds a control character at position 3");
    EXPECT_FALSE(test::fileExists(dir.file("out")));
}
