// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_portfolio/dataset/LabelDatabase.h"

#include "ompl_portfolio/core/Error.h"
#include "ompl_portfolio/core/Hash.h"
#include "support/ErrorOf.h"
#include "support/Problems.h"
#include "support/Sqlite.h"
#include "support/TempDirectory.h"

#include <gtest/gtest.h>
#include <ompl/util/Console.h>

#include <csignal>
#include <cstring>
#include <functional>

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

namespace
{
    using namespace ompl_portfolio;
    using test::openProblem;
    using test::recordOf;
    using test::runOf;
    using test::TempDirectory;

    /// The message of the Error that opening throws, or "" if it opens.
    std::string openError(const std::string &path, LabelDatabase::Mode mode)
    {
        try
        {
            LabelDatabase db(path, mode);
        }
        catch (const Error &e)
        {
            return e.what();
        }
        return "";
    }

    bool contains(const std::string &text, const std::string &part)
    {
        return text.find(part) != std::string::npos;
    }

    /// A database with two problems and `runs` runs of planner "A" on problem "p1".
    void createDatabase(const std::string &path, int runs, double timeout = 1.0)
    {
        LabelDatabase db(path, LabelDatabase::Mode::Create);
        db.setMeta("timeout_s", std::to_string(timeout));
        db.addProblems({recordOf(openProblem("p1")), recordOf(openProblem("p2"))});
        db.begin();
        for (int i = 0; i < runs; ++i)
            db.insertRun(runOf("p1", "A", i, RunStatus::Exact, 0.25 * (i + 1) * timeout, timeout)); // within it
        db.commit();
    }

    TEST(LabelDatabase, CreateThenReopenKeepsProblemsRunsAndMeta)
    {
        const TempDirectory dir;
        const std::string path = dir.file("labels.db");
        {
            LabelDatabase db(path, LabelDatabase::Mode::Create);
            EXPECT_EQ(db.path(), path);
            EXPECT_EQ(db.problemCount(), 0U);
            EXPECT_EQ(db.runCount(), 0U);
            db.setMeta("note", "first");
            db.setMeta("note", "second");
            db.setMeta("timeout_s", std::to_string(1.0)); // what label writes before its first run
            db.addProblems({recordOf(openProblem("p1")), recordOf(openProblem("p2"))});
            db.begin();
            db.insertRun(runOf("p1", "RRT", 0, RunStatus::Exact, 0.5));
            db.insertRun(runOf("p1", "RRT", 1, RunStatus::Timeout, 1.0));
            db.commit();
        }
        for (const auto mode : {LabelDatabase::Mode::ReadOnly, LabelDatabase::Mode::ReadWrite})
        {
            const LabelDatabase db(path, mode);
            EXPECT_EQ(db.meta("schema"), "ompl_portfolio.labels");
            EXPECT_EQ(db.meta("schema_version"), std::to_string(LabelDatabase::kSchemaVersion));
            EXPECT_EQ(db.meta("note"), "second");
            EXPECT_EQ(db.meta("absent"), std::nullopt);
            EXPECT_EQ(db.problemCount(), 2U);
            const auto problems = db.problems();
            ASSERT_EQ(problems.size(), 2U);
            EXPECT_EQ(problems[0].problem->id(), "p1");
            EXPECT_EQ(problems[0].line, toJsonLine(openProblem("p1")));
            const auto runs = db.runs();
            ASSERT_EQ(runs.size(), 2U);
            EXPECT_EQ(runs[0].planner, "RRT");
            EXPECT_EQ(runs[0].runIndex, 0);
            EXPECT_EQ(runs[0].status, RunStatus::Exact);
            EXPECT_EQ(runs[0].wallSeconds, 0.5);
            EXPECT_EQ(runs[0].seed, 1000U);
            EXPECT_EQ(runs[0].validityChecks, 100U);
            EXPECT_EQ(runs[1].status, RunStatus::Timeout);
            const auto statistics = db.statistics().at({"p1", "RRT"});
            EXPECT_EQ(statistics.runs, 2);
            EXPECT_EQ(statistics.solved, 1);
            EXPECT_DOUBLE_EQ(statistics.meanSeconds, 0.75);
        }
    }

