// SPDX-License-Identifier: BSD-3-Clause
// The ompl_portfolio program as a user runs it: real processes, exit codes and messages.
#include "cli/Subprocess.h"
#include "ompl_portfolio/dataset/DatasetSummary.h"
#include "ompl_portfolio/label/RuntimeLabeller.h"
#include "ompl_portfolio/dataset/RuntimeDataset.h"
#include "ompl_portfolio/problems/Nav2dGenerator.h"
#include "ompl_portfolio/problems/ProblemFile.h"
#include "support/Problems.h"
#include "support/Sqlite.h"
#include "support/TempDirectory.h"

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <filesystem>
#include <optional>
#include <set>

namespace
{
    using namespace ompl_portfolio;
    using test::describe;
    using test::ProcessResult;
    using test::runCli;
    using test::TempDirectory;

    constexpr const char *kSeed = "5";

    bool contains(const std::string &text, const std::string &part)
    {
        return text.find(part) != std::string::npos;
    }

    void expectSuccess(const ProcessResult &r)
    {
        EXPECT_TRUE(r.exited && r.exitCode == 0) << describe(r);
    }

    /// A failure as the user must see it: a non-zero exit and one line on stderr naming every
    /// one of `names`.
    void expectFailureOnOneLine(const ProcessResult &r, const std::vector<std::string> &names)
    {
        EXPECT_TRUE(r.exited) << describe(r);
        EXPECT_NE(r.exitCode, 0) << describe(r);
        EXPECT_EQ(test::lineCount(r.err), 1U) << describe(r);
        for (const std::string &name : names)
            EXPECT_TRUE(contains(r.err, name)) << "stderr does not name '" << name << "': " << r.err;
    }

    void generate(const std::string &path, int count, const std::string &seed = kSeed)
    {
        const ProcessResult r =
            runCli({"generate", "--count", std::to_string(count), "--seed", seed, "--out", path});
        ASSERT_TRUE(r.exited && r.exitCode == 0) << describe(r);
    }

    /// The arguments of a tiny labelling job; `changes` replace or add options (CLI11 rejects
    /// an option given twice).
    std::vector<std::string> labelArguments(const std::string &problems, const std::string &db,
                                            const std::map<std::string, std::string> &changes = {})
    {
        std::map<std::string, std::string> options{
            {"--problems", problems}, {"--db", db},         {"--planners", "RRTConnect,RRT"},
            {"--runs", "2"},          {"--timeout", "0.2"}, {"--jobs", "2"},
            {"--progress", "none"}};
        for (const auto &[name, value] : changes)
            options[name] = value;
        std::vector<std::string> arguments{"label"};
        for (const auto &[name, value] : options)
        {
            arguments.push_back(name);
            arguments.push_back(value);
        }
        return arguments;
    }

    /// A label database made by the library with the problems of a file and one run each,
    /// closed cleanly, so a failing command has something to damage.
    void makeDatabase(const std::string &path, const std::string &problemFile)
    {
        LabelDatabase db(path, LabelDatabase::Mode::Create);
        db.setMeta("timeout_s", std::to_string(0.2));
        db.setMeta("censor_after", "3");
        const auto problems = readProblemFile(problemFile);
        db.addProblems(problems);
        db.begin();
        for (const ProblemRecord &record : problems)
            db.insertRun(test::runOf(record.problem->id(), "RRT", 0, RunStatus::Exact, 0.125, 0.2));
        db.commit();
    }

    /// A directory with a 3-problem file and a label database for it, both made by the library
    /// (one process less per test; GenerateWritesTheLibrarysProblems shows the CLI writes the same).
    struct Workspace
    {
        TempDirectory dir;
        std::string problems = dir.file("problems.jsonl");
        std::string db = dir.file("labels.db");

        Workspace()
        {
            const Nav2dGenerator generator;
            writeProblemFile(problems,
                             {generator.generate(5, 0), generator.generate(5, 1), generator.generate(5, 2)});
            makeDatabase(db, problems);
        }
    };

    std::set<test::RunKey> keysOf(const std::map<test::RunKey, test::RunValues> &runs)
    {
        std::set<test::RunKey> keys;
        for (const auto &entry : runs)
            keys.insert(entry.first);
        return keys;
    }

    // ---- the happy path ---------------------------------------------------------------------

