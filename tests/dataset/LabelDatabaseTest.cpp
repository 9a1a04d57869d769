// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_portfolio/dataset/LabelDatabase.h"

#include "ompl_portfolio/core/Error.h"
#include "support/Problems.h"
#include "support/Sqlite.h"
#include "support/TempDirectory.h"

#include <gtest/gtest.h>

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
            db.insertRun(runOf("p1", "A", i, RunStatus::Exact, 0.25 * (i + 1), timeout));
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
} // namespace