    TEST(LabelDatabase, MissingFileIsAnErrorUnlessCreating)
    {
        const TempDirectory dir;
        const std::string path = dir.file("absent.db");
        EXPECT_TRUE(contains(openError(path, LabelDatabase::Mode::ReadOnly), path));
        EXPECT_TRUE(contains(openError(path, LabelDatabase::Mode::ReadWrite), path));
        EXPECT_FALSE(test::fileExists(path));
        EXPECT_EQ(openError(path, LabelDatabase::Mode::Create), "");
        EXPECT_TRUE(test::fileExists(path));
    }

    TEST(LabelDatabase, OtherSchemaVersionIsRejected)
    {
        const TempDirectory dir;
        const std::string path = dir.file("labels.db");
        createDatabase(path, 1);
        {
            test::SqliteConnection raw(path, false);
            raw.exec("UPDATE meta SET value = '99' WHERE key = 'schema_version'");
        }
        for (const auto mode :
             {LabelDatabase::Mode::ReadOnly, LabelDatabase::Mode::ReadWrite, LabelDatabase::Mode::Create})
        {
            const std::string message = openError(path, mode);
            EXPECT_TRUE(contains(message, "version")) << message;
            EXPECT_TRUE(contains(message, "99")) << message;
            EXPECT_TRUE(contains(message, path)) << message;
        }
    }

    TEST(LabelDatabase, NonSqliteFileIsRejectedAndLeftUntouched)
    {
        const TempDirectory dir;
        const std::string path = dir.file("garbage.db");
        std::string garbage;
        for (int i = 0; i < 4096; ++i)
            garbage += static_cast<char>((i * 131 + 7) % 256);
        test::writeBytes(path, garbage);
        for (const auto mode :
             {LabelDatabase::Mode::Create, LabelDatabase::Mode::ReadWrite, LabelDatabase::Mode::ReadOnly})
        {
            const std::string message = openError(path, mode);
            EXPECT_TRUE(contains(message, path)) << message;
            EXPECT_TRUE(contains(message, "not")) << message;
            EXPECT_EQ(test::readBytes(path), garbage);
        }
        EXPECT_FALSE(test::fileExists(path + "-wal"));
    }

    TEST(LabelDatabase, SqliteFileWithoutOurTablesIsRejected)
    {
        const TempDirectory dir;
        const std::string path = dir.file("other.db");
        {
            test::SqliteConnection raw(path, false);
            raw.exec("CREATE TABLE inventory(item TEXT, count INTEGER)");
            raw.exec("INSERT INTO inventory VALUES('bolt', 12)");
        }
        const std::string before = test::readBytes(path);
        for (const auto mode :
             {LabelDatabase::Mode::Create, LabelDatabase::Mode::ReadWrite, LabelDatabase::Mode::ReadOnly})
        {
            const std::string message = openError(path, mode);
            EXPECT_TRUE(contains(message, "not a label database")) << message;
            EXPECT_TRUE(contains(message, path)) << message;
        }
        EXPECT_EQ(test::readBytes(path), before);
    }

    TEST(LabelDatabase, ForeignMetaTableIsRejected)
    {
        const TempDirectory dir;
        const std::string path = dir.file("other.db");
        {
            test::SqliteConnection raw(path, false);
            raw.exec("CREATE TABLE meta(key TEXT PRIMARY KEY, value TEXT NOT NULL)");
            raw.exec("INSERT INTO meta VALUES('schema', 'someone.else')");
        }
        const std::string message = openError(path, LabelDatabase::Mode::ReadWrite);
        EXPECT_TRUE(contains(message, "not a label database")) << message;
    }

    TEST(LabelDatabase, DuplicateRunIsAnError)
    {
        const TempDirectory dir;
        const std::string path = dir.file("labels.db");
        createDatabase(path, 2);
        LabelDatabase db(path, LabelDatabase::Mode::ReadWrite);
        db.begin();
        EXPECT_THROW(db.insertRun(runOf("p1", "A", 1, RunStatus::Exact, 0.5)), Error);
        db.rollback();
        EXPECT_EQ(db.runCount(), 2U);
    }

    TEST(LabelDatabase, ReadOnlyDatabaseRefusesRuns)
    {
        const TempDirectory dir;
        const std::string path = dir.file("labels.db");
        createDatabase(path, 1);
        LabelDatabase db(path, LabelDatabase::Mode::ReadOnly);
        EXPECT_THROW(db.insertRun(runOf("p1", "A", 5, RunStatus::Exact, 0.5)), Error);
        EXPECT_THROW(db.mergeFrom(path), Error);
    }

