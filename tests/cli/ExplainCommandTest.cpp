// SPDX-License-Identifier: BSD-3-Clause
// `ompl_portfolio explain` as a user runs it: the shipped models and problems, and every error path.
#include "cli/Subprocess.h"
#include "ompl_portfolio/core/FileIO.h"
#include "ompl_portfolio/problems/ProblemFile.h"
#include "support/Problems.h"
#include "support/TempDirectory.h"
#include "support/XmlCheck.h"

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

namespace
{
    using namespace ompl_portfolio;
    using test::describe;
    using test::expectOneLineError;
    using test::ProcessResult;
    using test::runCli;
    using test::TempDirectory;

    const std::string kSource = OMPL_PORTFOLIO_SOURCE_DIR;
    const std::string kProblems = kSource + "/data/nav2d/problems.jsonl";
    const std::string kGnn = kSource + "/models/nav2d_gnn_regress.json";
    const std::string kTrees = kSource + "/models/nav2d_trees.json";
    const std::string kId = "nav2d-s2026-000000";

    std::size_t obstaclesOf(const std::string &id)
    {
        return asNav2d(*findProblem(readProblemFile(kProblems), id, kProblems).problem)->obstacles.size();
    }
} // namespace

TEST(ExplainCommand, TableAndPictureForAShippedProblem)
{
    TempDirectory dir;
    const std::string out = dir.file("pictures");
    const ProcessResult r =
        runCli({"explain", "--model", kGnn, "--problem", kId, "--problems-file", kProblems, "--out", out});
    ASSERT_TRUE(r.exited && r.exitCode == 0) << describe(r);
    const std::string picture = out + "/explain-" + kId + ".svg";
    EXPECT_NE(r.out.find("whole scene: "), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("(chosen)"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("wrote " + picture), std::string::npos) << r.out;
    // Header, two column lines, one row per obstacle, all in the table after the blank line.
    const std::string table = r.out.substr(r.out.find("\n\n") + 2);
    EXPECT_EQ(test::lineCount(table), 2U + obstaclesOf(kId) + 2U) << table; // + blank line and "wrote"
    const std::string svg = readFile(picture, "picture");
    EXPECT_EQ(test::xmlProblem(svg), "");
    EXPECT_EQ(test::occurrences(svg, "<polygon"), obstaclesOf(kId) + 2U);
}

TEST(ExplainCommand, JsonIsSortedByTheEffectOnTheChosenPlanner)
{
    TempDirectory dir;
    const std::string picture = dir.file("sub/explained.svg");
    for (const std::string &model : {kGnn, kTrees}) // any RuntimePredictor
    {
        const ProcessResult r = runCli({"explain", "--model", model, "--problem", kId, "--problems-file",
                                        kProblems, "--out", picture, "--json"});
        ASSERT_TRUE(r.exited && r.exitCode == 0) << describe(r);
        const auto j = nlohmann::json::parse(r.out);
        EXPECT_EQ(j["format"], "ompl_portfolio.explain/1");
        EXPECT_EQ(j["problem"], kId);
        EXPECT_EQ(j["svg"], picture);
        EXPECT_TRUE(std::filesystem::exists(picture));
        const std::string chosen = j["chosen"].get<std::string>();
        ASSERT_EQ(j["obstacles"].size(), obstaclesOf(kId)) << model;
        double previous = INFINITY;
        for (const auto &o : j["obstacles"])
        {
            const double effect = std::fabs(o["planners"][chosen]["log_change"].get<double>());
            EXPECT_LE(effect, previous) << model;
            previous = effect;
            EXPECT_NEAR(o["planners"][chosen]["ratio"].get<double>(),
                        std::exp(o["planners"][chosen]["log_change"].get<double>()), 1e-12);
        }
        std::filesystem::remove(picture);
    }
}

TEST(ExplainCommand, UnknownProblemId)
{
    expectOneLineError(runCli({"explain", "--model", kGnn, "--problem", "no-such-problem", "--problems-file",
                               kProblems, "--out", TempDirectory().file("o")}),
                       {"no-such-problem", kProblems});
}

TEST(ExplainCommand, MissingModel)
{
    TempDirectory dir;
    const std::string model = dir.file("absent.json");
    expectOneLineError(runCli({"explain", "--model", model, "--problem", kId, "--problems-file", kProblems,
                               "--out", dir.file("o")}),
                       {model});
}

TEST(ExplainCommand, MissingProblemFile)
{
    TempDirectory dir;
    const std::string problems = dir.file("absent.jsonl");
    expectOneLineError(runCli({"explain", "--model", kGnn, "--problem", kId, "--problems-file", problems,
                               "--out", dir.file("o")}),
                       {problems});
}

TEST(ExplainCommand, ProblemWithoutObstacles)
{
    TempDirectory dir;
    const std::string problems = dir.file("open.jsonl");
    writeProblemFile(problems, {test::openProblem("wide-open")});
    const std::string out = dir.file("o");
    expectOneLineError(runCli({"explain", "--model", kGnn, "--problem", "wide-open", "--problems-file",
                               problems, "--out", out}),
                       {"wide-open", problems, "no obstacles"});
    EXPECT_FALSE(std::filesystem::exists(out)) << "nothing written on error";
}
