// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_portfolio/dataset/LabelDatabase.h"

#include "ompl_portfolio/core/Error.h"
#include "ompl_portfolio/core/Hash.h"
#include "ompl_portfolio/core/Numbers.h"
#include "ompl_portfolio/core/Strings.h"
#include "ompl_portfolio/planning/PlannerRegistry.h"
#include "ompl_portfolio/problems/ProblemFamily.h"

#include "SqliteStatement.h"

#include <ompl/util/Console.h>
#include <sqlite3.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <memory>
#include <mutex>
#include <set>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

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

        /// `text` fit for a one-line message: control characters as \xHH, at most 40 bytes.
        std::string printable(const std::string &text)
        {
            std::string out;
            for (std::size_t i = 0; i < text.size(); ++i)
            {
                if (i == 40)
                    return out + "...";
                const auto c = static_cast<unsigned char>(text[i]);
                if (c < 0x20 || c == 0x7f)
                {
                    static const char digits[] = "0123456789abcdef";
                    out += std::string("\\x") + digits[c >> 4] + digits[c & 0xf];
                }
                else
                    out += static_cast<char>(c);
            }
            return out;
        }

        /// Why `name` cannot be a planner's name ("" if it can): registry names are OMPL class
        /// names or a plugin's, listed comma-separated in `children` and written into benchmark logs.
        std::string plannerNameFault(const std::string &name)
        {
            const auto allowed = [](char c)
            { return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.' || c == ':'; };
            if (!name.empty() && name.size() <= 100 && std::isalpha(static_cast<unsigned char>(name.front())) &&
                std::all_of(name.begin(), name.end(), allowed))
                return "";
            return "must be a planner name (a letter, then letters, digits, '_', '-', '.' or ':', at most 100), "
                   "found '" +
                   printable(name) + "'";
        }

        /// Warns once per process and (database, planner) about labels of a planner that is not
        /// registered: accepted, since a plugin planner's labels are read (info, merge, train,
        /// evaluate) without running it, but a typo should not pass unseen.
        void warnUnregisteredPlanner(const std::string &path, const std::string &where, const std::string &planner)
        {
            static std::mutex mutex;
            static std::set<std::pair<std::string, std::string>> warned;
            {
                const std::lock_guard<std::mutex> lock(mutex);
                if (!warned.emplace(path, planner).second)
                    return;
            }
            OMPL_WARN("%s: planner '%s' is not a registered planner (labels of a plugin planner: load it with "
                      "--plugin to run it; known: %s)",
                      where.c_str(), planner.c_str(), joined(plannerFactories().names()).c_str());
        }

        /// SQLite's message, saying plainly when the disk is full and which system error an I/O
        /// error was (e.g. "File too large" beyond a file size limit).
        std::string sqliteReason(sqlite3 *db)
        {
            const int code = sqlite3_errcode(db);
            std::string reason = sqlite3_errmsg(db);
            if (code == SQLITE_FULL)
                reason = "no space left on the disk (" + reason + ")";
            else if (code == SQLITE_IOERR && sqlite3_system_errno(db) != 0)
                reason += std::string(" (") + std::strerror(sqlite3_system_errno(db)) + ")";
            return reason;
        }

        /// Reads one row of a validated table and names the row and column in its errors.
        class RowChecker
        {
        public:
            RowChecker(sqlite3_stmt *statement, std::string path, std::string table)
                : statement_(statement), path_(std::move(path)), table_(std::move(table))
            {
            }

            void next(std::size_t row, std::string key)
            {
                row_ = row;
                key_ = std::move(key);
            }

            [[noreturn]] void fail(const std::string &column, const std::string &what) const
            {
                throw Error("label database '" + path_ + "': table '" + table_ + "', row " + std::to_string(row_) +
                            (key_.empty() ? "" : " (" + key_ + ")") + (column.empty() ? "" : ", column '" + column + "'") +
                            ": " + what);
            }

            std::string found(int i) const
            {
                if (sqlite3_column_type(statement_, i) == SQLITE_NULL)
                    return "NULL";
                const unsigned char *t = sqlite3_column_text(statement_, i);
                const std::string text = printable(t ? reinterpret_cast<const char *>(t) : "");
                return sqlite3_column_type(statement_, i) == SQLITE_TEXT ? "'" + text + "'" : text;
            }

            std::string text(int i, const char *column) const
            {
                if (sqlite3_column_type(statement_, i) != SQLITE_TEXT)
                    fail(column, "must be text, found " + found(i));
                const unsigned char *t = sqlite3_column_text(statement_, i);
                return std::string(reinterpret_cast<const char *>(t),
                                   static_cast<std::size_t>(sqlite3_column_bytes(statement_, i)));
            }

            std::int64_t integer(int i, const char *column, std::int64_t lo, std::int64_t hi) const
            {
                const std::int64_t v = sqlite3_column_int64(statement_, i);
                if (sqlite3_column_type(statement_, i) != SQLITE_INTEGER || v < lo || v > hi)
                    fail(column, "must be an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) +
                                     "], found " + found(i));
                return v;
            }

            /// A REAL column: stored as a number (REAL affinity keeps non-numeric text as text).
            double real(int i, const char *column, double lo) const
            {
                const int type = sqlite3_column_type(statement_, i);
                const double v = sqlite3_column_double(statement_, i);
                if ((type != SQLITE_FLOAT && type != SQLITE_INTEGER) || !std::isfinite(v) || v < lo)
                    fail(column, "must be a finite number >= " + formatNumber(lo) + ", found " + found(i));
                return v;
            }

            static std::string formatNumber(double v)
            {
                std::string text = std::to_string(v);
                text.erase(text.find_last_not_of('0') + 1);
                if (!text.empty() && text.back() == '.')
                    text.pop_back();
                return text;
            }

        private:
            sqlite3_stmt *statement_;
            std::string path_;
            std::string table_;
            std::size_t row_{0};
            std::string key_;
        };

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

    double killLimitSeconds(double timeoutSeconds)
    {
        return timeoutSeconds + std::max(1.0, 0.5 * timeoutSeconds);
    }

    LabelDatabase::LabelDatabase(const std::string &path, Mode mode) : path_(path)
    {
        const bool existed = fileExists(path);
        if (mode != Mode::Create && !existed)
            throw Error("label database '" + path + "' does not exist");
        int flags = mode == Mode::ReadOnly ? SQLITE_OPEN_READONLY : SQLITE_OPEN_READWRITE;
        if (mode == Mode::Create)
            flags |= SQLITE_OPEN_CREATE;
        // Before SQLite opens (and maybe creates) the file, so two writers never race on it.
        if (mode != Mode::ReadOnly)
            acquireWriterLock();
        if (sqlite3_open_v2(path.c_str(), &db_, flags, nullptr) != SQLITE_OK)
        {
            const std::string reason = db_ ? sqlite3_errmsg(db_) : "out of memory";
            sqlite3_close(db_);
            db_ = nullptr;
            releaseWriterLock();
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
            {
                checkSchema();
                validate();
            }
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
            releaseWriterLock();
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
        releaseWriterLock();
    }

    void LabelDatabase::acquireWriterLock()
    {
        // A POSIX record lock on a file beside the database: released by the kernel when the
        // process dies (a killed labeller never leaves a stale lock), not inherited by the forked
        // labelling workers, and apart from the database file, whose locks SQLite manages.
        const std::string lockPath = path_ + ".lock";
        for (int attempt = 0; attempt < 10; ++attempt)
        {
            const int fd = ::open(lockPath.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
            if (fd < 0)
                throw Error("cannot lock label database '" + path_ + "': cannot open '" + lockPath +
                            "': " + std::strerror(errno));
            struct flock lock
            {
            };
            lock.l_type = F_WRLCK;
            lock.l_whence = SEEK_SET;
            if (::fcntl(fd, F_SETLK, &lock) != 0)
            {
                const int error = errno;
                ::close(fd);
                if (error == EACCES || error == EAGAIN)
                    throw Error("label database '" + path_ +
                                "' is held by another labeller or merge (lock '" + lockPath +
                                "'); label shards into separate databases and merge them");
                throw Error("cannot lock label database '" + path_ + "': " + std::strerror(error));
            }
            // The holder before us may have removed the file after we opened it: then our lock
            // is on a deleted file and a third process could lock a new one. Retry on the new one.
            struct stat opened, current;
            if (::fstat(fd, &opened) == 0 && ::stat(lockPath.c_str(), &current) == 0 &&
                opened.st_ino == current.st_ino && opened.st_dev == current.st_dev)
            {
                lockFd_ = fd;
                return;
            }
            ::close(fd);
        }
        throw Error("cannot lock label database '" + path_ + "': its lock file '" + lockPath +
                    "' keeps being replaced");
    }

    void LabelDatabase::releaseWriterLock() noexcept
    {
        if (lockFd_ < 0)
            return;
        ::unlink((path_ + ".lock").c_str()); // while still holding it, see acquireWriterLock
        ::close(lockFd_);
        lockFd_ = -1;
    }

    void LabelDatabase::exec(const std::string &sql)
    {
        char *message = nullptr;
        if (sqlite3_exec(db_, sql.c_str(), nullptr, nullptr, &message) != SQLITE_OK)
        {
            sqlite3_free(message);
            const std::string reason = sqliteReason(db_);
            throw Error("label database '" + path_ + "': " + sql.substr(0, sql.find(' ')) + " failed: " + reason);
        }
    }

    void LabelDatabase::rollbackQuietly() noexcept
    {
        if (db_ && !sqlite3_get_autocommit(db_))
            sqlite3_exec(db_, "ROLLBACK", nullptr, nullptr, nullptr);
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
            rollbackQuietly();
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
        // After a full disk (and some other errors) SQLite has already rolled the transaction
        // back; a second ROLLBACK would replace the real error with "no transaction is active".
        if (!sqlite3_get_autocommit(db_))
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
            throw Error("label database '" + path_ + "': cannot store run " + std::to_string(run.runIndex) +
                        " of " + run.planner + " on " + run.problemId + ": " + sqliteReason(db_));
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

    void LabelDatabase::validate() const
    {
        const std::string where = "label database '" + path_ + "'";
        {
            SqliteStatement integrity(db_, "PRAGMA integrity_check", path_);
            if (integrity.step() && integrity.text(0) != "ok")
                throw Error(where + " fails PRAGMA integrity_check: " + integrity.text(0));
        }
        const std::pair<const char *, std::vector<std::string>> tables[] = {
            {"meta", {"key", "value"}},
            {"problems", {"problem_id", "family", "line", "fingerprint"}},
            {"runs",
             {"problem_id", "planner", "run_index", "seed", "solved", "wall_s", "cpu_s", "validity_checks", "status",
              "timeout_s"}}};
        for (const auto &[table, expected] : tables)
        {
            std::vector<std::string> columns;
            SqliteStatement info(db_, std::string("PRAGMA table_info(") + table + ")", path_);
            while (info.step())
                columns.push_back(info.text(1));
            if (columns != expected)
            {
                std::string list;
                for (const std::string &c : expected)
                    list += (list.empty() ? "" : ", ") + c;
                throw Error(where + ": table '" + table + "' " + (columns.empty() ? "is missing" : "has other columns") +
                            " (expected " + list + ")");
            }
        }

        std::optional<double> timeout;
        {
            SqliteStatement s(db_, "SELECT key, value FROM meta ORDER BY key", path_);
            RowChecker row(nullptr, path_, "meta");
            std::size_t number = 0;
            while (s.step())
            {
                row.next(++number, "key '" + printable(s.text(0)) + "'");
                const std::string value = s.text(1);
                if (s.text(0) == "timeout_s")
                {
                    timeout = parseFiniteNumber(value);
                    if (!timeout || !(*timeout > 0))
                        row.fail("value", "timeout_s must be a positive number of seconds, found '" + value + "'");
                }
                else if (s.text(0) == "censor_after" &&
                         (value.empty() || value.size() > 9 || value.find_first_not_of("0123456789") != std::string::npos))
                    row.fail("value", "censor_after must be a non-negative integer, found '" + value + "'");
            }
        }

        std::set<std::string> problemIds;
        {
            sqlite3_stmt *raw = nullptr;
            if (sqlite3_prepare_v2(db_, "SELECT problem_id, family, line, fingerprint FROM problems ORDER BY problem_id",
                                   -1, &raw, nullptr) != SQLITE_OK)
                throw Error(where + ": cannot read table 'problems': " + sqlite3_errmsg(db_));
            const std::unique_ptr<sqlite3_stmt, int (*)(sqlite3_stmt *)> statement(raw, sqlite3_finalize);
            RowChecker row(raw, path_, "problems");
            std::size_t number = 0;
            int rc = SQLITE_ROW;
            while ((rc = sqlite3_step(raw)) == SQLITE_ROW)
            {
                row.next(++number, "");
                const std::string id = row.text(0, "problem_id");
                row.next(number, "problem '" + printable(id) + "'");
                const std::string family = row.text(1, "family");
                const std::string line = row.text(2, "line");
                const std::string fingerprint = row.text(3, "fingerprint");
                if (fingerprint != toHex(fnv1a64(line)))
                    row.fail("fingerprint", "is " + fingerprint + " but the line's FNV-1a 64 is " +
                                                toHex(fnv1a64(line)) + " (the line was changed)");
                ProblemPtr problem;
                try
                {
                    problem = problemFromLine(line);
                }
                catch (const Error &e)
                {
                    row.fail("line", e.what());
                }
                if (problem->id() != id)
                    row.fail("line", "holds problem id '" + problem->id() + "'");
                if (problem->family() != family)
                    row.fail("family", "is '" + family + "' but the line says '" + problem->family() + "'");
                problemIds.insert(id);
            }
            if (rc != SQLITE_DONE)
                throw Error(where + ": cannot read table 'problems': " + sqlite3_errmsg(db_));
        }

        sqlite3_stmt *raw = nullptr;
        if (sqlite3_prepare_v2(db_,
                               "SELECT problem_id, planner, run_index, seed, solved, wall_s, cpu_s, validity_checks, "
                               "status, timeout_s FROM runs ORDER BY problem_id, planner, run_index",
                               -1, &raw, nullptr) != SQLITE_OK)
            throw Error(where + ": cannot read table 'runs': " + sqlite3_errmsg(db_));
        const std::unique_ptr<sqlite3_stmt, int (*)(sqlite3_stmt *)> statement(raw, sqlite3_finalize);
        RowChecker row(raw, path_, "runs");
        std::optional<double> runTimeout;
        std::size_t number = 0;
        int rc = SQLITE_ROW;
        while ((rc = sqlite3_step(raw)) == SQLITE_ROW)
        {
            row.next(++number, "");
            const std::string id = row.text(0, "problem_id");
            const std::string planner = row.text(1, "planner");
            row.next(number, "problem '" + printable(id) + "', planner '" + printable(planner) + "', run " +
                                 row.found(2));
            if (!timeout)
                throw Error(where + ": table 'meta', column 'key': no row 'timeout_s' (the per-run limit, "
                                    "which label writes before its first run; required once there are runs)");
            if (const std::string fault = plannerNameFault(planner); !fault.empty())
                row.fail("planner", fault);
            if (!plannerFactories().contains(planner))
                warnUnregisteredPlanner(path_, where + ": table 'runs', row " + std::to_string(number) + " (problem '" +
                                            printable(id) + "', run " + row.found(2) + "), column 'planner'",
                                        planner);
            if (!problemIds.count(id))
                row.fail("problem_id", "names no row of table 'problems' (an orphan run)");
            row.integer(2, "run_index", 0, std::numeric_limits<int>::max() - 1);
            row.integer(3, "seed", 0, std::numeric_limits<std::uint32_t>::max());
            const std::int64_t solved = row.integer(4, "solved", 0, 1);
            const double wall = row.real(5, "wall_s", 0.0);
            const double cpu = row.real(6, "cpu_s", 0.0);
            row.integer(7, "validity_checks", 0, std::numeric_limits<std::int64_t>::max());
            const std::string statusText = row.text(8, "status");
            RunStatus status;
            try
            {
                status = runStatusFromString(statusText);
            }
            catch (const Error &)
            {
                std::string known;
                for (RunStatus s : kAllStatuses)
                    known += std::string(known.empty() ? "" : ", ") + toString(s);
                row.fail("status", "unknown status '" + statusText + "' (known: " + known + ")");
            }
            const double runLimit = row.real(9, "timeout_s", 0.0);
            if (!(runLimit > 0))
                row.fail("timeout_s", "must be positive, found " + row.found(9));
            // No run lasts beyond the labeller's kill limit by more than its polling delay; the
            // margin (twice the limit, plus 10 s) keeps a heavily loaded labeller's kills valid.
            const double longest = 2.0 * killLimitSeconds(runLimit) + 10.0;
            if (wall > longest)
                row.fail("wall_s", "is " + row.found(5) + " s, longer than any run with a " + row.found(9) +
                                       " s limit takes (killed after " +
                                       RowChecker::formatNumber(killLimitSeconds(runLimit)) + " s; at most " +
                                       RowChecker::formatNumber(longest) + " s accepted)");
            // cpu_s is the solving thread's CPU time: within its wall time, up to clock granularity.
            if (cpu > longest || cpu > 1.1 * wall + 0.05)
                row.fail("cpu_s", "is " + row.found(6) + " s, more than the solving thread can use in its " +
                                      row.found(5) + " s of wall time (at most 1.1 x wall_s + 0.05 s)");
            if ((solved == 1) != (status == RunStatus::Exact))
                row.fail("solved", "is " + std::to_string(solved) + " but status is '" + statusText +
                                       "' (solved is 1 exactly for 'exact')");
            if (status == RunStatus::Exact && wall > runLimit)
                row.fail("wall_s", "is " + row.found(5) + " s, over the " + row.found(9) +
                                       " s limit, for an exact run (a late solution is a timeout)");
            if (status == RunStatus::Censored && wall != runLimit)
                row.fail("wall_s", "is " + row.found(5) + " s for a censored run (must equal timeout_s " +
                                       row.found(9) + ")");
            if (!runTimeout)
                runTimeout = runLimit;
            else if (runLimit != *runTimeout)
                row.fail("timeout_s", "is " + row.found(9) + " but earlier runs have " +
                                          RowChecker::formatNumber(*runTimeout) + " (a database holds one timeout)");
            // meta keeps std::to_string's 6 decimals.
            if (timeout && std::abs(runLimit - *timeout) > 1e-6)
                row.fail("timeout_s", "is " + row.found(9) + " but meta timeout_s is " +
                                          RowChecker::formatNumber(*timeout));
        }
        if (rc != SQLITE_DONE)
            throw Error(where + ": cannot read table 'runs': " + sqlite3_errmsg(db_));
    }

    std::size_t LabelDatabase::mergeFrom(const std::string &otherPath)
    {
        if (!insertRun_)
            throw Error("label database '" + path_ + "' is open read-only");
        {
            // Validates the other file (exists, label database, schema version) before attaching.
            LabelDatabase other(otherPath, Mode::ReadOnly);
            // validate() has checked both values parse.
            const auto ours = meta("timeout_s"), theirs = other.meta("timeout_s");
            if (ours && theirs &&
                std::abs(*parseFiniteNumber(*ours) - *parseFiniteNumber(*theirs)) > 1e-9)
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
                rollbackQuietly();
                throw;
            }
        }
        catch (...)
        {
            sqlite3_exec(db_, "DETACH DATABASE other", nullptr, nullptr, nullptr); // keep the first error
            throw;
        }
        exec("DETACH DATABASE other");
        return added;
    }
} // namespace ompl_portfolio