    TEST(Cli, GenerateWritesTheLibrarysProblems)
    {
        const TempDirectory dir;
        generate(dir.file("a.jsonl"), 4);
        generate(dir.file("b.jsonl"), 4);
        const std::string bytes = test::readBytes(dir.file("a.jsonl"));
        EXPECT_EQ(test::readBytes(dir.file("b.jsonl")), bytes);
        std::string expected;
        for (std::uint64_t i = 0; i < 4; ++i)
            expected += toJsonLine(Nav2dGenerator().generate(5, i)) + "\n";
        EXPECT_EQ(bytes, expected);

        // --first extends a set: problems 2 and 3 alone are the tail of the four.
        const ProcessResult r = runCli(
            {"generate", "--count", "2", "--seed", kSeed, "--first", "2", "--out", dir.file("tail.jsonl")});
        expectSuccess(r);
        EXPECT_EQ(test::readBytes(dir.file("tail.jsonl")),
                  toJsonLine(Nav2dGenerator().generate(5, 2)) + "\n" +
                      toJsonLine(Nav2dGenerator().generate(5, 3)) + "\n");
    }

    TEST(Cli, GenerateLabelInfoJson)
    {
        const TempDirectory dir;
        const std::string problems = dir.file("problems.jsonl"), db = dir.file("labels.db");
        generate(problems, 3);
        const ProcessResult labelled = runCli(labelArguments(problems, db));
        expectSuccess(labelled);
        EXPECT_EQ(labelled.err, "");

        const ProcessResult info = runCli({"info", db, "--json"});
        expectSuccess(info);
        ASSERT_EQ(test::lineCount(info.out), 1U) << info.out;
        const auto j = nlohmann::json::parse(info.out);
        EXPECT_EQ(j.at("problems"), 3);
        EXPECT_EQ(j.at("labelled_problems"), 3);
        EXPECT_EQ(j.at("runs"), 3 * 2 * 2);
        EXPECT_EQ(j.at("planners"), nlohmann::json::array({"RRT", "RRTConnect"}));
        EXPECT_EQ(j.at("min_runs_per_problem_planner"), 2);
        ASSERT_TRUE(j.at("winners").is_object());
        std::size_t wins = 0;
        for (const auto &[planner, count] : j.at("winners").items())
        {
            EXPECT_TRUE(planner == "RRT" || planner == "RRTConnect") << planner;
            wins += count.get<std::size_t>();
        }
        EXPECT_EQ(wins + j.at("unsolved_problems").get<std::size_t>(), 3U);
        EXPECT_GE(j.at("sbs_total_s").get<double>(), j.at("oracle_total_s").get<double>());

        // The same numbers as the library computes from the database.
        const LabelDatabase database(db, LabelDatabase::Mode::ReadOnly);
        const DatasetSummary s = summarize(database);
        using Winners = std::map<std::string, std::size_t>;
        EXPECT_EQ(j.at("winners").get<Winners>(), s.winners);
        EXPECT_EQ(j.at("unsolved_problems"), s.unsolvedProblems);
        EXPECT_EQ(j.at("sbs"), s.sbs);
        EXPECT_EQ(j.at("sbs_total_s").get<double>(), s.sbsTotalSeconds);
        EXPECT_EQ(j.at("oracle_total_s").get<double>(), s.oracleTotalSeconds);
        if (s.unsolvedProblems < 3)
        {
            EXPECT_NE(j.at("sbs"), "");
        }

        const ProcessResult text = runCli({"info", db});
        expectSuccess(text);
        EXPECT_TRUE(contains(text.out, "3 problems (3 labelled), 12 runs")) << text.out;
    }

    TEST(Cli, InfoExportsOneSideOfTheSplitAsAProblemFile)
    {
        const TempDirectory dir;
        const std::string problems = dir.file("problems.jsonl"), db = dir.file("labels.db");
        generate(problems, 6);
        expectSuccess(runCli(labelArguments(problems, db)));
        const std::string out = dir.file("held_out.jsonl");
        const ProcessResult r = runCli({"info", db, "--export-split", "test", "--split-seed", "2",
                                        "--test-fraction", "0.5", "--out", out});
        expectSuccess(r);
        const LabelDatabase database(db, LabelDatabase::Mode::ReadOnly);
        std::string expected;
        for (const ProblemRecord &record : splitProblems(database, 2, SplitPart::Test, 0.5, 0.1))
            expected += record.line + "\n";
        ASSERT_FALSE(expected.empty()) << "pick another split seed: the test side is empty";
        EXPECT_EQ(test::readBytes(out), expected);
        EXPECT_TRUE(contains(r.out, "test problems of split seed 2")) << r.out;
        // The file is a problem file: it reads back.
        EXPECT_EQ(readProblemFile(out).size(), test::lineCount(expected));

        expectFailureOnOneLine(runCli({"info", db, "--export-split", "held-out", "--out", out}),
                               {"--export-split"});
        expectFailureOnOneLine(runCli({"info", db, "--out", out}), {"--out", "--export-split"});
    }

