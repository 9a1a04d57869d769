// SPDX-License-Identifier: BSD-3-Clause
// `ompl_portfolio evaluate` as a user runs it: the shipped data and models, and every error path.
#include "cli/Subprocess.h"
#include "ompl_portfolio/core/FileIO.h"
#include "ompl_portfolio/core/Hash.h"
#include "ompl_portfolio/dataset/LabelDatabase.h"
#include "ompl_portfolio/dataset/RuntimeDataset.h"
#include "ompl_portfolio/problems/Nav2dGenerator.h"
#include "support/Problems.h"
#include "support/TempDirectory.h"

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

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
    const std::string kDb = kSource + "/data/nav2d/labels.db";
    const std::string kTrees = kSource + "/models/nav2d_trees.json";

    /// A database of `count` generated problems, each planner run once in 0.1 s.
    void makeDatabase(const std::string &path, int count, const std::vector<std::string> &planners)
    {
        LabelDatabase db(path, LabelDatabase::Mode::Create);
        db.setMeta("timeout_s", std::to_string(1.0));
        db.setMeta("censor_after", "3");
        const Nav2dGenerator generator;
        std::vector<ProblemRecord> problems;
        for (int i = 0; i < count; ++i)
            problems.push_back(test::recordOf(generator.generate(5, static_cast<std::uint64_t>(i))));
        db.addProblems(problems);
        db.begin();
        for (const ProblemRecord &record : problems)
            for (const std::string &planner : planners)
                db.insertRun(test::runOf(record.problem->id(), planner, 0, RunStatus::Exact, 0.1, 1.0));
        db.commit();
    }

    /// The shipped trees model with another split seed, its checksum recomputed (a valid file).
    void writeModelWithSplitSeed(const std::string &path, int splitSeed)
    {
        auto j = nlohmann::ordered_json::parse(readFile(kTrees, "model"));
        j["training"]["split_seed"] = splitSeed;
        j.erase("fnv1a64");
        j["fnv1a64"] = toHex(fnv1a64(j.dump()));
        writeFileAtomically(path, j.dump(), "model");
    }
} // namespace

TEST(EvaluateCommand, ShippedTreesModelGivesTablesOneToThree)
{
    TempDirectory dir;
    const std::string out = dir.file("report");
    const ProcessResult r = runCli({"evaluate", "--db", kDb, "--models", kTrees, "--out", out, "--json",
                                    "--resamples", "50", "--timing-repetitions", "1"});
    ASSERT_TRUE(r.exited && r.exitCode == 0) << describe(r);
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j, nlohmann::json::parse(readFile(out + "/evaluation.json", "evaluation")));
    EXPECT_TRUE(std::filesystem::exists(out + "/report.md"));
    for (const char *method :
         {"Oracle", "SBS (RRTConnect)", "nav2d_trees", "Least obstacles", "Random"})
    {
        ASSERT_TRUE(j["table1"].contains(method)) << method;
        for (const char *field : {"total_s", "total_with_overhead_s", "gap_closed", "par10", "accuracy"})
            EXPECT_TRUE(j["table1"][method].contains(field)) << method << " " << field;
        EXPECT_GE(j["table1"][method]["total_with_overhead_s"].get<double>(),
                  j["table1"][method]["total_s"].get<double>());
    }
    EXPECT_DOUBLE_EQ(j["table1"]["Oracle"]["gap_closed"].get<double>(), 1.0);
    EXPECT_DOUBLE_EQ(j["table1"]["SBS (RRTConnect)"]["gap_closed"].get<double>(), 0.0);
    EXPECT_GT(j["table1"]["nav2d_trees"]["overhead_s"].get<double>(), 0.0);
    EXPECT_EQ(j["split"]["seed"].get<int>(), 1) << "the split recorded in the model";
    EXPECT_EQ(j["split"]["test"].get<int>(), 385);
    for (const char *planner : {"LazyRRT", "RRT", "RRTConnect", "TRRT"})
    {
        ASSERT_TRUE(j["table2"].contains(planner)) << planner;
        const auto &column = j["table2"][planner];
        EXPECT_FALSE(column.contains("SBS (RRTConnect)"));
        // No method can beat picking the truly easiest problem of each draw.
        for (const char *method : {"nav2d_trees", "Least obstacles", "Random"})
            EXPECT_GE(column[method]["total_s"].get<double>(),
                      column["Oracle"]["total_s"].get<double>());
    }
    // Table III: 100 feasible initial conditions for triples and for sequences of 3 and 5.
    EXPECT_EQ(j["table3_setup"]["planner"], "RRTConnect");
    EXPECT_EQ(j["table3_setup"]["conditions"].get<int>(), 100);
    EXPECT_EQ(j["table3_setup"]["problems_without_cell"]["count"].get<int>(), 0) << "x <= 0.9 in nav2d";
    EXPECT_FALSE(j["table3"].contains("SBS (RRTConnect)"));
    for (const char *method : {"nav2d_trees", "Least obstacles", "Random"})
        EXPECT_GE(j["table3"][method]["total_s"].get<double>(),
                  j["table3"]["Oracle"]["total_s"].get<double>())
            << method;
    EXPECT_TRUE(j["sequences"]["3"]["matches_table3"].get<bool>());
    EXPECT_EQ(j["sequences"]["3"]["methods"]["nav2d_trees"]["total_s"],
              j["table3"]["nav2d_trees"]["total_s"]);
    EXPECT_EQ(j["sequences"]["5"]["conditions"].get<int>(), 100);
    EXPECT_GE(j["sequences"]["5"]["methods"]["nav2d_trees"]["ratio_to_oracle"].get<double>(), 1.0);
}

