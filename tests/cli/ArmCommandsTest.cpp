// SPDX-License-Identifier: BSD-3-Clause
// The arm family through the command line: generate (with options and a probe), label with the
// arm portfolio, info, benchmark (the portfolio predicts with a compiled-in arm model, or falls
// back and says why) and picture.
#include "cli/Subprocess.h"
#include "ompl_portfolio/nn/ModelRegistry.h"
#include "ompl_portfolio/problems/ProblemFile.h"
#include "ompl_portfolio/scene/Scene.h"
#include "support/TempDirectory.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

using namespace ompl_portfolio;
using test::describe;
using test::runCli;

namespace
{
    void expectSuccess(const test::ProcessResult &r)
    {
        ASSERT_TRUE(r.exited && r.exitCode == 0) << describe(r);
    }

    /// The values of the per-run property whose name starts with `property` (e.g. "solved ") of
    /// `planner` (e.g. "geometric_Portfolio") in an ompl::tools::Benchmark log, one per run; empty
    /// when the log has no such planner or property.
    std::vector<std::string> runValues(const std::string &log, const std::string &planner,
                                       const std::string &property)
    {
        std::istringstream in(log);
        std::string line;
        while (std::getline(in, line) && line != planner)
        {
        }
        if (line != planner)
            return {};
        while (std::getline(in, line) && line.find(" properties for each run") == std::string::npos)
        {
        }
        const int properties = std::stoi(line);
        int column = -1;
        for (int i = 0; i < properties && std::getline(in, line); ++i)
            if (line.rfind(property, 0) == 0)
                column = i;
        std::getline(in, line);
        const int runs = std::stoi(line);
        std::vector<std::string> values;
        for (int r = 0; r < runs && column >= 0 && std::getline(in, line); ++r)
        {
            std::istringstream fields(line);
            std::string field;
            for (int i = 0; std::getline(fields, field, ';'); ++i)
                if (i == column)
                    values.push_back(field.substr(field.find_first_not_of(' ') == std::string::npos
                                                      ? field.size()
                                                      : field.find_first_not_of(' ')));
        }
        return values;
    }

    /// Solved runs of `planner` in a benchmark log, or -1 when the log has no such planner.
    int solvedRuns(const std::string &log, const std::string &planner)
    {
        if (log.find("\n" + planner + "\n") == std::string::npos)
            return -1;
        int solved = 0;
        for (const std::string &value : runValues(log, planner, "solved "))
            solved += value.find('1') != std::string::npos;
        return solved;
    }

    /// The one `.log` that a benchmark wrote into `dir`.
    std::string benchmarkLog(const std::string &dir)
    {
        std::string logPath;
        for (const auto &entry : std::filesystem::directory_iterator(dir))
            if (entry.path().extension() == ".log")
                logPath = entry.path().string();
        return logPath.empty() ? std::string() : test::readBytes(logPath);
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
        // With an arm model for this robot compiled in (the default build) the portfolio uses it
        // (or its applicability check); without one it falls back naming the scene kind.
        const std::string kind = sceneKind(readProblemFile(problems)[0].problem->scene());
        if (ModelRegistry::instance().find(kind, "JointGroup"))
        {
            EXPECT_EQ((bench.out + bench.err).find("no registered model fits"), std::string::npos)
                << describe(bench);
            const std::vector<std::string> chosen =
                runValues(benchmarkLog(dir.file("bench")), "geometric_Portfolio", "chosen planner");
            ASSERT_EQ(chosen.size(), 1U) << describe(bench);
            EXPECT_FALSE(chosen[0].empty());
        }
        else
            EXPECT_NE((bench.out + bench.err).find("no registered model fits " + kind + " scenes"),
                      std::string::npos)
                << describe(bench);

        const std::string svg = dir.file("arm.svg");
        const std::string id = readProblemFile(problems)[0].problem->id();
        expectSuccess(runCli({"picture", "--problems", problems, "--id", id, "--out", svg}));
        const std::string picture = test::readBytes(svg);
        EXPECT_NE(picture.find("<polygon"), std::string::npos);
        EXPECT_NE(picture.find(id), std::string::npos);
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
        const std::string log = benchmarkLog(dir.file("out"));
        ASSERT_FALSE(log.empty()) << describe(bench);
        EXPECT_NE(log.find("moveit_panda_table"), std::string::npos);
        EXPECT_NE(log.find("panda_table_scene.yaml"), std::string::npos); // the experiment's property
        EXPECT_GE(solvedRuns(log, "geometric_Portfolio"), 1) << log;
        EXPECT_GE(solvedRuns(log, "geometric_RRTConnect"), 1) << log;
    }