    TEST(LabelDatabase, ProblemWithSameIdButOtherContentIsAnError)
    {
        const TempDirectory dir;
        const std::string path = dir.file("labels.db");
        createDatabase(path, 0);
        LabelDatabase db(path, LabelDatabase::Mode::ReadWrite);
        db.addProblems({recordOf(openProblem("p1"))}); // identical: accepted
        Nav2dProblem changed = openProblem("p1");
        changed.goal.x = 0.3;
        EXPECT_THROW(db.addProblems({recordOf(openProblem("p3")), recordOf(changed)}), Error);
        EXPECT_EQ(db.problemCount(), 2U); // p3 was rolled back with the failing batch
    }

    TEST(LabelDatabase, RunIndexListsStatusesInOrder)
    {
        const TempDirectory dir;
        const std::string path = dir.file("labels.db");
        createDatabase(path, 0);
        LabelDatabase db(path, LabelDatabase::Mode::ReadWrite);
        db.begin();
        db.insertRun(runOf("p2", "B", 2, RunStatus::Censored, 1.0));
        db.insertRun(runOf("p2", "B", 0, RunStatus::Approximate, 1.0));
        db.insertRun(runOf("p2", "B", 1, RunStatus::Killed, 1.5));
        db.commit();
        const auto index = db.runIndex().at({"p2", "B"});
        const std::vector<std::pair<int, RunStatus>> expected{
            {0, RunStatus::Approximate}, {1, RunStatus::Killed}, {2, RunStatus::Censored}};
        EXPECT_EQ(index, expected);
    }

    TEST(LabelDatabase, RunStatusNamesRoundTrip)
    {
        for (const RunStatus status :
             {RunStatus::Exact, RunStatus::Approximate, RunStatus::Timeout, RunStatus::Killed,
              RunStatus::Censored, RunStatus::InvalidStart, RunStatus::InvalidGoal, RunStatus::Crash})
            EXPECT_EQ(runStatusFromString(toString(status)), status);
        EXPECT_THROW(runStatusFromString("finished"), Error);
        EXPECT_TRUE(isTimeoutLike(RunStatus::Timeout));
        EXPECT_TRUE(isTimeoutLike(RunStatus::Killed));
        EXPECT_TRUE(isTimeoutLike(RunStatus::Censored));
        EXPECT_FALSE(isTimeoutLike(RunStatus::Exact));
        EXPECT_FALSE(isTimeoutLike(RunStatus::Crash));
    }

    // ---- merge ----------------------------------------------------------------------------

    TEST(LabelDatabase, MergeAddsNewRowsAndSkipsIdenticalOnes)
    {
        const TempDirectory dir;
        const std::string target = dir.file("target.db"), source = dir.file("source.db");
        createDatabase(target, 2);
        createDatabase(source, 3); // runs 0 and 1 identical to the target's, run 2 new
        LabelDatabase db(target, LabelDatabase::Mode::ReadWrite);
        EXPECT_EQ(db.mergeFrom(source), 1U);
        EXPECT_EQ(db.runCount(), 3U);
        EXPECT_EQ(db.problemCount(), 2U);
        EXPECT_EQ(db.mergeFrom(source), 0U); // merging again changes nothing
        EXPECT_EQ(db.runCount(), 3U);
    }

    TEST(LabelDatabase, MergeIntoEmptyDatabaseCopiesEverything)
    {
        const TempDirectory dir;
        const std::string target = dir.file("target.db"), source = dir.file("source.db");
        createDatabase(source, 3, 0.5);
        LabelDatabase db(target, LabelDatabase::Mode::Create);
        EXPECT_EQ(db.mergeFrom(source), 3U);
        EXPECT_EQ(db.problemCount(), 2U);
        EXPECT_EQ(db.meta("timeout_s"), std::to_string(0.5));
        EXPECT_EQ(test::readRuns(target), test::readRuns(source));
    }