TEST(EvaluateCommand, Table3PlannerNotEvaluated)
{
    TempDirectory dir;
    expectOneLineError(runCli({"evaluate", "--db", kDb, "--models", kTrees, "--out", dir.file("o"),
                               "--table3-planner", "PRM"}),
                       {"PRM", kDb});
}

TEST(EvaluateCommand, MissingDatabase)
{
    TempDirectory dir;
    const std::string db = dir.file("absent.db");
    expectOneLineError(runCli({"evaluate", "--db", db, "--models", kTrees, "--out", dir.file("out")}), {db});
}

TEST(EvaluateCommand, MissingModel)
{
    TempDirectory dir;
    const std::string model = dir.file("absent.json");
    expectOneLineError(
        runCli({"evaluate", "--db", kDb, "--models", kTrees + "," + model, "--out", dir.file("o")}), {model});
}

TEST(EvaluateCommand, ModelsOnDifferentSplits)
{
    TempDirectory dir;
    const std::string other = dir.file("other_split.json");
    writeModelWithSplitSeed(other, 2);
    expectOneLineError(
        runCli({"evaluate", "--db", kDb, "--models", kTrees + "," + other, "--out", dir.file("o")}),
        {kTrees, other, "split"});
}

TEST(EvaluateCommand, ModelPlannerNotInDatabase)
{
    TempDirectory dir;
    const std::string db = dir.file("two_planners.db");
    makeDatabase(db, 3, {"RRTConnect", "RRT"});
    expectOneLineError(runCli({"evaluate", "--db", db, "--models", kTrees, "--out", dir.file("o")}),
                       {kTrees, db, "LazyRRT"});
}

TEST(EvaluateCommand, EmptyTestSplit)
{
    TempDirectory dir;
    const std::string db = dir.file("one_problem.db");
    makeDatabase(db, 1, {"LazyRRT", "RRT", "RRTConnect", "TRRT"});
    // A split seed that puts the only problem on the training side.
    const RuntimeDataset dataset = loadDataset(LabelDatabase(db, LabelDatabase::Mode::ReadOnly));
    int seed = 0;
    while (!splitByProblem(dataset, static_cast<std::uint64_t>(seed)).test.empty())
        ++seed;
    expectOneLineError(runCli({"evaluate", "--db", db, "--models", kTrees, "--out", dir.file("o"),
                               "--split-seed", std::to_string(seed)}),
                       {db, "no held-out"});
}