    // Issue 14: a MoveIt problem that the compiled-in arm model fits runs its choice in `benchmark`.
    TEST(ArmCommands, MoveItProblemTheArmModelFitsRunsItsChoiceThroughBenchmark)
    {
        const auto model = ModelRegistry::instance().find("arm:panda_arm", "JointGroup");
        if (model == nullptr)
            GTEST_SKIP() << "built without a compiled-in Panda model (OMPL_PORTFOLIO_COMPILED_MODELS)";
        const test::TempDirectory dir;
        const std::string cfg =
            std::string(OMPL_PORTFOLIO_SOURCE_DIR) + "/benchmark_configs/arm/moveit_panda_clutter.cfg";
        const test::ProcessResult bench = runCli({"benchmark", cfg, "--run-count", "2", "--time-limit", "5",
                                                  "--out", dir.file("out"), "--seed", "3"});
        expectSuccess(bench);
        const std::string log = benchmarkLog(dir.file("out"));
        ASSERT_FALSE(log.empty()) << describe(bench);
        EXPECT_EQ(solvedRuns(log, "geometric_Portfolio"), 2) << log;
        const std::vector<std::string> fallback = runValues(log, "geometric_Portfolio", "fallback BOOLEAN");
        EXPECT_EQ(fallback, (std::vector<std::string>{"0", "0"})) << log;
        const std::vector<std::string> chosen = runValues(log, "geometric_Portfolio", "chosen planner ");
        ASSERT_EQ(chosen.size(), 2U) << log;
        EXPECT_FALSE(chosen[0].empty()) << log; // an index into the log's list of children
    }

    // Issue 15: an arm problem whose obstacles are a .bt made by `sense` runs through `benchmark`.
    TEST(ArmCommands, ShippedOctomapArmConfigRunsThroughBenchmark)
    {
        const std::string source = std::string(OMPL_PORTFOLIO_SOURCE_DIR) + "/benchmark_configs/arm/";
        const test::TempDirectory dir;
        // The committed octree is what its documented command writes.
        expectSuccess(runCli(
            {"sense", source + "moveit_panda_table.cfg", "--resolution", "0.02", "--out", dir.file("maps")}));
        EXPECT_EQ(test::readBytes(dir.file("maps/moveit_panda_table.bt")),
                  test::readBytes(source + "octomap/moveit_panda_table.bt"));

        const test::ProcessResult bench =
            runCli({"benchmark", source + "moveit_panda_octomap.cfg", "--run-count", "1", "--time-limit", "5",
                    "--out", dir.file("out"), "--seed", "3"});
        expectSuccess(bench);
        const std::string log = benchmarkLog(dir.file("out"));
        ASSERT_FALSE(log.empty()) << describe(bench);
        EXPECT_NE(log.find("moveit_panda_table.bt"), std::string::npos);  // the experiment's property
        EXPECT_EQ(log.find("panda_table_scene.yaml"), std::string::npos); // no planning scene
        const std::vector<std::string> chosen = runValues(log, "geometric_Portfolio", "chosen planner ");
        ASSERT_EQ(chosen.size(), 1u) << log;
        EXPECT_FALSE(chosen[0].empty()) << log;
        EXPECT_EQ(runValues(log, "geometric_Portfolio", "fallback BOOLEAN").size(), 1u) << log;
        for (const char *planner : {"geometric_Portfolio", "geometric_RRTConnect", "geometric_BiTRRT"})
            EXPECT_EQ(solvedRuns(log, planner), 1) << planner << "\n" << log;
    }

    TEST(ArmCommands, OctomapArmConfigErrorsNameTheLine)
    {
        const std::string source = std::string(OMPL_PORTFOLIO_SOURCE_DIR);
        const test::TempDirectory dir;
        const std::string head =
            "[problem]\nname = a\nurdf = panda/panda_arm.urdf\nsrdf = panda/panda_arm.srdf\n"
            "moveit.request = " +
            source + "/data/moveit/panda_table_request.yaml\n"; // lines 1-5
        const std::string tail = "[planner]\nrrtconnect =\n";
        auto run = [&](const std::string &name, const std::string &problem)
        {
            test::writeBytes(dir.file(name), head + problem + tail);
            return runCli({"benchmark", dir.file(name), "--run-count", "1", "--time-limit", "0.1", "--out",
                           dir.file(name + ".out")});
        };
        test::expectOneLineError(run("missing.cfg", "octomap = none.bt\n"), {"missing.cfg:6: ", "none.bt"});
        test::writeBytes(dir.file("zero.bt"),
                         "# Octomap OcTree binary file\nid OcTree\nsize 0\nres 0\ndata\n");
        test::expectOneLineError(run("zero.cfg", "octomap = zero.bt\n"),
                                 {"zero.cfg:6: ", "zero.bt", "resolution"});
        test::expectOneLineError(run("world.cfg", "octomap = zero.bt\nworld = w.obj\n"),
                                 {"world.cfg:7: ", "'world' cannot be combined with 'urdf'"});
        test::expectOneLineError(run("planar.cfg", "octomap = zero.bt\nstart.x = 0\n"),
                                 {"planar.cfg:7: ", "'start.x' cannot be combined with 'urdf'"});
        test::expectOneLineError(run("filter.cfg", "octomap = zero.bt\noctomap.self_filter = 5\n"),
                                 {"filter.cfg:7: ", "in [0, 1]"});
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