    TEST(LabelDatabase, MergeWithConflictingRunThrowsAndCopiesNothing)
    {
        const TempDirectory dir;
        const std::string target = dir.file("target.db"), source = dir.file("source.db");
        createDatabase(target, 2);
        createDatabase(source, 4);
        {
            test::SqliteConnection raw(source, false);
            raw.exec("UPDATE runs SET wall_s = wall_s + 0.125 WHERE run_index = 1");
        }
        LabelDatabase db(target, LabelDatabase::Mode::ReadWrite);
        try
        {
            db.mergeFrom(source);
            FAIL() << "expected an Error";
        }
        catch (const Error &e)
        {
            EXPECT_TRUE(contains(e.what(), source)) << e.what();
            EXPECT_TRUE(contains(e.what(), "differs")) << e.what();
        }
        EXPECT_EQ(db.runCount(), 2U); // runs 2 and 3 are not copied either
        // The database is still usable after the failed merge.
        db.begin();
        db.insertRun(runOf("p2", "A", 0, RunStatus::Exact, 0.5));
        db.commit();
        EXPECT_EQ(db.runCount(), 3U);
    }

    TEST(LabelDatabase, MergeWithOtherTimeoutThrows)
    {
        const TempDirectory dir;
        const std::string target = dir.file("target.db"), source = dir.file("source.db");
        createDatabase(target, 1, 1.0);
        createDatabase(source, 3, 2.0);
        LabelDatabase db(target, LabelDatabase::Mode::ReadWrite);
        try
        {
            db.mergeFrom(source);
            FAIL() << "expected an Error";
        }
        catch (const Error &e)
        {
            EXPECT_TRUE(contains(e.what(), "timeout")) << e.what();
        }
        EXPECT_EQ(db.runCount(), 1U);
    }

    TEST(LabelDatabase, MergeWithConflictingProblemThrows)
    {
        const TempDirectory dir;
        const std::string target = dir.file("target.db"), source = dir.file("source.db");
        createDatabase(target, 1);
        {
            LabelDatabase other(source, LabelDatabase::Mode::Create);
            other.setMeta("timeout_s", std::to_string(1.0));
            Nav2dProblem changed = openProblem("p1");
            changed.start.x = 0.4;
            other.addProblems({recordOf(changed)});
        }
        LabelDatabase db(target, LabelDatabase::Mode::ReadWrite);
        try
        {
            db.mergeFrom(source);
            FAIL() << "expected an Error";
        }
        catch (const Error &e)
        {
            EXPECT_TRUE(contains(e.what(), "'p1'")) << e.what();
        }
        EXPECT_EQ(db.problems().front().line, toJsonLine(openProblem("p1")));
    }

    TEST(LabelDatabase, MergeFromMissingFileNamesIt)
    {
        const TempDirectory dir;
        createDatabase(dir.file("target.db"), 1);
        LabelDatabase db(dir.file("target.db"), LabelDatabase::Mode::ReadWrite);
        try
        {
            db.mergeFrom(dir.file("absent.db"));
            FAIL() << "expected an Error";
        }
        catch (const Error &e)
        {
            EXPECT_TRUE(contains(e.what(), dir.file("absent.db"))) << e.what();
        }
        EXPECT_FALSE(test::fileExists(dir.file("absent.db")));
    }
    /// The open error of a valid database (createDatabase with 3 runs) after `sql` ran on it.
    std::string errorAfter(const std::string &sql)
    {
        const TempDirectory dir;
        const std::string path = dir.file("labels.db");
        createDatabase(path, 3);
        {
            test::SqliteConnection raw(path, false);
            raw.exec(sql);
        }
        return openError(path, LabelDatabase::Mode::ReadOnly);
    }

    TEST(LabelDatabaseValidation, AValidDatabaseOpensInEveryMode)
    {
        const TempDirectory dir;
        const std::string path = dir.file("labels.db");
        createDatabase(path, 3);
        EXPECT_EQ(openError(path, LabelDatabase::Mode::ReadOnly), "");
        EXPECT_EQ(openError(path, LabelDatabase::Mode::ReadWrite), "");
        EXPECT_EQ(openError(path, LabelDatabase::Mode::Create), "");
    }