TEST(EvaluateCommand, WritesPlotsLinkedFromTheReport)
{
    TempDirectory dir;
    const std::string out = dir.file("report");
    const ProcessResult r = runCli({"evaluate", "--db", kDb, "--models", kTrees, "--out", out, "--resamples",
                                    "20", "--timing-repetitions", "1"});
    ASSERT_TRUE(r.exited && r.exitCode == 0) << describe(r);
    const std::string report = readFile(out + "/report.md", "report");
    for (const char *plot :
         {"predicted_vs_true_nav2d_trees.svg", "cumulative_runtime.svg", "winners.svg", "problems.svg"})
    {
        const std::string svg = readFile(out + "/" + plot, "plot");
        EXPECT_EQ(svg.rfind("<?xml", 0), 0U) << plot;
        EXPECT_NE(svg.find("</svg>"), std::string::npos) << plot;
        EXPECT_NE(report.find(std::string("(") + plot + ")"), std::string::npos) << plot << " not linked";
    }
}

namespace
{
    /// `ompl_portfolio benchmark` on the first `count` held-out problems, as execution.cfg but short.
    void runHeldOutBenchmark(const TempDirectory &dir, const std::string &out, const std::string &planners,
                             int count)
    {
        const std::string cfg = dir.file("execution_small.cfg");
        test::writeBytes(
            cfg,
            "[problem]\nname = small\nproblems = " + kSource +
                "/benchmark_configs/nav2d/heldout_problems.jsonl\nproblems.count = " + std::to_string(count) +
                "\n[benchmark]\ntime_limit = 0.2\nrun_count = 2\nsimplify = false\n[planner]\n" + planners);
        const ProcessResult r = runCli({"benchmark", cfg, "--out", out, "--seed", "1"});
        ASSERT_TRUE(r.exited && r.exitCode == 0) << describe(r);
    }
} // namespace

TEST(EvaluateCommand, ExecutionSectionFromABenchmarkOfHeldOutProblems)
{
    TempDirectory dir;
    const std::string runs = dir.file("execution"), out = dir.file("report");
    runHeldOutBenchmark(dir, runs, "portfolio =\nrrtconnect =\nrace =\n", 2);
    const ProcessResult r = runCli({"evaluate", "--db", kDb, "--models", kTrees, "--out", out, "--json",
                                    "--resamples", "20", "--timing-repetitions", "1", "--execution", runs});
    ASSERT_TRUE(r.exited && r.exitCode == 0) << describe(r);
    const auto j = nlohmann::json::parse(r.out);
    ASSERT_TRUE(j.contains("execution"));
    for (const char *method : {"Portfolio", "RRTConnect", "Race"})
    {
        ASSERT_TRUE(j["execution"].contains(method)) << method;
        const auto &m = j["execution"][method];
        for (const char *field : {"wall_s", "cpu_s", "solved_fraction", "par10"})
            EXPECT_TRUE(m.contains(field)) << method << " " << field;
        EXPECT_GT(m["wall_s"].get<double>(), 0.0) << method;
        EXPECT_GT(m["cpu_s"].get<double>(), 0.0) << method;
        EXPECT_EQ(m["runs"].get<int>(), 4) << method;
    }
    EXPECT_TRUE(j["execution"]["RRTConnect"]["labelled_s"].is_number());
    EXPECT_TRUE(j["execution"]["Race"]["labelled_s"].is_null());
    const auto &setup = j["execution_setup"];
    EXPECT_EQ(setup["problems"].get<int>(), 2);
    EXPECT_EQ(setup["held_out_problems"].get<int>(), 2); // exported from this very split
    EXPECT_EQ(setup["runs_per_problem"].get<int>(), 2);
    const std::string command = setup["command"].get<std::string>();
    EXPECT_EQ(
        command.rfind("ompl_portfolio benchmark " + dir.file("execution_small.cfg") + " --out " + runs, 0),
        0u)
        << command;
    const std::string report = readFile(out + "/report.md", "report");
    EXPECT_NE(report.find("## Real execution"), std::string::npos);
    EXPECT_NE(report.find(command), std::string::npos);
    EXPECT_NE(j["command"].get<std::string>().find("--execution " + runs), std::string::npos);
}

TEST(EvaluateCommand, ExecutionDirectoryWithoutABenchmark)
{
    TempDirectory dir;
    expectOneLineError(runCli({"evaluate", "--db", kDb, "--models", kTrees, "--out", dir.file("o"),
                               "--execution", dir.file("nothing")}),
                       {dir.file("nothing") + "/benchmark.db", "no benchmark database"});
}

