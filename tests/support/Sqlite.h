// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <tuple>
#include <vector>

struct sqlite3;

namespace ompl_portfolio::test
{
    /// A raw SQLite connection, so tests can inspect or tamper with a database behind the
    /// library's back. Every failure throws std::runtime_error.
    class SqliteConnection
    {
    public:
        SqliteConnection(const std::string &path, bool readOnly);
        ~SqliteConnection();
        SqliteConnection(const SqliteConnection &) = delete;
        SqliteConnection &operator=(const SqliteConnection &) = delete;

        void exec(const std::string &sql);
        /// The first column of the first row as an integer.
        std::int64_t integer(const std::string &sql);
        /// Every row, every column as text (NULL as "").
        std::vector<std::vector<std::string>> rows(const std::string &sql);

    private:
        sqlite3 *db_{nullptr};
    };

    /// (problem id, planner, run index): the primary key of a run.
    using RunKey = std::tuple<std::string, std::string, int>;

    /// What identifies a measurement: status, seed, wall time and validity checks as text.
    using RunValues = std::vector<std::string>;

    /// Every run of a label database by key (opened read-only).
    std::map<RunKey, RunValues> readRuns(const std::string &path);

    /// The number of runs, or nothing while the database or its tables do not exist yet or
    /// are locked (for polling a database another process is writing).
    std::optional<std::int64_t> tryCountRuns(const std::string &path);
} // namespace ompl_portfolio::test