    TEST(LabelDatabaseValidation, OutOfRangeValuesNameTableRowAndColumn)
    {
        const std::string where = "table 'runs', row 2 (problem 'p1', planner 'A', run 1), column ";
        std::string e = errorAfter("UPDATE runs SET wall_s = -1 WHERE run_index = 1");
        EXPECT_TRUE(contains(e, where + "'wall_s': must be a finite number >= 0, found -1")) << e;
        e = errorAfter("UPDATE runs SET run_index = -1 WHERE run_index = 0");
        EXPECT_TRUE(contains(e, "row 1 (problem 'p1', planner 'A', run -1), column 'run_index'")) << e;
        e = errorAfter("UPDATE runs SET cpu_s = 'fast' WHERE run_index = 1");
        EXPECT_TRUE(contains(e, where + "'cpu_s': must be a finite number >= 0, found 'fast'")) << e;
        e = errorAfter("UPDATE runs SET validity_checks = -5 WHERE run_index = 1");
        EXPECT_TRUE(contains(e, where + "'validity_checks'")) << e;
        e = errorAfter("UPDATE runs SET seed = 4294967296 WHERE run_index = 1");
        EXPECT_TRUE(contains(e, where + "'seed'")) << e;
        EXPECT_EQ(e.find('\n'), std::string::npos);
    }

    TEST(LabelDatabaseValidation, StatusVocabularyAndSolvedFlagAreChecked)
    {
        std::string e = errorAfter("UPDATE runs SET status = 'great' WHERE run_index = 1");
        EXPECT_TRUE(contains(e, "column 'status': unknown status 'great' (known: exact, approximate,")) << e;
        e = errorAfter("UPDATE runs SET solved = 0 WHERE run_index = 1");
        EXPECT_TRUE(contains(e, "column 'solved': is 0 but status is 'exact'")) << e;
        e = errorAfter("UPDATE runs SET status = 'timeout' WHERE run_index = 1");
        EXPECT_TRUE(contains(e, "column 'solved': is 1 but status is 'timeout'")) << e;
        e = errorAfter("UPDATE runs SET wall_s = 5 WHERE run_index = 1");
        EXPECT_TRUE(contains(e, "column 'wall_s': is 5.0 s, over the 1.0 s limit, for an exact run")) << e;
    }

    TEST(LabelDatabaseValidation, OneTimeoutPerDatabase)
    {
        std::string e = errorAfter("UPDATE runs SET timeout_s = 2 WHERE run_index = 2");
        EXPECT_TRUE(contains(e, "row 3 (problem 'p1', planner 'A', run 2), column 'timeout_s': is 2.0 but earlier "
                                "runs have 1"))
            << e;
        e = errorAfter("UPDATE runs SET timeout_s = 2");
        EXPECT_TRUE(contains(e, "column 'timeout_s': is 2.0 but meta timeout_s is 1")) << e;
        e = errorAfter("UPDATE meta SET value = 'soon' WHERE key = 'timeout_s'");
        EXPECT_TRUE(contains(e, "table 'meta', row ")) << e;
        EXPECT_TRUE(contains(e, "timeout_s must be a positive number of seconds, found 'soon'")) << e;
    }

    TEST(LabelDatabaseValidation, ProblemsMustAgreeWithTheirLine)
    {
        std::string e = errorAfter("UPDATE problems SET fingerprint = '0000000000000000' WHERE problem_id = 'p2'");
        EXPECT_TRUE(contains(e, "table 'problems', row 2 (problem 'p2'), column 'fingerprint'")) << e;
        e = errorAfter("UPDATE problems SET line = replace(line, '\"p2\"', '\"p3\"'), fingerprint = 'x' "
                       "WHERE problem_id = 'p2'");
        EXPECT_TRUE(contains(e, "column 'fingerprint'")) << e;
        e = errorAfter("UPDATE problems SET family = 'other' WHERE problem_id = 'p2'");
        EXPECT_TRUE(contains(e, "column 'family': is 'other' but the line says 'nav2d'")) << e;
        e = errorAfter("UPDATE problems SET line = '[[[[', fingerprint = 'x' WHERE problem_id = 'p1'");
        EXPECT_TRUE(contains(e, "table 'problems', row 1 (problem 'p1')")) << e;
    }

    TEST(LabelDatabaseValidation, ProblemIdInTheLineMustBeTheKey)
    {
        const TempDirectory dir;
        const std::string path = dir.file("labels.db");
        createDatabase(path, 1);
        {
            // A consistent fingerprint, so only the id disagrees.
            test::SqliteConnection raw(path, false);
            const std::string line = toJsonLine(openProblem("elsewhere"));
            raw.exec("UPDATE problems SET line = '" + line + "', fingerprint = '" + toHex(fnv1a64(line)) +
                     "' WHERE problem_id = 'p2'");
        }
        const std::string e = openError(path, LabelDatabase::Mode::ReadOnly);
        EXPECT_TRUE(contains(e, "(problem 'p2'), column 'line': holds problem id 'elsewhere'")) << e;
    }

