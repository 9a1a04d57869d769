// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_portfolio/problems/Nav2dFamily.h"
#include "ompl_portfolio/eval/ExecutionResults.h"

#include "ompl_portfolio/core/Error.h"
#include "support/ErrorOf.h"
#include "support/Sqlite.h"
#include "support/TempDirectory.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <functional>

using namespace ompl_portfolio;

namespace
{
    using test::errorOf;

    /// The tables of ompl_benchmark_statistics that the reader uses, with the columns it reads.
    void createTables(test::SqliteConnection &db, bool cpuColumn = true)
    {
        db.exec(
            "CREATE TABLE experiments (id INTEGER PRIMARY KEY, name VARCHAR(512), timelimit REAL, problem_id "
            "VARCHAR(128))");
        db.exec("CREATE TABLE plannerConfigs (id INTEGER PRIMARY KEY, name VARCHAR(512), settings TEXT)");
        db.exec(
            std::string("CREATE TABLE runs (id INTEGER PRIMARY KEY, experimentid INTEGER, plannerid INTEGER, "
                        "time REAL, solved BOOLEAN") +
            (cpuColumn ? ", cpu_time REAL" : "") + ")");
    }

    /// Two problems, two runs each of RRTConnect and a race, limit 1 s (numbers chosen by hand).
    void writeHandMadeBenchmark(const std::string &path)
    {
        test::SqliteConnection db(path, false);
        createTables(db);
        db.exec("INSERT INTO experiments VALUES (1, 'p1', 1.0, 'p1'), (2, 'p2', 1.0, 'p2')");
        db.exec(
            "INSERT INTO plannerConfigs VALUES (1, 'geometric_RRTConnect', ''), (2, 'geometric_Race', '')");
        db.exec("INSERT INTO runs (experimentid, plannerid, time, solved, cpu_time) VALUES "
                "(1, 1, 0.1, 1, 0.1), (1, 1, 0.3, 1, 0.2), (1, 2, 0.05, 1, 0.2), (1, 2, 0.05, 1, 0.1),"
                "(2, 1, 1.02, 0, 0.9), (2, 1, 0.5, 1, 0.5), (2, 2, 1.1, 0, 3.9), (2, 2, 1.05, 0, 4.1)");
    }
} // namespace

TEST(ExecutionResults, HandComputedTotals)
{
    const test::TempDirectory dir;
    writeHandMadeBenchmark(dir.file("benchmark.db"));
    test::writeBytes(dir.file("command.txt"), "ompl_portfolio benchmark x.cfg --out D\n");
    const ExecutionResults r = readExecutionResults(dir.path());
    EXPECT_EQ(r.command, "ompl_portfolio benchmark x.cfg --out D");
    EXPECT_DOUBLE_EQ(r.timeLimitSeconds, 1.0);
    EXPECT_EQ(r.runsPerProblem, 2u);
    EXPECT_EQ(r.problems, (std::vector<std::string>{"p1", "p2"}));
    ASSERT_EQ(r.methods.size(), 2u);

    const ExecutionMethod &single = r.methods[0];
    EXPECT_EQ(single.method, "RRTConnect");
    EXPECT_EQ(single.runs, 4u);
    EXPECT_EQ(single.solvedRuns, 3u);
    EXPECT_DOUBLE_EQ(single.solvedFraction(), 0.75);
    // p1: (0.1 + 0.3) / 2 = 0.2; p2: (1.0 [unsolved: the limit] + 0.5) / 2 = 0.75.
    EXPECT_NEAR(single.wallSeconds, 0.95, 1e-12);
    EXPECT_NEAR(single.measuredWallSeconds, 0.2 + (1.02 + 0.5) / 2, 1e-12); // the overrun counts here
    // CPU as measured: (0.1 + 0.2) / 2 + (0.9 + 0.5) / 2.
    EXPECT_NEAR(single.cpuSeconds, 0.85, 1e-12);
    // (0.1 + 0.3 + 10 + 0.5) / 4.
    EXPECT_NEAR(single.par10Seconds, 2.725, 1e-12);
    EXPECT_FALSE(single.labelledSeconds);

    const ExecutionMethod &race = r.methods[1];
    EXPECT_EQ(race.method, "Race");
    EXPECT_DOUBLE_EQ(race.solvedFraction(), 0.5);
    EXPECT_NEAR(race.wallSeconds, 0.05 + 1.0, 1e-12);
    EXPECT_NEAR(race.cpuSeconds, 0.15 + 4.0, 1e-12); // the unsolved race burnt 4 cores' worth
    EXPECT_NEAR(race.par10Seconds, (0.05 + 0.05 + 10 + 10) / 4, 1e-12);

    const std::string md = executionMarkdown(r);
    EXPECT_NE(md.find("ompl_portfolio benchmark x.cfg --out D"), std::string::npos) << md;
    EXPECT_NE(md.find("| Race | 4 | 50.0 % | 1.050 | 1.125 | 4.150 | 3.69 |"), std::string::npos) << md;
    EXPECT_NE(md.find("Lowest wall time: RRTConnect; lowest CPU time: RRTConnect."), std::string::npos) << md;
}