    TEST(Cli, MergedShardsEqualAnUnshardedLabelling)
    {
        const TempDirectory dir;
        const std::string problems = dir.file("problems.jsonl");
        generate(problems, 6);
        std::size_t inFirstShard = 0;
        for (const ProblemRecord &record : readProblemFile(problems))
            inFirstShard += inShard(record.problem->id(), 1, 2) ? 1 : 0;
        ASSERT_GT(inFirstShard, 0U) << "pick another seed: shard 1/2 is empty";
        ASSERT_LT(inFirstShard, 6U) << "pick another seed: shard 2/2 is empty";

        expectSuccess(runCli(labelArguments(problems, dir.file("shard1.db"), {{"--shard", "1/2"}})));
        expectSuccess(runCli(labelArguments(problems, dir.file("shard2.db"), {{"--shard", "2/2"}})));
        expectSuccess(runCli(labelArguments(problems, dir.file("all.db"))));
        const ProcessResult merged =
            runCli({"merge", "--out", dir.file("merged.db"), dir.file("shard1.db"), dir.file("shard2.db")});
        expectSuccess(merged);

        const auto mergedRuns = test::readRuns(dir.file("merged.db"));
        const auto allRuns = test::readRuns(dir.file("all.db"));
        EXPECT_EQ(mergedRuns.size(), 6U * 2U * 2U);
        EXPECT_EQ(mergedRuns.size(), allRuns.size());
        EXPECT_EQ(keysOf(mergedRuns), keysOf(allRuns));
        // Each shard's runs are in the merge unchanged.
        for (const char *shard : {"shard1.db", "shard2.db"})
            for (const auto &[key, values] : test::readRuns(dir.file(shard)))
                EXPECT_EQ(mergedRuns.at(key), values);
        {
            const LabelDatabase db(dir.file("merged.db"), LabelDatabase::Mode::ReadOnly);
            EXPECT_EQ(db.problemCount(), 6U);
            EXPECT_EQ(db.meta("timeout_s"), std::to_string(0.2));
        }

        // Merging a shard again adds nothing.
        const ProcessResult again = runCli({"merge", "--out", dir.file("merged.db"), dir.file("shard1.db")});
        expectSuccess(again);
        EXPECT_TRUE(contains(again.out, "0 runs added")) << again.out;
        EXPECT_EQ(test::readRuns(dir.file("merged.db")), mergedRuns);
    }

    // ---- bad input: one line on stderr, nothing damaged ---------------------------------------

    TEST(Cli, MalformedProblemLine)
    {
        const Workspace w;
        const std::string bad = w.dir.file("bad.jsonl");
        const auto lines = readProblemFile(w.problems);
        test::writeBytes(bad, lines[0].line + "\n{\"format\": \"ompl_portfolio.problem/1\", \n" +
                                  lines[2].line + "\n");
        const std::string before = test::readBytes(w.db);
        expectFailureOnOneLine(runCli(labelArguments(bad, w.db)), {bad + ":2:"});
        EXPECT_EQ(test::readBytes(w.db), before);
    }

    TEST(Cli, MissingProblemFile)
    {
        const Workspace w;
        const std::string before = test::readBytes(w.db);
        expectFailureOnOneLine(runCli(labelArguments(w.dir.file("absent.jsonl"), w.db)),
                               {w.dir.file("absent.jsonl")});
        EXPECT_EQ(test::readBytes(w.db), before);
    }

    TEST(Cli, UnknownFamily)
    {
        const Workspace w;
        const std::string before = test::readBytes(w.problems);
        expectFailureOnOneLine(runCli({"generate", "--family", "nope", "--count", "2", "--out", w.problems}),
                               {"nope", "nav2d"});
        EXPECT_EQ(test::readBytes(w.problems), before);
    }