    TEST(LabelDatabaseValidation, OrphanRunsAndBrokenFilesAreErrors)
    {
        std::string e = errorAfter("DELETE FROM problems WHERE problem_id = 'p1'");
        EXPECT_TRUE(contains(e, "column 'problem_id': names no row of table 'problems' (an orphan run)")) << e;
        e = errorAfter("ALTER TABLE runs ADD COLUMN extra INTEGER");
        EXPECT_TRUE(contains(e, "table 'runs' has other columns")) << e;

        // A page overwritten in the middle of the file.
        const TempDirectory dir;
        const std::string path = dir.file("labels.db");
        createDatabase(path, 3);
        {
            test::SqliteConnection raw(path, false);
            raw.exec("PRAGMA journal_mode=DELETE");
        }
        std::string bytes = test::readBytes(path);
        ASSERT_GT(bytes.size(), 3u * 4096u);
        for (std::size_t i = 2 * 4096 + 8; i < 3 * 4096; ++i)
            bytes[i] = static_cast<char>(0x5a);
        test::writeBytes(path, bytes);
        e = openError(path, LabelDatabase::Mode::ReadOnly);
        EXPECT_TRUE(contains(e, path)) << e;
        EXPECT_NE(e, "");
        EXPECT_EQ(e.find('\n'), std::string::npos) << e;
    }

    TEST(LabelDatabaseValidation, PlannerNamesMustBeNamesAndOneLine)
    {
        std::string e = errorAfter("UPDATE runs SET planner = 'RRT Connect' WHERE run_index = 1");
        EXPECT_TRUE(contains(e, "table 'runs', row 3 (problem 'p1', planner 'RRT Connect', run 1), column "
                                "'planner': must be a planner name"))
            << e;
        e = errorAfter("UPDATE runs SET planner = 'RRT' || char(10) || 'x' WHERE run_index = 1");
        EXPECT_TRUE(contains(e, "found 'RRT\\x0ax'")) << e;
        EXPECT_EQ(e.find('\n'), std::string::npos) << e;
        // Keys are escaped too: a problem id with a line break stays on one line.
        e = errorAfter("UPDATE problems SET problem_id = 'p' || char(10) || '2' WHERE problem_id = 'p2'");
        EXPECT_TRUE(contains(e, "(problem 'p\\x0a2')")) << e;
        EXPECT_EQ(e.find('\n'), std::string::npos) << e;
    }

    /// Collects OMPL's warnings while alive.
    class WarningCapture : public ompl::msg::OutputHandler
    {
    public:
        WarningCapture() : previous_(ompl::msg::getOutputHandler()) { ompl::msg::useOutputHandler(this); }
        ~WarningCapture() override { ompl::msg::useOutputHandler(previous_); }
        void log(const std::string &text, ompl::msg::LogLevel level, const char *, int) override
        {
            if (level == ompl::msg::LOG_WARN)
                warnings.push_back(text);
        }
        std::vector<std::string> warnings;

    private:
        ompl::msg::OutputHandler *previous_;
    };

    TEST(LabelDatabaseValidation, AnUnregisteredPlannerWarnsOncePerDatabaseAndOpens)
    {
        // Labels of a plugin planner are read (info, merge, train, evaluate) without loading it.
        const TempDirectory dir;
        const std::string path = dir.file("plugin.db");
        createDatabase(path, 3); // planner "A" is not registered
        const WarningCapture capture;
        EXPECT_EQ(openError(path, LabelDatabase::Mode::ReadOnly), "");
        EXPECT_EQ(openError(path, LabelDatabase::Mode::ReadOnly), "");
        ASSERT_EQ(capture.warnings.size(), 1U);
        const std::string &w = capture.warnings.front();
        EXPECT_TRUE(contains(w, "label database '" + path + "': table 'runs', row 1 (problem 'p1', run 0), column "
                                "'planner': planner 'A' is not a registered planner (labels of a plugin planner: "
                                "load it with --plugin"))
            << w;
        EXPECT_EQ(w.find('\n'), std::string::npos) << w;
    }

