// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_portfolio/dataset/LabelDatabase.h"

#include "ompl_portfolio/core/Error.h"
#include "ompl_portfolio/core/Hash.h"
#include "ompl_portfolio/problems/ProblemFamily.h"

#include "SqliteStatement.h"

#include <sqlite3.h>

#include <cmath>
#include <cstring>

#include <sys/stat.h>

namespace ompl_portfolio
{
    namespace
    {
        constexpr RunStatus kAllStatuses[] = {
            RunStatus::Exact,    RunStatus::Approximate,  RunStatus::Timeout,     RunStatus::Killed,
            RunStatus::Censored, RunStatus::InvalidStart, RunStatus::InvalidGoal, RunStatus::Crash};

        bool fileExists(const std::string &path)
        {
            struct stat st;
            return ::stat(path.c_str(), &st) == 0;
        }

        const char *kInsertRunSql = "INSERT INTO runs(problem_id, planner, run_index, seed, solved, wall_s, "
                                    "cpu_s, validity_checks, status, "
                                    "timeout_s) VALUES (?,?,?,?,?,?,?,?,?,?)";
    } // namespace

    const char *toString(RunStatus status)
    {
        switch (status)
        {
        case RunStatus::Exact:
            return "exact";
        case RunStatus::Approximate:
            return "approximate";
        case RunStatus::Timeout:
            return "timeout";
        case RunStatus::Killed:
            return "killed";
        case RunStatus::Censored:
            return "censored";
        case RunStatus::InvalidStart:
            return "invalid_start";
        case RunStatus::InvalidGoal:
            return "invalid_goal";
        case RunStatus::Crash:
            return "crash";
        }
        return "unknown";
    }

    RunStatus runStatusFromString(const std::string &name)
    {
        for (RunStatus s : kAllStatuses)
            if (name == toString(s))
                return s;
        throw Error("unknown run status '" + name + "'");
    }

    bool isTimeoutLike(RunStatus status)
    {
        return status == RunStatus::Timeout || status == RunStatus::Killed || status == RunStatus::Censored;
    }

    LabelDatabase::LabelDatabase(const std::string &path, Mode mode) : path_(path)
    {
        const bool existed = fileExists(path);
        if (mode != Mode::Create && !existed)
            throw Error("label database '" + path + "' does not exist");
        int flags = mode == Mode::ReadOnly ? SQLITE_OPEN_READONLY : SQLITE_OPEN_READWRITE;
        if (mode == Mode::Create)
            flags |= SQLITE_OPEN_CREATE;
        if (sqlite3_open_v2(path.c_str(), &db_, flags, nullptr) != SQLITE_OK)
        {
            const std::string reason = db_ ? sqlite3_errmsg(db_) : "out of memory";
            sqlite3_close(db_);
            db_ = nullptr;
            throw Error("cannot open label database '" + path + "': " + reason);
        }
        sqlite3_busy_timeout(db_, 10000);
        try
        {
            // Reading the schema first turns "file is not a database" into a clear error
            // before anything could be written to a foreign file.
            bool empty = false;
            {
                SqliteStatement probe(db_, "SELECT count(*) FROM sqlite_master", path_);
                probe.step();
                empty = probe.integer(0) == 0;
            }
            if (empty && mode == Mode::Create)
                createSchema();
            else
                checkSchema();
            if (mode != Mode::ReadOnly)
            {
                exec("PRAGMA journal_mode=WAL");
                exec("PRAGMA synchronous=NORMAL");
                if (sqlite3_prepare_v2(db_, kInsertRunSql, -1, &insertRun_, nullptr) != SQLITE_OK)
                    throw Error(path_ + ": SQL error: " + sqlite3_errmsg(db_));
            }
        }
        catch (const Error &e)
        {
            sqlite3_finalize(insertRun_);
            sqlite3_close(db_);
            db_ = nullptr;
            const std::string what = e.what();
            // SQLite reports a foreign file as "file is not a database".
            if (what.find("not a database") != std::string::npos)
                throw Error("'" + path + "' is not a label database (not an SQLite file)");
            throw;
        }
    }