    TEST(Cli, UnknownPlanner)
    {
        const Workspace w;
        const std::string before = test::readBytes(w.db);
        expectFailureOnOneLine(runCli(labelArguments(w.problems, w.db, {{"--planners", "RRT,Bogus"}})),
                               {"unknown planner", "Bogus"});
        EXPECT_EQ(test::readBytes(w.db), before);
    }

    TEST(Cli, DatabaseOfAnotherSchemaVersion)
    {
        const Workspace w;
        {
            test::SqliteConnection raw(w.db, false);
            raw.exec("UPDATE meta SET value = '99' WHERE key = 'schema_version'");
        }
        const std::string before = test::readBytes(w.db);
        expectFailureOnOneLine(runCli(labelArguments(w.problems, w.db)), {w.db, "version", "99"});
        EXPECT_EQ(test::readBytes(w.db), before);
        expectFailureOnOneLine(runCli({"info", w.db}), {w.db, "version"});
        EXPECT_EQ(test::readBytes(w.db), before);
    }

    TEST(Cli, FileThatIsNotADatabase)
    {
        const Workspace w;
        const std::string notes = w.dir.file("notes.txt");
        test::writeBytes(notes, std::string(2048, 'x'));
        expectFailureOnOneLine(runCli(labelArguments(w.problems, notes)), {notes});
        EXPECT_EQ(test::readBytes(notes), std::string(2048, 'x'));
    }

    TEST(Cli, UnwritableDatabasePath)
    {
        const Workspace w;
        const std::string path = "/nonexistent-dir/labels.db";
        expectFailureOnOneLine(runCli(labelArguments(w.problems, path)), {path});
        EXPECT_FALSE(test::fileExists("/nonexistent-dir"));
    }

    TEST(Cli, ShardOutOfRange)
    {
        const Workspace w;
        const std::string before = test::readBytes(w.db);
        expectFailureOnOneLine(runCli(labelArguments(w.problems, w.db, {{"--shard", "3/2"}})),
                               {"--shard", "3/2"});
        expectFailureOnOneLine(runCli(labelArguments(w.problems, w.db, {{"--shard", "two"}})),
                               {"--shard", "two"});
        EXPECT_EQ(test::readBytes(w.db), before);
    }

    TEST(Cli, NegativeTimeout)
    {
        const Workspace w;
        const std::string before = test::readBytes(w.db);
        expectFailureOnOneLine(runCli(labelArguments(w.problems, w.db, {{"--timeout", "-1"}})),
                               {"--timeout"});
        EXPECT_EQ(test::readBytes(w.db), before);
    }

    TEST(Cli, ZeroRuns)
    {
        const Workspace w;
        const std::string before = test::readBytes(w.db);
        expectFailureOnOneLine(runCli(labelArguments(w.problems, w.db, {{"--runs", "0"}})), {"--runs"});
        EXPECT_EQ(test::readBytes(w.db), before);
    }

    TEST(Cli, UnparsableOptionValue)
    {
        // Caught by the argument parser rather than the library, but the user sees the same
        // contract: one line naming the option.
        const Workspace w;
        const std::string before = test::readBytes(w.db);
        expectFailureOnOneLine(runCli(labelArguments(w.problems, w.db, {{"--runs", "abc"}})),
                               {"--runs", "abc"});
        EXPECT_EQ(test::readBytes(w.db), before);
    }

