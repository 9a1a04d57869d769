// SPDX-License-Identifier: BSD-3-Clause
// A labelling job killed at any moment must leave a consistent database, and the same command
// must then finish the job without duplicates or gaps.
#include "cli/Subprocess.h"
#include "ompl_portfolio/dataset/LabelDatabase.h"
#include "support/Sqlite.h"
#include "support/TempDirectory.h"

#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <thread>

namespace
{
    namespace test = ompl_portfolio::test;
    using test::ChildProcess;
    using test::describe;
    using test::ProcessResult;
    using test::TempDirectory;

    constexpr int kRuns = 6;
    const std::vector<std::string> kPlanners{"RRTConnect", "RRT"};

    /// A labelling job on `problems` generated problems. The machine decides how long it takes,
    /// so a test that finds it too short to interrupt asks for a bigger one.
    struct LabelJob
    {
        TempDirectory dir;
        int problems;
        std::string problemFile = dir.file("problems.jsonl");
        std::string db = dir.file("labels.db");

        explicit LabelJob(int problemCount) : problems(problemCount)
        {
            const ProcessResult r = test::runCli(
                {"generate", "--count", std::to_string(problems), "--seed", "17", "--out", problemFile});
            if (!(r.exited && r.exitCode == 0))
                throw std::runtime_error("generate failed: " + describe(r));
        }

        std::int64_t totalRuns() const { return static_cast<std::int64_t>(problems) * 2 * kRuns; }

        std::vector<std::string> command() const
        {
            return test::cliCommand({"label", "--problems", problemFile, "--db", db, "--planners",
                                     "RRTConnect,RRT", "--runs", std::to_string(kRuns), "--timeout", "0.3",
                                     "--jobs", "2", "--progress", "none"});
        }
    };

    enum class Interruption
    {
        Interrupted,  ///< the signal arrived while the job was running
        FinishedFirst ///< the job ended before it had recorded more than `atLeast` runs
    };

    /// Start the job, wait until its database holds more than `atLeast` runs (it commits in
    /// batches), then send `signal`. Returns how the child ended.
    Interruption runUntilThenSignal(const LabelJob &job, std::int64_t atLeast, int signal,
                                    ProcessResult &result)
    {
        ChildProcess child(job.command());
        for (;;)
        {
            const auto runs = test::tryCountRuns(job.db);
            if (runs && *runs > atLeast && *runs < job.totalRuns())
            {
                child.sendSignal(signal);
                result = child.wait();
                // The last few runs may complete before the signal lands.
                const bool completed = result.exited && result.exitCode == 0;
                return completed ? Interruption::FinishedFirst : Interruption::Interrupted;
            }
            if (child.finished())
            {
                result = child.wait();
                return Interruption::FinishedFirst;
            }
            std::this_thread::sleep_for(std::chrono::milliseconds(5));
        }
    }

    /// The database opens (for SQLite and for the library), holds no duplicate key (besides the
    /// PRIMARY KEY guaranteeing it) and only run indices the command asked for.
    void expectConsistent(const LabelJob &job)
    {
        const ompl_portfolio::LabelDatabase labels(job.db, ompl_portfolio::LabelDatabase::Mode::ReadOnly);
        test::SqliteConnection db(job.db, true);
        EXPECT_EQ(static_cast<std::int64_t>(labels.runCount()), db.integer("SELECT count(*) FROM runs"));
        EXPECT_EQ(db.rows("PRAGMA integrity_check"), (std::vector<std::vector<std::string>>{{"ok"}}));
        const std::int64_t all = db.integer("SELECT count(*) FROM runs");
        const std::int64_t distinct =
            db.integer("SELECT count(*) FROM (SELECT DISTINCT problem_id, planner, run_index FROM runs)");
        EXPECT_EQ(all, distinct);
        EXPECT_EQ(db.integer("SELECT count(*) FROM runs WHERE run_index < 0 OR run_index >= " +
                             std::to_string(kRuns)),
                  0);
        EXPECT_EQ(
            db.integer("SELECT count(*) FROM runs WHERE problem_id NOT IN (SELECT problem_id FROM problems)"),
            0);
    }

    /// Every run recorded before is still there with the same measurement.
    void expectKept(const std::map<test::RunKey, test::RunValues> &before,
                    const std::map<test::RunKey, test::RunValues> &after)
    {
        for (const auto &[key, values] : before)
        {
            const auto it = after.find(key);
            ASSERT_NE(it, after.end())
                << "run lost: " << std::get<0>(key) << " " << std::get<1>(key) << " " << std::get<2>(key);
            EXPECT_EQ(it->second, values);
        }
    }

    /// Every (problem, planner) has run indices 0 .. kRuns-1 exactly once.
    void expectComplete(const LabelJob &job)
    {
        const auto runs = test::readRuns(job.db);
        EXPECT_EQ(static_cast<std::int64_t>(runs.size()), job.totalRuns());
        test::SqliteConnection db(job.db, true);
        const auto pairs =
            db.rows("SELECT p.problem_id, count(r.run_index), min(r.run_index), max(r.run_index), "
                    "count(DISTINCT r.run_index), count(DISTINCT r.planner) FROM problems p "
                    "LEFT JOIN runs r USING(problem_id) GROUP BY p.problem_id");
        EXPECT_EQ(static_cast<int>(pairs.size()), job.problems);
        for (const auto &row : pairs)
        {
            SCOPED_TRACE(row[0]);
            EXPECT_EQ(row[1], std::to_string(2 * kRuns));
            EXPECT_EQ(row[2], "0");
            EXPECT_EQ(row[3], std::to_string(kRuns - 1));
            EXPECT_EQ(row[5], "2");
            for (const std::string &planner : kPlanners)
                EXPECT_EQ(db.integer("SELECT count(DISTINCT run_index) FROM runs WHERE problem_id = '" +
                                     row[0] + "' AND planner = '" + planner + "'"),
                          kRuns);
        }
    }