    LabelDatabase::~LabelDatabase()
    {
        sqlite3_finalize(insertRun_);
        sqlite3_close(db_);
    }

    void LabelDatabase::exec(const std::string &sql)
    {
        char *message = nullptr;
        if (sqlite3_exec(db_, sql.c_str(), nullptr, nullptr, &message) != SQLITE_OK)
        {
            const std::string reason = message ? message : sqlite3_errmsg(db_);
            sqlite3_free(message);
            throw Error(path_ + ": SQL error: " + reason);
        }
    }

    void LabelDatabase::createSchema()
    {
        exec("BEGIN");
        exec("CREATE TABLE meta(key TEXT PRIMARY KEY, value TEXT NOT NULL)");
        exec("CREATE TABLE problems(problem_id TEXT PRIMARY KEY, family TEXT NOT NULL, line TEXT NOT NULL, "
             "fingerprint TEXT NOT NULL)");
        exec("CREATE TABLE runs(problem_id TEXT NOT NULL REFERENCES problems(problem_id), planner TEXT NOT "
             "NULL, "
             "run_index INTEGER NOT NULL, seed INTEGER NOT NULL, solved INTEGER NOT NULL, wall_s REAL NOT "
             "NULL, "
             "cpu_s REAL NOT NULL, validity_checks INTEGER NOT NULL, status TEXT NOT NULL, timeout_s REAL "
             "NOT NULL, "
             "PRIMARY KEY(problem_id, planner, run_index)) WITHOUT ROWID");
        exec("INSERT INTO meta VALUES('schema', 'ompl_portfolio.labels')");
        exec("INSERT INTO meta VALUES('schema_version', '" + std::to_string(kSchemaVersion) + "')");
        exec("COMMIT");
    }

    void LabelDatabase::checkSchema()
    {
        SqliteStatement table(db_, "SELECT count(*) FROM sqlite_master WHERE type='table' AND name='meta'",
                              path_);
        table.step();
        if (table.integer(0) == 0)
            throw Error("'" + path_ + "' is an SQLite database but not a label database (no 'meta' table)");
        const auto schema = meta("schema");
        if (!schema || *schema != "ompl_portfolio.labels")
            throw Error("'" + path_ + "' is an SQLite database but not a label database");
        const auto version = meta("schema_version");
        if (!version || *version != std::to_string(kSchemaVersion))
            throw Error("label database '" + path_ + "' has schema version " + (version ? *version : "none") +
                        "; this program reads version " + std::to_string(kSchemaVersion));
    }

    std::optional<std::string> LabelDatabase::meta(const std::string &key) const
    {
        SqliteStatement s(db_, "SELECT value FROM meta WHERE key = ?", path_);
        s.bind(1, key);
        if (!s.step())
            return std::nullopt;
        return s.text(0);
    }

    void LabelDatabase::setMeta(const std::string &key, const std::string &value)
    {
        SqliteStatement s(db_, "INSERT OR REPLACE INTO meta(key, value) VALUES (?, ?)", path_);
        s.bind(1, key);
        s.bind(2, value);
        s.step();
    }

    void LabelDatabase::addProblems(const std::vector<ProblemRecord> &problems)
    {
        exec("BEGIN");
        try
        {
            SqliteStatement find(db_, "SELECT line FROM problems WHERE problem_id = ?", path_);
            SqliteStatement insert(
                db_, "INSERT INTO problems(problem_id, family, line, fingerprint) VALUES (?,?,?,?)", path_);
            for (const ProblemRecord &record : problems)
            {
                find.reset();
                insert.reset();
                find.bind(1, record.problem->id());
                if (find.step())
                {
                    if (find.text(0) != record.line)
                        throw Error("label database '" + path_ +
                                    "' already holds a different problem with id '" + record.problem->id() +
                                    "'");
                }
                else
                {
                    insert.bind(1, record.problem->id());
                    insert.bind(2, record.problem->family());
                    insert.bind(3, record.line);
                    insert.bind(4, toHex(fnv1a64(record.line)));
                    insert.step();
                }
            }
            exec("COMMIT");
        }
        catch (...)
        {
            exec("ROLLBACK");
            throw;
        }
    }