TEST(EvaluateCommand, ExecutionWithAPlannerTheEvaluationDoesNotKnow)
{
    TempDirectory dir;
    const std::string runs = dir.file("execution");
    runHeldOutBenchmark(dir, runs, "est =\n", 1);
    expectOneLineError(
        runCli({"evaluate", "--db", kDb, "--models", kTrees, "--out", dir.file("o"), "--execution", runs}),
        {runs + "/benchmark.db", "unexpected planner 'EST'", "Race"});
}

TEST(EvaluateCommand, ValidationSplitScoresTheValidationProblems)
{
    TempDirectory dir;
    const ProcessResult r =
        runCli({"evaluate", "--db", kDb, "--models", kTrees, "--out", dir.file("v"), "--json", "--split",
                "validation", "--resamples", "20", "--timing-repetitions", "1"});
    ASSERT_TRUE(r.exited && r.exitCode == 0) << describe(r);
    const auto j = nlohmann::json::parse(r.out);
    // The shipped split has 164 validation problems and 385 test problems.
    EXPECT_EQ(j["split"]["test"].get<int>(), 164);
    EXPECT_EQ(j["solvable_test_problems"].get<int>() + j["unsolved"]["count"].get<int>(), 164);
    EXPECT_NE(j["command"].get<std::string>().find("--split validation"), std::string::npos);
}

TEST(EnsembleCommand, CombinesRegressorsAndRejectsAClassifierByName)
{
    TempDirectory dir;
    const std::string gnn = kSource + "/models/nav2d_gnn_regress.json", out = dir.file("e.json");
    const ProcessResult r = runCli({"ensemble", "--models", gnn + "," + kTrees, "--out", out});
    ASSERT_TRUE(r.exited && r.exitCode == 0) << describe(r);
    const ProcessResult p = runCli({"predict", "--model", out, "--problems",
                                    kSource + "/benchmark_configs/nav2d/heldout_problems.jsonl", "--json"});
    ASSERT_TRUE(p.exited && p.exitCode == 0) << describe(p);
    EXPECT_EQ(test::lineCount(p.out), 385U);

    // A classifier's scores are not log times: averaging them with a regressor's is an error.
    const std::string classifier = dir.file("classify.json");
    const ProcessResult t =
        runCli({"train", "--db", kDb, "--out", classifier, "--task", "classify", "--epochs", "1"});
    ASSERT_TRUE(t.exited && t.exitCode == 0) << describe(t);
    expectOneLineError(
        runCli({"ensemble", "--models", gnn + "," + classifier, "--out", dir.file("bad.json")}),
        {classifier, "classifier"});
    expectOneLineError(runCli({"ensemble", "--models", gnn, "--out", dir.file("one.json")}),
                       {"at least two"});
}

// The acceptance rule of the committed report: a fresh run of its command (here with the three
// committed models; each method's figures do not depend on the others') gives the same
// deterministic figures, and the overhead-dependent ones within the committed intervals.
TEST(EvaluateCommand, CommittedReportMatchesAFreshRun)
{
    const std::string results = kSource + "/docs/results";
    const auto committed = nlohmann::json::parse(readFile(results + "/evaluation/evaluation.json", "report"));
    TempDirectory dir;
    const ProcessResult r =
        runCli({"evaluate", "--db", kDb, "--models",
                kSource + "/models/nav2d_gnn_regress.json," + kSource +
                    "/models/nav2d_gnn_trees_ensemble.json," + kTrees,
                "--out", dir.file("fresh"), "--json", "--execution", results + "/execution"});
    ASSERT_TRUE(r.exited && r.exitCode == 0) << describe(r);
    const auto fresh = nlohmann::json::parse(r.out);
    const std::vector<std::string> methods{"Oracle",
                                           "SBS (RRTConnect)",
                                           "nav2d_gnn_regress",
                                           "nav2d_gnn_trees_ensemble",
                                           "nav2d_trees",
                                           "Least obstacles",
                                           "Random"};
    for (const std::string &m : methods)
    {
        ASSERT_TRUE(committed["table1"].contains(m)) << m;
        const auto &a = committed["table1"][m], &b = fresh["table1"][m];
        EXPECT_DOUBLE_EQ(a["total_s"].get<double>(), b["total_s"].get<double>()) << m;
        EXPECT_DOUBLE_EQ(a["gap_closed"].get<double>(), b["gap_closed"].get<double>()) << m;
        // Measured overhead varies run to run; the SBS's interval is a point, so allow 0.01 of
        // gap (about 0.025 s of total overhead here) around every interval.
        const auto &ci = a["gap_closed_with_overhead_ci"];
        const double withOverhead = b["gap_closed_with_overhead"].get<double>();
        EXPECT_GE(withOverhead, ci[0].get<double>() - 0.01) << m;
        EXPECT_LE(withOverhead, ci[1].get<double>() + 0.01) << m;
        if (committed["table3"].contains(m))
            EXPECT_DOUBLE_EQ(committed["table3"][m]["total_s"].get<double>(),
                             fresh["table3"][m]["total_s"].get<double>())
                << m;
    }
    for (const auto &[planner, row] : committed["table2"].items())
        for (const std::string &m : methods)
            if (row.contains(m))
                EXPECT_DOUBLE_EQ(row[m]["total_s"].get<double>(),
                                 fresh["table2"][planner][m]["total_s"].get<double>())
                    << planner << " " << m;
    for (const auto &[method, row] : committed["execution"].items())
        for (const char *field : {"wall_s", "cpu_s", "solved_fraction"})
            EXPECT_DOUBLE_EQ(row[field].get<double>(), fresh["execution"][method][field].get<double>())
                << method << " " << field;
}