    /// Problem counts to try, smallest first. Twelve problems take about three of the labeller's
    /// 0.5 s commit intervals on 2 cores; a faster machine may finish a job before the second
    /// kill, so the job grows until it can be interrupted twice.
    const std::vector<int> kJobSizes{12, 24, 48, 96};

    TEST(KillResume, SigkillTwiceThenResumeCompletesWithoutDuplicates)
    {
        for (const int size : kJobSizes)
        {
            SCOPED_TRACE("job of " + std::to_string(size) + " problems");
            const LabelJob job(size);

            // First kill: as soon as the first batch of runs is committed.
            ProcessResult first;
            if (runUntilThenSignal(job, 0, SIGKILL, first) == Interruption::FinishedFirst)
                continue;
            ASSERT_FALSE(first.exited) << describe(first);
            EXPECT_EQ(first.signal, SIGKILL);
            expectConsistent(job);
            const auto afterFirstKill = test::readRuns(job.db);
            RecordProperty("job_problems", size);
            RecordProperty("runs_after_first_kill", static_cast<int>(afterFirstKill.size()));
            ASSERT_GT(afterFirstKill.size(), 0U);
            ASSERT_LT(static_cast<std::int64_t>(afterFirstKill.size()), job.totalRuns());

            // Second kill at another moment: once the restarted job has committed new runs.
            ProcessResult second;
            if (runUntilThenSignal(job, static_cast<std::int64_t>(afterFirstKill.size()), SIGKILL, second) ==
                Interruption::FinishedFirst)
                continue;
            ASSERT_FALSE(second.exited) << describe(second);
            EXPECT_EQ(second.signal, SIGKILL);
            expectConsistent(job);
            const auto afterSecondKill = test::readRuns(job.db);
            RecordProperty("runs_after_second_kill", static_cast<int>(afterSecondKill.size()));
            EXPECT_GT(afterSecondKill.size(), afterFirstKill.size());
            EXPECT_LT(static_cast<std::int64_t>(afterSecondKill.size()), job.totalRuns());
            expectKept(afterFirstKill, afterSecondKill);

            // The same command again finishes the job.
            const ProcessResult last = test::runProcess(job.command());
            ASSERT_TRUE(last.exited && last.exitCode == 0) << describe(last);
            expectConsistent(job);
            expectComplete(job);
            expectKept(afterSecondKill, test::readRuns(job.db));

            // And once more does nothing.
            const auto complete = test::readRuns(job.db);
            const ProcessResult idle = test::runProcess(job.command());
            ASSERT_TRUE(idle.exited && idle.exitCode == 0) << describe(idle);
            EXPECT_NE(idle.out.find("0 runs executed"), std::string::npos) << idle.out;
            EXPECT_EQ(test::readRuns(job.db), complete);
            return;
        }
        FAIL() << "every job finished before it could be killed";
    }

    TEST(KillResume, SigtermStopsWithExitCode130AndKeepsRecordedRuns)
    {
        for (const int size : kJobSizes)
        {
            SCOPED_TRACE("job of " + std::to_string(size) + " problems");
            const LabelJob job(size);
            ProcessResult stopped;
            std::map<test::RunKey, test::RunValues> beforeSignal;
            {
                ChildProcess child(job.command());
                bool signalled = false;
                while (!child.finished())
                {
                    const auto runs = test::tryCountRuns(job.db);
                    if (runs && *runs > 0 && *runs < job.totalRuns())
                    {
                        beforeSignal = test::readRuns(job.db);
                        child.sendSignal(SIGTERM);
                        signalled = true;
                        break;
                    }
                    std::this_thread::sleep_for(std::chrono::milliseconds(5));
                }
                stopped = child.wait();
                if (!signalled)
                    continue;
            }
            if (stopped.exited && stopped.exitCode == 0)
                continue; // finished before the signal was handled: too small a job
            ASSERT_TRUE(stopped.exited) << describe(stopped);
            EXPECT_EQ(stopped.exitCode, 130) << describe(stopped);
            RecordProperty("job_problems", size);
            RecordProperty("runs_before_signal", static_cast<int>(beforeSignal.size()));
            EXPECT_NE(stopped.err.find("interrupted"), std::string::npos) << stopped.err;
            expectConsistent(job);
            const auto afterSignal = test::readRuns(job.db);
            RecordProperty("runs_after_signal", static_cast<int>(afterSignal.size()));
            expectKept(beforeSignal, afterSignal);
            EXPECT_LT(static_cast<std::int64_t>(afterSignal.size()), job.totalRuns());

            const ProcessResult resumed = test::runProcess(job.command());
            ASSERT_TRUE(resumed.exited && resumed.exitCode == 0) << describe(resumed);
            expectComplete(job);
            expectKept(afterSignal, test::readRuns(job.db));
            return;
        }
        FAIL() << "every job finished before it could be stopped";
    }
} // namespace