TEST(ExecutionResults, LabelledTotalsAndNotesAgainstTheLabels)
{
    const test::TempDirectory dir;
    writeHandMadeBenchmark(dir.file("benchmark.db"));
    ExecutionResults r = readExecutionResults(dir.path());
    RuntimeDataset dataset;
    dataset.planners = {"RRT", "RRTConnect"};
    dataset.timeoutSeconds = 2.0;
    for (const char *id : {"p0", "p1", "p2"})
    {
        LabelledProblem problem;
        Nav2dProblem nav2d;
        nav2d.id = id;
        problem.problem = makeNav2dFamilyProblem(nav2d);
        problem.meanSeconds = {0.5, id == std::string("p1") ? 0.25 : 0.125};
        dataset.problems.push_back(problem);
    }
    compareWithLabels(r, dataset, {0, 1}); // p2 is not held out
    EXPECT_EQ(r.labelledProblems, 2u);
    EXPECT_EQ(r.heldOutProblems, 1u);
    ASSERT_TRUE(r.methods[0].labelledSeconds);
    EXPECT_DOUBLE_EQ(*r.methods[0].labelledSeconds, 0.25 + 0.125);
    EXPECT_FALSE(r.methods[1].labelledSeconds); // the race was not labelled
    ASSERT_EQ(r.notes.size(), 2u);
    EXPECT_NE(r.notes[0].find("1 of the 2 benchmark problems are not held-out problems"), std::string::npos);
    EXPECT_NE(r.notes[1].find("differs from the labels' timeout (2.000 s)"), std::string::npos);

    // A benchmark problem without labels: no labelled totals at all (they would cover fewer problems).
    ExecutionResults partial = readExecutionResults(dir.path());
    dataset.problems.pop_back();
    compareWithLabels(partial, dataset, {0, 1});
    EXPECT_FALSE(partial.methods[0].labelledSeconds);
    EXPECT_NE(partial.notes[0].find("1 of the 2 benchmark problems are not in the label data"),
              std::string::npos);
}

TEST(ExecutionResults, ErrorsNameTheDatabase)
{
    const test::TempDirectory dir;
    const std::string db = dir.file("benchmark.db");
    EXPECT_EQ(errorOf([&] { readExecutionResults(dir.path()); }).rfind(db + ": no benchmark database", 0),
              0u);

    test::writeBytes(db, "not a database at all, just text that is long enough to be noticed");
    EXPECT_EQ(errorOf([&] { readExecutionResults(dir.path()); }).rfind(db, 0), 0u);
    std::remove(db.c_str());
    {
        test::SqliteConnection raw(db, false);
        raw.exec("CREATE TABLE runs (id INTEGER)");
    }
    EXPECT_EQ(errorOf([&] { readExecutionResults(dir.path()); }),
              db + ": not a benchmark database (no table 'experiments')");
    std::remove(db.c_str());
    {
        test::SqliteConnection raw(db, false);
        createTables(raw, false);
    }
    EXPECT_NE(errorOf([&] { readExecutionResults(dir.path()); }).find(db + ": its runs have no CPU time"),
              std::string::npos);
    std::remove(db.c_str());
    {
        test::SqliteConnection raw(db, false);
        createTables(raw);
    }
    EXPECT_EQ(errorOf([&] { readExecutionResults(dir.path()); }), db + ": has no runs");
    std::remove(db.c_str());

    writeHandMadeBenchmark(db);
    EXPECT_EQ(errorOf(
                  [&] {
                      readExecutionResults(dir.path(), {"RRTConnect", "Portfolio"});
                  }),
              db + ": unexpected planner 'Race' (expected: RRTConnect, Portfolio)");
    {
        // A portfolio renamed in its .cfg records its choice in every run and is accepted by name.
        test::SqliteConnection raw(db, false);
        raw.exec("ALTER TABLE runs ADD COLUMN chosen_planner VARCHAR(128)");
        raw.exec("UPDATE plannerConfigs SET name = 'geometric_PortfolioSchedule' WHERE id = 2");
        raw.exec("UPDATE runs SET chosen_planner = 'RRTConnect' WHERE plannerid = 2");
    }
    const ExecutionResults renamed = readExecutionResults(dir.path(), {"RRTConnect", "Portfolio"});
    ASSERT_EQ(renamed.methods.size(), 2u);
    EXPECT_EQ(renamed.methods[1].method, "PortfolioSchedule");
    {
        test::SqliteConnection raw(db, false);
        raw.exec("UPDATE runs SET chosen_planner = NULL WHERE plannerid = 2");
    }
    EXPECT_EQ(errorOf(
                  [&] {
                      readExecutionResults(dir.path(), {"RRTConnect", "Portfolio"});
                  }),
              db + ": unexpected planner 'PortfolioSchedule' (expected: RRTConnect, Portfolio)");
    std::remove(db.c_str());
    writeHandMadeBenchmark(db);
    {
        test::SqliteConnection raw(db, false);
        raw.exec("DELETE FROM runs WHERE id = (SELECT max(id) FROM runs)"); // the race's last run on p2
    }
    EXPECT_EQ(
        errorOf([&] { readExecutionResults(dir.path()); }),
        db + ": planner Race has 1 runs on 'p2', RRTConnect 2 on 'p1' (an interrupted or mixed benchmark)");
    {
        test::SqliteConnection raw(db, false);
        raw.exec("UPDATE experiments SET timelimit = 2.0 WHERE id = 2");
    }
    EXPECT_EQ(errorOf([&] { readExecutionResults(dir.path()); }),
              db + ": experiments have different time limits (1.000 s and 2.000 s at 'p2')");
}
