// SPDX-License-Identifier: BSD-3-Clause
#include "support/Sqlite.h"

#include "support/TempDirectory.h"

#include <sqlite3.h>

#include <stdexcept>

namespace ompl_portfolio::test
{
    SqliteConnection::SqliteConnection(const std::string &path, bool readOnly)
    {
        const int flags = readOnly ? SQLITE_OPEN_READONLY : SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE;
        if (sqlite3_open_v2(path.c_str(), &db_, flags, nullptr) != SQLITE_OK)
        {
            const std::string reason = db_ ? sqlite3_errmsg(db_) : "out of memory";
            sqlite3_close(db_);
            throw std::runtime_error("cannot open '" + path + "': " + reason);
        }
        // Another process may be writing; wait for its locks instead of failing.
        sqlite3_busy_timeout(db_, 5000);
    }

    SqliteConnection::~SqliteConnection()
    {
        sqlite3_close(db_);
    }

    void SqliteConnection::exec(const std::string &sql)
    {
        char *message = nullptr;
        if (sqlite3_exec(db_, sql.c_str(), nullptr, nullptr, &message) != SQLITE_OK)
        {
            const std::string reason = message ? message : sqlite3_errmsg(db_);
            sqlite3_free(message);
            throw std::runtime_error("SQL failed (" + sql + "): " + reason);
        }
    }

    std::vector<std::vector<std::string>> SqliteConnection::rows(const std::string &sql)
    {
        sqlite3_stmt *statement = nullptr;
        if (sqlite3_prepare_v2(db_, sql.c_str(), -1, &statement, nullptr) != SQLITE_OK)
            throw std::runtime_error("SQL failed (" + sql + "): " + sqlite3_errmsg(db_));
        std::vector<std::vector<std::string>> result;
        int rc;
        while ((rc = sqlite3_step(statement)) == SQLITE_ROW)
        {
            std::vector<std::string> row;
            for (int i = 0; i < sqlite3_column_count(statement); ++i)
            {
                const unsigned char *text = sqlite3_column_text(statement, i);
                row.emplace_back(text ? reinterpret_cast<const char *>(text) : "");
            }
            result.push_back(std::move(row));
        }
        sqlite3_finalize(statement);
        if (rc != SQLITE_DONE)
            throw std::runtime_error("SQL failed (" + sql + "): " + sqlite3_errmsg(db_));
        return result;
    }

    std::int64_t SqliteConnection::integer(const std::string &sql)
    {
        const auto result = rows(sql);
        if (result.empty() || result.front().empty())
            throw std::runtime_error("SQL returned no value (" + sql + ")");
        return std::stoll(result.front().front());
    }

    std::map<RunKey, RunValues> readRuns(const std::string &path)
    {
        SqliteConnection db(path, true);
        std::map<RunKey, RunValues> runs;
        // printf('%!.17g') keeps every bit of the doubles, so equal text means equal values.
        for (auto &row :
             db.rows("SELECT problem_id, planner, run_index, status, seed, printf('%!.17g', wall_s), "
                     "validity_checks FROM runs"))
            runs[RunKey{row[0], row[1], std::stoi(row[2])}] = RunValues{row[3], row[4], row[5], row[6]};
        return runs;
    }

    std::optional<std::int64_t> tryCountRuns(const std::string &path)
    {
        if (!fileExists(path))
            return std::nullopt;
        try
        {
            SqliteConnection db(path, true);
            return db.integer("SELECT count(*) FROM runs");
        }
        catch (const std::runtime_error &)
        {
            return std::nullopt;
        }
    }
} // namespace ompl_portfolio::test
