// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include "ompl_portfolio/core/Error.h"

#include <sqlite3.h>

#include <cstdint>
#include <string>

namespace ompl_portfolio
{
    /// A prepared SQLite statement that finalizes itself; errors name the database file.
    class SqliteStatement
    {
    public:
        SqliteStatement(sqlite3 *db, const std::string &sql, const std::string &path) : db_(db), path_(path)
        {
            if (sqlite3_prepare_v2(db, sql.c_str(), -1, &stmt_, nullptr) != SQLITE_OK)
                throw Error(path + ": SQL error: " + sqlite3_errmsg(db));
        }
        ~SqliteStatement() { sqlite3_finalize(stmt_); }
        SqliteStatement(const SqliteStatement &) = delete;
        SqliteStatement &operator=(const SqliteStatement &) = delete;

        /// True while there is a row.
        bool step()
        {
            const int rc = sqlite3_step(stmt_);
            if (rc == SQLITE_ROW)
                return true;
            if (rc == SQLITE_DONE)
                return false;
            throw Error(path_ + ": SQL error: " + sqlite3_errmsg(db_));
        }
        /// Make the statement ready to run again with new bindings.
        void reset()
        {
            sqlite3_reset(stmt_);
            sqlite3_clear_bindings(stmt_);
        }
        void bind(int i, const std::string &v)
        {
            sqlite3_bind_text(stmt_, i, v.c_str(), static_cast<int>(v.size()), SQLITE_TRANSIENT);
        }
        void bind(int i, double v) { sqlite3_bind_double(stmt_, i, v); }
        void bind(int i, std::int64_t v) { sqlite3_bind_int64(stmt_, i, v); }
        std::string text(int i)
        {
            const unsigned char *t = sqlite3_column_text(stmt_, i);
            return t ? reinterpret_cast<const char *>(t) : "";
        }
        double real(int i) { return sqlite3_column_double(stmt_, i); }
        std::int64_t integer(int i) { return sqlite3_column_int64(stmt_, i); }
        bool isNull(int i) { return sqlite3_column_type(stmt_, i) == SQLITE_NULL; }

    private:
        sqlite3 *db_;
        std::string path_;
        sqlite3_stmt *stmt_{nullptr};
    };

    /// True if `table` of the database at `path` has `column` (ompl_benchmark_statistics adds a
    /// column per planner property, so what a database holds depends on the planners run).
    inline bool hasColumn(sqlite3 *db, const std::string &path, const std::string &table, const std::string &column)
    {
        SqliteStatement info(db, "PRAGMA table_info(" + table + ")", path);
        while (info.step())
            if (info.text(1) == column)
                return true;
        return false;
    }
} // namespace ompl_portfolio