    std::vector<ProblemRecord> LabelDatabase::problems() const
    {
        std::vector<ProblemRecord> result;
        SqliteStatement s(db_, "SELECT problem_id, line FROM problems ORDER BY problem_id", path_);
        while (s.step())
        {
            ProblemRecord record;
            record.line = s.text(1);
            try
            {
                record.problem = problemFromLine(record.line);
            }
            catch (const Error &e)
            {
                throw Error(path_ + ": problem '" + s.text(0) + "': " + e.what());
            }
            result.push_back(std::move(record));
        }
        return result;
    }

    std::size_t LabelDatabase::problemCount() const
    {
        SqliteStatement s(db_, "SELECT count(*) FROM problems", path_);
        s.step();
        return static_cast<std::size_t>(s.integer(0));
    }

    void LabelDatabase::begin()
    {
        exec("BEGIN IMMEDIATE");
    }

    void LabelDatabase::commit()
    {
        exec("COMMIT");
    }

    void LabelDatabase::rollback()
    {
        exec("ROLLBACK");
    }

    void LabelDatabase::insertRun(const RunRecord &run)
    {
        if (!insertRun_)
            throw Error("label database '" + path_ + "' is open read-only");
        sqlite3_reset(insertRun_);
        sqlite3_bind_text(insertRun_, 1, run.problemId.c_str(), -1, SQLITE_TRANSIENT);
        sqlite3_bind_text(insertRun_, 2, run.planner.c_str(), -1, SQLITE_TRANSIENT);
        sqlite3_bind_int64(insertRun_, 3, run.runIndex);
        sqlite3_bind_int64(insertRun_, 4, run.seed);
        sqlite3_bind_int64(insertRun_, 5, run.solved() ? 1 : 0);
        sqlite3_bind_double(insertRun_, 6, run.wallSeconds);
        sqlite3_bind_double(insertRun_, 7, run.cpuSeconds);
        sqlite3_bind_int64(insertRun_, 8, static_cast<std::int64_t>(run.validityChecks));
        sqlite3_bind_text(insertRun_, 9, toString(run.status), -1, SQLITE_STATIC);
        sqlite3_bind_double(insertRun_, 10, run.timeoutSeconds);
        if (sqlite3_step(insertRun_) != SQLITE_DONE)
            throw Error(path_ + ": cannot store run " + std::to_string(run.runIndex) + " of " + run.planner +
                        " on " + run.problemId + ": " + sqlite3_errmsg(db_));
    }

    std::map<std::pair<std::string, std::string>, std::vector<std::pair<int, RunStatus>>>
    LabelDatabase::runIndex() const
    {
        std::map<std::pair<std::string, std::string>, std::vector<std::pair<int, RunStatus>>> index;
        SqliteStatement s(
            db_,
            "SELECT problem_id, planner, run_index, status FROM runs ORDER BY problem_id, planner, run_index",
            path_);
        while (s.step())
            index[{s.text(0), s.text(1)}].emplace_back(static_cast<int>(s.integer(2)),
                                                       runStatusFromString(s.text(3)));
        return index;
    }

    std::vector<RunRecord> LabelDatabase::runs() const
    {
        std::vector<RunRecord> result;
        SqliteStatement s(
            db_,
            "SELECT problem_id, planner, run_index, seed, wall_s, cpu_s, validity_checks, status, timeout_s "
            "FROM runs ORDER BY problem_id, planner, run_index",
            path_);
        while (s.step())
        {
            RunRecord r;
            r.problemId = s.text(0);
            r.planner = s.text(1);
            r.runIndex = static_cast<int>(s.integer(2));
            r.seed = static_cast<std::uint32_t>(s.integer(3));
            r.wallSeconds = s.real(4);
            r.cpuSeconds = s.real(5);
            r.validityChecks = static_cast<std::uint64_t>(s.integer(6));
            r.status = runStatusFromString(s.text(7));
            r.timeoutSeconds = s.real(8);
            result.push_back(std::move(r));
        }
        return result;
    }

