// SPDX-License-Identifier: BSD-3-Clause
// The arm family through the command line: generate (with options and a probe), label with the
// arm portfolio, info, benchmark (the portfolio falls back and says why) and picture.
#include "cli/Subprocess.h"
#include "ompl_portfolio/problems/ProblemFile.h"
#include "support/TempDirectory.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>

using namespace ompl_portfolio;
using test::describe;
using test::runCli;

namespace
{
    void expectSuccess(const test::ProcessResult &r)
    {
        ASSERT_TRUE(r.exited && r.exitCode == 0) << describe(r);
    }

    TEST(ArmCommands, GenerateLabelInfoBenchmarkAndPicture)
    {
        const test::TempDirectory dir;
        const std::string problems = dir.file("arm.jsonl"), db = dir.file("arm.db");
        const test::ProcessResult generated =
            runCli({"generate", "--family", "arm", "--count", "2", "--seed", "4", "--option", "scenes=box",
                    "--probe-planners", "RRTConnect", "--probe-time", "10", "--out", problems});
        expectSuccess(generated);
        EXPECT_NE(generated.out.find("box: kept "), std::string::npos) << generated.out;
        const std::size_t kept = readProblemFile(problems).size();
        ASSERT_GE(kept, 1U) << generated.out;

        expectSuccess(runCli({"label", "--problems", problems, "--db", db, "--planners", "RRTConnect,SBL",
                              "--runs", "1", "--timeout", "2", "--jobs", "1", "--progress", "none"}));
        const test::ProcessResult info = runCli({"info", db});
        expectSuccess(info);
        EXPECT_NE(
            info.out.find("OMPL's own choice (SelfConfig::getDefaultPlanner) for family arm: LBKPIECE1"),
            std::string::npos)
            << info.out;

        const std::string cfg = dir.file("arm.cfg");
        test::writeBytes(cfg, "[problem]\nname = arm\nproblems = " + problems +
                                  "\nproblems.count = 1\n[benchmark]\ntime_limit = 2\nrun_count = 1\n"
                                  "simplify = false\n[planner]\nportfolio =\nrrtconnect =\n");
        const test::ProcessResult bench =
            runCli({"benchmark", cfg, "--out", dir.file("bench"), "--seed", "1"});
        expectSuccess(bench);
        EXPECT_NE((bench.out + bench.err).find("no registered model fits arm:"), std::string::npos) << describe(bench);

        const std::string svg = dir.file("arm.svg");
        const std::string id = readProblemFile(problems)[0].problem->id();
        expectSuccess(runCli({"picture", "--problems", problems, "--id", id, "--out", svg}));
        const std::string picture = test::readBytes(svg);
        EXPECT_NE(picture.find("<polygon"), std::string::npos);
        EXPECT_NE(picture.find(id), std::string::npos);
    }

    /// Solved runs of `planner` (e.g. "geometric_Portfolio") in an ompl::tools::Benchmark log, or
    /// -1 when the log has no such planner.
    int solvedRuns(const std::string &log, const std::string &planner)
    {
        std::istringstream in(log);
        std::string line;
        while (std::getline(in, line) && line != planner)
        {
        }
        if (line != planner)
            return -1;
        while (std::getline(in, line) && line.find(" properties for each run") == std::string::npos)
        {
        }
        const int properties = std::stoi(line);
        int solvedColumn = -1;
        for (int i = 0; i < properties && std::getline(in, line); ++i)
            if (line.rfind("solved ", 0) == 0)
                solvedColumn = i;
        std::getline(in, line);
        const int runs = std::stoi(line);
        int solved = 0;
        for (int r = 0; r < runs && std::getline(in, line); ++r)
        {
            std::istringstream fields(line);
            std::string field;
            for (int i = 0; std::getline(fields, field, ';'); ++i)
                if (i == solvedColumn && field.find('1') != std::string::npos)
                    ++solved;
        }
        return solved;
    }

    // Issue 13: a MoveIt scene + request pair (the shipped one) runs through `benchmark`.
    TEST(ArmCommands, ShippedMoveItConfigRunsThroughBenchmark)
    {
        const test::TempDirectory dir;
        const std::string cfg =
            std::string(OMPL_PORTFOLIO_SOURCE_DIR) + "/benchmark_configs/arm/moveit_panda_table.cfg";
        const test::ProcessResult bench = runCli({"benchmark", cfg, "--run-count", "1", "--time-limit", "1",
                                                  "--out", dir.file("out"), "--seed", "3"});
        expectSuccess(bench);
        std::string logPath;
        for (const auto &entry : std::filesystem::directory_iterator(dir.file("out")))
            if (entry.path().extension() == ".log")
                logPath = entry.path().string();
        ASSERT_FALSE(logPath.empty()) << describe(bench);
        const std::string log = test::readBytes(logPath);
        EXPECT_NE(log.find("moveit_panda_table"), std::string::npos);
        EXPECT_NE(log.find("panda_table_scene.yaml"), std::string::npos); // the experiment's property
        EXPECT_GE(solvedRuns(log, "geometric_Portfolio"), 1) << log;
        EXPECT_GE(solvedRuns(log, "geometric_RRTConnect"), 1) << log;
    }

    TEST(ArmCommands, BadGeneratorOptionsAndPlannerListsAreOneLineErrors)
    {
        const test::TempDirectory dir;
        test::expectOneLineError(runCli({"generate", "--family", "arm", "--count", "1", "--option",
                                         "room=attic", "--out", dir.file("a.jsonl")}),
                                 {"unknown arm generator option 'room'"});
        test::expectOneLineError(runCli({"generate", "--family", "arm", "--count", "1", "--option",
                                         "noequals", "--out", dir.file("a.jsonl")}),
                                 {"--option must be KEY=VALUE"});
        test::expectOneLineError(runCli({"generate", "--family", "nav2d", "--count", "1", "--option", "a=b",
                                         "--out", dir.file("a.jsonl")}),
                                 {"takes no --option"});
        test::expectOneLineError(runCli({"picture", "--problems", dir.file("none.jsonl"), "--id", "x",
                                         "--out", dir.file("x.svg")}),
                                 {"none.jsonl"});
    }
} // namespace
