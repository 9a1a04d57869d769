// SPDX-License-Identifier: BSD-3-Clause
// `ompl_portfolio check`: a label command line with its first word changed tells whether the
// database holds every run of that command (what a cluster's merge job relies on).
#include "cli/Subprocess.h"
#include "support/TempDirectory.h"

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

namespace
{
    using namespace ompl_portfolio;
    using test::describe;
    using test::expectOneLineError;
    using test::ProcessResult;
    using test::runCli;
    using test::TempDirectory;

    std::vector<std::string> command(const std::string &verb, const std::string &problems,
                                     const std::string &db, const std::string &shard)
    {
        return {verb,     "--problems", problems,    "--db", db,       "--planners", "RRTConnect,RRT",
                "--runs", "2",          "--timeout", "0.2",  "--jobs", "2",          "--shard",
                shard,    "--progress", "none"};
    }

    TEST(CheckCommand, ALabelledShardIsCompleteAndAnUnlabelledOneIsNot)
    {
        const TempDirectory dir;
        const std::string problems = dir.file("problems.jsonl"), db = dir.file("shard.db");
        const ProcessResult generated =
            runCli({"generate", "--count", "6", "--seed", "3", "--out", problems});
        ASSERT_TRUE(generated.exited && generated.exitCode == 0) << describe(generated);

        const ProcessResult labelled = runCli(command("label", problems, db, "2/3"));
        ASSERT_TRUE(labelled.exited && labelled.exitCode == 0) << describe(labelled);

        const ProcessResult complete = runCli(command("check", problems, db, "2/3"));
        EXPECT_TRUE(complete.exited && complete.exitCode == 0) << describe(complete);
        EXPECT_NE(complete.out.find(db + ": shard 2/3 complete: "), std::string::npos) << describe(complete);

        // The same database checked as another shard: its problems are foreign there.
        const ProcessResult other = runCli(command("check", problems, db, "1/3"));
        expectOneLineError(other, {db, "shard 1/3 incomplete", "is not in shard 1/3"});

        // Four runs per problem were asked for: half of them are missing.
        std::vector<std::string> more = command("check", problems, db, "2/3");
        more[8] = "4";
        const ProcessResult missing = runCli(more);
        expectOneLineError(missing, {db, "shard 2/3 incomplete", "runs missing", "first missing: problem '"});

        more.push_back("--json");
        const ProcessResult json = runCli(more);
        EXPECT_TRUE(json.exited && json.exitCode == 1) << describe(json);
        const auto j = nlohmann::json::parse(json.out);
        EXPECT_EQ(j.at("complete"), false);
        EXPECT_EQ(j.at("missing_runs").get<std::size_t>() * 2, j.at("expected_runs").get<std::size_t>());
    }

    TEST(CheckCommand, BadArgumentsAreOneLineErrors)
    {
        const TempDirectory dir;
        const std::string problems = dir.file("problems.jsonl");
        const ProcessResult generated =
            runCli({"generate", "--count", "2", "--seed", "3", "--out", problems});
        ASSERT_TRUE(generated.exited && generated.exitCode == 0) << describe(generated);

        expectOneLineError(runCli(command("check", problems, dir.file("absent.db"), "1/1")),
                           {dir.file("absent.db"), "does not exist"});
        expectOneLineError(runCli(command("check", problems, dir.file("absent.db"), "two")),
                           {"--shard", "two"});
        expectOneLineError(runCli(command("check", dir.file("absent.jsonl"), dir.file("absent.db"), "1/1")),
                           {dir.file("absent.jsonl")});
    }
} // namespace