    TEST(Cli, NumericOptionsNeverWrapSaturateOrPassNan)
    {
        const TempDirectory dir;
        const std::string out = dir.file("p.jsonl");
        // Each was accepted: -1 and 2^64 both became 2^64 - 1, nan trained on NaN.
        const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
            {{"generate", "--count", "1", "--seed", "-1", "--out", out}, "--seed"},
            {{"generate", "--count", "1", "--seed", "18446744073709551616", "--out", out}, "--seed"},
            {{"generate", "--count", "1", "--first", "-1", "--out", out}, "--first"},
            {{"generate", "--count", "1", "--seed", "010", "--out", out}, "--seed"},
            {{"train", "--db", dir.file("none.db"), "--out", dir.file("m.json"), "--relative-weight", "nan"},
             "--relative-weight"},
            {{"train", "--db", dir.file("none.db"), "--out", dir.file("m.json"), "--lr", "inf"}, "--lr"},
            {{"benchmark", dir.file("none.cfg"), "--seed", "-5"}, "--seed"},
            {{"train", "--db", dir.file("none.db"), "--out", dir.file("m.json"), "--edge-conv", "64/"}, "--edge-conv"},
            {{"train", "--db", dir.file("none.db"), "--out", dir.file("m.json"), "--edge-conv", "64,,32"},
             "--edge-conv"},
        };
        for (const auto &[arguments, option] : cases)
        {
            const ProcessResult r = runCli(arguments);
            expectFailureOnOneLine(r, {option});
            EXPECT_FALSE(contains(r.err, "internal error")) << r.err;
        }
        EXPECT_FALSE(test::fileExists(out));
        // The largest seed is still a seed.
        expectSuccess(runCli({"generate", "--count", "1", "--seed", "18446744073709551615", "--out", out}));
    }

    TEST(Cli, BrokenModelsFromTheIssueAreOneLineErrors)
    {
        // The reproducers of issue 12 (weights of 1e300, split index 1e9, nesting 100000 deep,
        // duplicate planners, a huge architecture): each crashed or printed -nan before.
        const std::string regressions = std::string(OMPL_PORTFOLIO_SOURCE_DIR) + "/fuzz/regressions/model_file/";
        const std::string problems = std::string(OMPL_PORTFOLIO_SOURCE_DIR) + "/fuzz/corpus/problem_line/nav2d_0.jsonl";
        for (const std::string name : {"gnn_weight_1e300.json", "trees_split_index_1e9.json", "gnn_nested_100000.json",
                                       "gnn_duplicate_planner.json", "gnn_huge_architecture.json"})
        {
            const ProcessResult r = runCli({"predict", "--model", regressions + name, "--problems", problems});
            expectFailureOnOneLine(r, {"model '" + regressions + name + "': "});
            EXPECT_TRUE(r.out.empty()) << r.out;
        }
    }

    TEST(Cli, SecondLabellerOnOneDatabaseIsToldAnotherHoldsIt)
    {
        const Workspace w;
        // A labeller holding the database: the lock a running `label` takes.
        std::optional<LabelDatabase> holder;
        holder.emplace(w.db, LabelDatabase::Mode::ReadWrite);
        // In-process holders do not exclude each other (POSIX locks), so the test holds it from
        // here and runs the CLI as the second process.
        const std::string before = test::readBytes(w.db);
        const ProcessResult r = runCli(labelArguments(w.problems, w.db));
        expectFailureOnOneLine(r, {w.db, "held by another labeller"});
        holder.reset();
        EXPECT_EQ(test::readBytes(w.db), before);
        expectSuccess(runCli(labelArguments(w.problems, w.db)));
    }

    TEST(Cli, TimeoutDifferentFromTheDatabases)
    {
        const Workspace w;
        const std::string before = test::readBytes(w.db);
        expectFailureOnOneLine(runCli(labelArguments(w.problems, w.db, {{"--timeout", "0.5"}})),
                               {w.db, "--timeout"});
        EXPECT_EQ(test::readBytes(w.db), before);
    }

    TEST(Cli, MergeWithConflictingInput)
    {
        const Workspace w;
        const std::string conflicting = w.dir.file("conflicting.db");
        std::filesystem::copy_file(w.db, conflicting);
        {
            test::SqliteConnection raw(conflicting, false);
            raw.exec("UPDATE runs SET wall_s = wall_s + 0.5");
        }
        const std::string before = test::readBytes(w.db), inputBefore = test::readBytes(conflicting);
        expectFailureOnOneLine(runCli({"merge", "--out", w.db, conflicting}), {conflicting});
        EXPECT_EQ(test::readBytes(w.db), before);
        EXPECT_EQ(test::readBytes(conflicting), inputBefore);
    }

    TEST(Cli, MergeWithMissingInput)
    {
        const Workspace w;
        const std::string before = test::readBytes(w.db);
        expectFailureOnOneLine(runCli({"merge", "--out", w.db, w.dir.file("absent.db")}),
                               {w.dir.file("absent.db")});
        EXPECT_EQ(test::readBytes(w.db), before);
    }

    TEST(Cli, InfoOnMissingDatabase)
    {
        const TempDirectory dir;
        expectFailureOnOneLine(runCli({"info", dir.file("absent.db")}), {dir.file("absent.db")});
        EXPECT_FALSE(test::fileExists(dir.file("absent.db")));
    }

    TEST(Cli, ExportMeshesWritesAProblemsMeshesAndNamesAnUnknownId)
    {
        TempDirectory dir;
        const std::string problems = dir.file("p.jsonl");
        generate(problems, 2);
        const std::string id = readProblemFile(problems).at(1).problem->id();
        expectSuccess(
            runCli({"export-meshes", "--problems", problems, "--id", id, "--out", dir.file("nav2d")}));
        for (const char *file : {"world.obj", "robot.obj", "problem.cfg"})
            EXPECT_TRUE(test::fileExists(dir.file(std::string("nav2d/") + file))) << file;
        EXPECT_TRUE(contains(test::readBytes(dir.file("nav2d/problem.cfg")), "name = " + id + "\n"));

        expectFailureOnOneLine(
            runCli({"export-meshes", "--problems", problems, "--id", "no-such-id", "--out", dir.file("x")}),
            {"no-such-id", problems});
        expectFailureOnOneLine(runCli({"export-meshes", "--out", dir.file("x")}), {"--window-room"});
        expectSuccess(runCli({"export-meshes", "--window-room", "--out", dir.file("room")}));
        EXPECT_TRUE(test::fileExists(dir.file("room/world.obj")));
    }

    // A second problem family through the whole command line: generate -> label -> benchmark,
    // with nothing family-specific in the labeller, the dataset or the benchmark runner.
    TEST(Cli, RigidBodyFamilyRunsThroughGenerateLabelAndBenchmark)
    {
        const TempDirectory dir;
        const std::string problems = dir.file("se3.jsonl"), db = dir.file("se3.db");
        expectSuccess(
            runCli({"generate", "--family", "rigid-body", "--count", "2", "--seed", "3", "--out", problems}));
        const std::vector<ProblemRecord> records = readProblemFile(problems);
        ASSERT_EQ(records.size(), 2U);
        EXPECT_EQ(records[0].problem->family(), "rigid-body");

        expectSuccess(runCli(labelArguments(problems, db, {{"--runs", "1"}})));
        {
            const LabelDatabase labels(db, LabelDatabase::Mode::ReadOnly);
            EXPECT_EQ(labels.problemCount(), 2U);
            EXPECT_EQ(labels.runCount(), 2U * 2U);
        }
        const ProcessResult info = runCli({"info", db, "--json"});
        expectSuccess(info);
        EXPECT_EQ(nlohmann::json::parse(info.out).at("labelled_problems").get<int>(), 2);

        const std::string cfg = dir.file("se3.cfg");
        test::writeBytes(cfg, "[problem]\nname = se3\nproblems = " + problems +
                                  "\n[benchmark]\ntime_limit = 0.2\nrun_count = 1\nsimplify = false\n"
                                  "[planner]\nrrtconnect =\n");
        const ProcessResult bench = runCli({"benchmark", cfg, "--out", dir.file("bench"), "--seed", "1"});
        expectSuccess(bench);
        EXPECT_TRUE(test::fileExists(dir.file("bench/benchmark.db"))) << describe(bench);
    }

    TEST(Cli, MirrorAugmentationIsForNav2dNetworksOnly)
    {
        const TempDirectory dir;
        const std::string problems = dir.file("se3.jsonl"), db = dir.file("se3.db");
        expectSuccess(
            runCli({"generate", "--family", "rigid-body", "--count", "2", "--seed", "3", "--out", problems}));
        makeDatabase(db, problems);
        expectFailureOnOneLine(runCli({"train", "--db", db, "--out", dir.file("m.json"), "--augment",
                                       "mirror", "--epochs", "1"}),
                               {"--augment mirror", "nav2d", "rigid-body", db});
        EXPECT_FALSE(test::fileExists(dir.file("m.json")));

        const Workspace nav2d;
        expectFailureOnOneLine(runCli({"train", "--db", nav2d.db, "--out", dir.file("t.json"), "--model",
                                       "trees", "--augment", "mirror"}),
                               {"--augment", "trees"});
        expectFailureOnOneLine(
            runCli({"train", "--db", nav2d.db, "--out", dir.file("r.json"), "--augment", "rotate"}),
            {"--augment", "rotate"});
    }
} // namespace