    TEST(LabelDatabaseValidation, TimesNoRunCanTakeAreErrors)
    {
        // createDatabase: exact runs of 0.25, 0.5, 0.75 s with a 1 s limit (killed after 2 s).
        std::string e = errorAfter("UPDATE runs SET cpu_s = 100 WHERE run_index = 1");
        EXPECT_TRUE(contains(e, "row 2 (problem 'p1', planner 'A', run 1), column 'cpu_s': is 100.0 s, more than "
                                "the solving thread can use in its 0.5 s of wall time"))
            << e;
        e = errorAfter("UPDATE runs SET cpu_s = 0.9 WHERE run_index = 1");
        EXPECT_TRUE(contains(e, "column 'cpu_s'")) << e;
        e = errorAfter("UPDATE runs SET status = 'killed', solved = 0, wall_s = 1e9, cpu_s = 0 WHERE run_index = 1");
        EXPECT_TRUE(contains(e, "column 'wall_s': is 1000000000.0 s, longer than any run with a 1.0 s limit takes "
                                "(killed after 2 s; at most 14 s accepted)"))
            << e;
        // Within the bounds: less CPU than wall time, and a kill recorded late on a loaded machine.
        EXPECT_EQ(errorAfter("UPDATE runs SET cpu_s = 0.1 WHERE run_index = 1"), "");
        EXPECT_EQ(errorAfter("UPDATE runs SET status = 'killed', solved = 0, wall_s = 3.5, cpu_s = 0 "
                             "WHERE run_index = 1"),
                  "");
    }

    TEST(LabelDatabaseValidation, RunsNeedTheMetaTimeout)
    {
        std::string e = errorAfter("DELETE FROM meta WHERE key = 'timeout_s'");
        EXPECT_TRUE(contains(e, "': table 'meta', column 'key': no row 'timeout_s'")) << e;
        // Without runs there is no limit to agree with yet (a database label has just created).
        const TempDirectory dir;
        const std::string path = dir.file("empty.db");
        createDatabase(path, 0);
        {
            test::SqliteConnection raw(path, false);
            raw.exec("DELETE FROM meta WHERE key = 'timeout_s'");
        }
        EXPECT_EQ(openError(path, LabelDatabase::Mode::ReadOnly), "");
    }

    TEST(LabelDatabaseValidation, TablesAndMetaKeysOfOthersAreAccepted)
    {
        // What SQLite's shell, DB Browser or a user's notes add beside our tables.
        EXPECT_EQ(errorAfter("CREATE TABLE notes(text TEXT); INSERT INTO notes VALUES ('checked'); "
                             "CREATE INDEX runs_by_planner ON runs(planner); "
                             "CREATE VIEW solved AS SELECT * FROM runs WHERE solved = 1; ANALYZE; "
                             "INSERT INTO meta VALUES ('labelled_by', 'a cluster')"),
                  "");
    }

    TEST(LabelDatabaseValidation, MergeCopiesNoGarbage)
    {
        const TempDirectory dir;
        const std::string target = dir.file("target.db"), source = dir.file("source.db");
        createDatabase(source, 3);
        {
            test::SqliteConnection raw(source, false);
            raw.exec("UPDATE runs SET wall_s = -1, status = 'timeout', solved = 0 WHERE run_index = 2");
        }
        LabelDatabase db(target, LabelDatabase::Mode::Create);
        const std::string e = test::errorOf([&] { db.mergeFrom(source); });
        EXPECT_TRUE(contains(e, "label database '" + source + "': table 'runs', row 3")) << e;
        EXPECT_EQ(db.runCount(), 0U);
        EXPECT_EQ(db.problemCount(), 0U);
    }

    /// Runs `f` in a forked child and returns what it wrote to the pipe.
    std::string inChild(const std::function<std::string()> &f)
    {
        int fds[2];
        if (::pipe(fds) != 0)
            return "pipe failed";
        const pid_t pid = ::fork();
        if (pid == 0)
        {
            ::close(fds[0]);
            std::string message;
            try
            {
                message = f();
            }
            catch (const std::exception &e)
            {
                message = std::string("exception: ") + e.what();
            }
            const ssize_t written = ::write(fds[1], message.data(), message.size());
            ::_exit(written == static_cast<ssize_t>(message.size()) ? 0 : 1);
        }
        ::close(fds[1]);
        std::string result;
        char buffer[512];
        ssize_t n;
        while ((n = ::read(fds[0], buffer, sizeof buffer)) > 0)
            result.append(buffer, static_cast<std::size_t>(n));
        ::close(fds[0]);
        int status = 0;
        ::waitpid(pid, &status, 0);
        return result;
    }