    std::size_t LabelDatabase::runCount() const
    {
        SqliteStatement s(db_, "SELECT count(*) FROM runs", path_);
        s.step();
        return static_cast<std::size_t>(s.integer(0));
    }

    std::map<std::pair<std::string, std::string>, PlannerStatistics> LabelDatabase::statistics() const
    {
        std::map<std::pair<std::string, std::string>, PlannerStatistics> result;
        SqliteStatement s(
            db_,
            "SELECT problem_id, planner, count(*), sum(solved), "
            "avg(CASE WHEN solved THEN wall_s ELSE timeout_s END) FROM runs GROUP BY problem_id, planner",
            path_);
        while (s.step())
            result[{s.text(0), s.text(1)}] =
                PlannerStatistics{static_cast<int>(s.integer(2)), static_cast<int>(s.integer(3)), s.real(4)};
        return result;
    }

    std::size_t LabelDatabase::mergeFrom(const std::string &otherPath)
    {
        if (!insertRun_)
            throw Error("label database '" + path_ + "' is open read-only");
        {
            // Validates the other file (exists, label database, schema version) before attaching.
            LabelDatabase other(otherPath, Mode::ReadOnly);
            const auto ours = meta("timeout_s"), theirs = other.meta("timeout_s");
            if (ours && theirs && std::abs(std::stod(*ours) - std::stod(*theirs)) > 1e-9)
                throw Error("cannot merge '" + otherPath + "' (timeout " + *theirs + " s) into '" + path_ +
                            "' (timeout " + *ours + " s)");
            const auto ourRule = meta("censor_after"), theirRule = other.meta("censor_after");
            if (ourRule && theirRule && *ourRule != *theirRule)
                throw Error("cannot merge '" + otherPath + "' (censor_after " + *theirRule + ") into '" +
                            path_ + "' (censor_after " + *ourRule + ")");
        }
        SqliteStatement attach(db_, "ATTACH DATABASE ? AS other", path_);
        attach.bind(1, otherPath);
        attach.step();
        std::size_t added = 0;
        try
        {
            exec("BEGIN IMMEDIATE");
            try
            {
                SqliteStatement conflictingProblems(
                    db_,
                    "SELECT o.problem_id FROM other.problems o JOIN main.problems m "
                    "USING(problem_id) WHERE o.line != m.line LIMIT 1",
                    path_);
                if (conflictingProblems.step())
                    throw Error("cannot merge '" + otherPath + "': problem '" + conflictingProblems.text(0) +
                                "' differs from the one in '" + path_ + "'");
                SqliteStatement conflictingRuns(
                    db_,
                    "SELECT o.problem_id, o.planner, o.run_index FROM other.runs o JOIN main.runs m "
                    "USING(problem_id, planner, run_index) WHERE o.seed != m.seed OR o.status != m.status OR "
                    "o.wall_s != m.wall_s OR o.cpu_s != m.cpu_s OR o.validity_checks != m.validity_checks OR "
                    "o.solved != m.solved OR o.timeout_s != m.timeout_s LIMIT 1",
                    path_);
                if (conflictingRuns.step())
                    throw Error("cannot merge '" + otherPath + "': run " +
                                std::to_string(conflictingRuns.integer(2)) + " of " +
                                conflictingRuns.text(1) + " on " + conflictingRuns.text(0) +
                                " differs from the one in '" + path_ + "'");
                exec("INSERT OR IGNORE INTO main.problems SELECT * FROM other.problems");
                exec("INSERT OR IGNORE INTO main.runs SELECT * FROM other.runs");
                added = static_cast<std::size_t>(sqlite3_changes(db_));
                exec("INSERT OR IGNORE INTO main.meta SELECT * FROM other.meta");
                exec("COMMIT");
            }
            catch (...)
            {
                exec("ROLLBACK");
                throw;
            }
        }
        catch (...)
        {
            exec("DETACH DATABASE other");
            throw;
        }
        exec("DETACH DATABASE other");
        return added;
    }
} // namespace ompl_portfolio
