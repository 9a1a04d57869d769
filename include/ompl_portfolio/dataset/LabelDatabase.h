// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include "ompl_portfolio/problems/ProblemFile.h"

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

struct sqlite3;
struct sqlite3_stmt;

namespace ompl_portfolio
{
    /// How one labelling run ended. Only Exact counts as solved.
    enum class RunStatus
    {
        Exact,       ///< exact solution within the limit
        Approximate, ///< the planner returned only an approximate solution
        Timeout,     ///< no exact solution within the limit
        Killed,      ///< overran the limit and was killed by the labeller
        Censored,    ///< not run: the budget rule gave up on this planner for this problem
        InvalidStart,
        InvalidGoal,
        Crash, ///< the planner threw or its process died
    };
    const char *toString(RunStatus status);
    RunStatus runStatusFromString(const std::string &name);
    /// Timeout, Killed and Censored: the run used the whole budget without a solution.
    bool isTimeoutLike(RunStatus status);
    /// When the labeller kills a run that ignores its limit: timeout_s + max(1 s, 50 % of it).
    double killLimitSeconds(double timeoutSeconds);

    /// One measured (or censored) run of a planner on a problem.
    struct RunRecord
    {
        std::string problemId;
        std::string planner;
        int runIndex{0};
        std::uint32_t seed{0};
        RunStatus status{RunStatus::Timeout};
        double wallSeconds{0.0}; ///< wall time of solve() only
        double cpuSeconds{0.0};  ///< thread CPU time of solve()
        std::uint64_t validityChecks{0};
        double timeoutSeconds{0.0};

        bool solved() const { return status == RunStatus::Exact; }
    };

    /// Per (problem, planner): number of runs, solved runs, and the mean time with unsolved
    /// runs counted as the timeout (the paper's "average completion time").
    struct PlannerStatistics
    {
        int runs{0};
        int solved{0};
        double meanSeconds{0.0};
    };

    /// The SQLite database of labelled runs (schema in docs/formats.md). Writes go through
    /// explicit transactions in WAL mode, so a process killed at any moment leaves every
    /// committed run intact and none half-written.
    class LabelDatabase
    {
    public:
        static constexpr int kSchemaVersion = 1;

        enum class Mode
        {
            ReadOnly,  ///< the file must exist
            ReadWrite, ///< the file must exist
            Create     ///< open or create
        };

        /// Throws Error naming the file if it is missing (ReadOnly/ReadWrite), not a SQLite
        /// database, not a label database, of another schema version, or fails validate().
        /// ReadWrite and Create hold the database's writer lock (an exclusive lock on
        /// `path + ".lock"`) while open: a second labelling or merging process is an Error naming
        /// the file, not a UNIQUE constraint or "database is locked" failure half way.
        LabelDatabase(const std::string &path, Mode mode);
        ~LabelDatabase();
        LabelDatabase(const LabelDatabase &) = delete;
        LabelDatabase &operator=(const LabelDatabase &) = delete;

        const std::string &path() const { return path_; }

        /// A metadata value (e.g. "timeout_s"), if set.
        std::optional<std::string> meta(const std::string &key) const;
        void setMeta(const std::string &key, const std::string &value);

        /// Store problems; a problem already present must have the same line, else Error.
        void addProblems(const std::vector<ProblemRecord> &problems);
        std::vector<ProblemRecord> problems() const;
        std::size_t problemCount() const;

        void begin();
        void commit();
        void rollback();
        /// Insert one run (inside begin()/commit()); a run already present is an Error.
        void insertRun(const RunRecord &run);

        /// Every run's (index, status), per (problem id, planner), indices ascending.
        std::map<std::pair<std::string, std::string>, std::vector<std::pair<int, RunStatus>>>
        runIndex() const;
        std::vector<RunRecord> runs() const;
        std::size_t runCount() const;
        /// Aggregates per (problem id, planner).
        std::map<std::pair<std::string, std::string>, PlannerStatistics> statistics() const;

        /// The one validating reader of label databases, run on every open: PRAGMA integrity_check,
        /// the tables' columns, `meta` values, and every row of `problems` (types, fingerprint, the
        /// line parses and agrees with its id and family) and `runs` (types, ranges, status
        /// vocabulary, solved iff exact, one timeout matching `meta` (required once there are runs),
        /// times no run can take, a problem row for each run, planner names). A well-formed planner
        /// name that is not registered only warns (labels of a plugin planner not loaded here).
        /// Tables and meta keys of others are left alone (SQLite tools add some).
        /// Throws Error("label database 'PATH': table 'T', row N (...), column 'C': what").
        void validate() const;

        /// Copy problems and runs of another label database into this one, in one transaction.
        /// Identical rows already present are skipped; a row that differs (same key, other
        /// values) or a different timeout is an Error and nothing is copied. Returns the number
        /// of runs added.
        std::size_t mergeFrom(const std::string &otherPath);

    private:
        void exec(const std::string &sql);
        void createSchema();
        void checkSchema();
        /// ROLLBACK if a transaction is open (SQLite ends it by itself after e.g. a full disk);
        /// never throws, so the error that caused it is the one reported.
        void rollbackQuietly() noexcept;
        void acquireWriterLock();
        void releaseWriterLock() noexcept;

        std::string path_;
        sqlite3 *db_{nullptr};
        sqlite3_stmt *insertRun_{nullptr};
        int lockFd_{-1};
    };
} // namespace ompl_portfolio