// On nav2d data every model gets a symmetry row; --mirror-average adds the model averaged over
// the mirror images, whose choices no mirror changes.
TEST(EvaluateCommand, ReportsMirrorSymmetryAndAMirrorAveragedRow)
{
    TempDirectory dir;
    const ProcessResult r =
        runCli({"evaluate", "--db", kDb, "--models", kSource + "/models/nav2d_gnn_regress.json", "--out",
                dir.file("v"), "--json", "--split", "validation", "--resamples", "20", "--timing-repetitions",
                "1", "--mirror-average"});
    ASSERT_TRUE(r.exited && r.exitCode == 0) << describe(r);
    const auto j = nlohmann::json::parse(r.out);
    ASSERT_TRUE(j.contains("symmetry"));
    const auto &model = j["symmetry"]["nav2d_gnn_regress"];
    EXPECT_EQ(model["problems"].get<int>(), 164);
    EXPECT_GT(model["largest_spread"]["mean"].get<double>(), 0.0);
    const auto &averaged = j["symmetry"]["nav2d_gnn_regress (mirror mean)"];
    EXPECT_EQ(averaged["choice_changed"].get<int>(), 0);
    EXPECT_LT(averaged["largest_spread"]["mean"].get<double>(), 1e-5);
    EXPECT_TRUE(j["table1"].contains("nav2d_gnn_regress (mirror mean)"));
    EXPECT_NE(j["command"].get<std::string>().find("--mirror-average"), std::string::npos);
    const std::string report = readFile(dir.file("v/report.md"), "report");
    EXPECT_NE(report.find("## Mirror symmetry"), std::string::npos);
}

// --sensed scores every model again on the held-out scenes as the depth camera sees them.
TEST(EvaluateCommand, SensedRowsScoreThePredictionsFromSensedScenesWithTheTrueLabels)
{
    TempDirectory dir;
    const std::string db = dir.file("small.db");
    makeDatabase(db, 20, {"RRT", "RRTConnect", "TRRT", "LazyRRT"});
    const ProcessResult r = runCli({"evaluate", "--db", db, "--models", kTrees, "--out", dir.file("s"), "--json",
                                    "--resamples", "20", "--timing-repetitions", "1", "--sensed"});
    ASSERT_TRUE(r.exited && r.exitCode == 0) << describe(r);
    const auto j = nlohmann::json::parse(r.out);
    ASSERT_TRUE(j["table1"].contains("nav2d_trees (sensed)")) << r.out;
    EXPECT_EQ(j["table1"]["nav2d_trees (sensed)"]["total_s"].is_number(), true);
    ASSERT_TRUE(j["table1"].contains("nav2d_trees (sensed) with fallback")) << r.out;
    EXPECT_NE(j["command"].get<std::string>().find("--sensed"), std::string::npos);
    EXPECT_NE(j.dump().find("sensed scenes are outside the applicability record of"), std::string::npos);
}