    TEST(LabelDatabaseLock, ASecondWriterProcessIsToldAnotherHoldsIt)
    {
        const TempDirectory dir;
        const std::string path = dir.file("labels.db");
        createDatabase(path, 1);
        {
            LabelDatabase writer(path, LabelDatabase::Mode::ReadWrite);
            for (LabelDatabase::Mode mode : {LabelDatabase::Mode::ReadWrite, LabelDatabase::Mode::Create})
            {
                const std::string e = inChild([&] { return openError(path, mode); });
                EXPECT_EQ(e, "label database '" + path + "' is held by another labeller or merge (lock '" + path +
                                 ".lock'); label shards into separate databases and merge them");
            }
            // Readers are not writers.
            EXPECT_EQ(inChild([&] { return openError(path, LabelDatabase::Mode::ReadOnly); }), "");
        }
        // Released with the writer, and the lock file is gone with it.
        EXPECT_FALSE(test::fileExists(path + ".lock"));
        EXPECT_EQ(inChild([&] { return openError(path, LabelDatabase::Mode::ReadWrite); }), "");
    }

    TEST(LabelDatabaseLock, AKilledWriterLeavesNoStaleLock)
    {
        const TempDirectory dir;
        const std::string path = dir.file("labels.db");
        createDatabase(path, 1);
        int ready[2];
        ASSERT_EQ(::pipe(ready), 0);
        const pid_t pid = ::fork();
        if (pid == 0)
        {
            LabelDatabase writer(path, LabelDatabase::Mode::ReadWrite);
            const char byte = 1;
            if (::write(ready[1], &byte, 1) != 1)
                ::_exit(1);
            ::pause();
            ::_exit(0);
        }
        char byte = 0;
        ASSERT_EQ(::read(ready[0], &byte, 1), 1);
        EXPECT_TRUE(contains(openError(path, LabelDatabase::Mode::ReadWrite), "is held by another labeller"));
        ::kill(pid, SIGKILL);
        int status = 0;
        ::waitpid(pid, &status, 0);
        ::close(ready[0]);
        ::close(ready[1]);
        EXPECT_TRUE(test::fileExists(path + ".lock")); // left behind by the kill, but not held
        EXPECT_EQ(openError(path, LabelDatabase::Mode::ReadWrite), "");
    }

    TEST(LabelDatabase, FullDiskIsAClearErrorNamingTheFile)
    {
        const TempDirectory dir;
        const std::string path = dir.file("labels.db");
        createDatabase(path, 1);
        // A file size limit makes the writes beyond it fail as on a full disk (SQLite then ends
        // the transaction itself; the labeller's ROLLBACK used to replace the error with "cannot
        // rollback - no transaction is active").
        const std::string e = inChild(
            [&]
            {
                std::signal(SIGXFSZ, SIG_IGN);
                LabelDatabase db(path, LabelDatabase::Mode::ReadWrite);
                const rlimit limit{256 * 1024, 256 * 1024};
                ::setrlimit(RLIMIT_FSIZE, &limit);
                return test::errorOf(
                    [&]
                    {
                        db.begin();
                        try
                        {
                            for (int i = 0; i < 100000; ++i)
                                db.insertRun(runOf("p2", std::string(200, 'B') + std::to_string(i), 0,
                                                   RunStatus::Timeout, 1.0));
                            db.commit();
                        }
                        catch (...)
                        {
                            db.rollback();
                            throw;
                        }
                    });
            });
        EXPECT_TRUE(contains(e, "label database '" + path + "': ")) << e;
        EXPECT_TRUE(contains(e, "File too large") || contains(e, "no space left on the disk")) << e;
        EXPECT_FALSE(contains(e, "no transaction is active")) << e;
        EXPECT_EQ(e.find('\n'), std::string::npos) << e;
        // Nothing of the failed transaction, everything from before.
        LabelDatabase db(path, LabelDatabase::Mode::ReadOnly);
        EXPECT_EQ(db.runCount(), 1U);
    }
} // namespace
