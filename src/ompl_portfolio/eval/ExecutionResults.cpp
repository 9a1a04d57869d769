// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_portfolio/eval/ExecutionResults.h"

#include "ExecutionJson.h"
#include "ompl_portfolio/benchmark/BenchmarkRunner.h"
#include "ompl_portfolio/core/Error.h"
#include "ompl_portfolio/core/Strings.h"

#include "../dataset/SqliteStatement.h"
#include "ReportNumbers.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <set>
#include <sstream>
#include <unordered_map>

namespace ompl_portfolio
{
    using report::fixed;
    namespace
    {
        namespace fs = std::filesystem;

        /// ompl::tools::Benchmark names geometric planners "geometric_<name>".
        constexpr const char *kGeometricPrefix = "geometric_";

        std::string firstLineOf(const std::string &path)
        {
            std::ifstream in(path);
            std::string line;
            std::getline(in, line);
            return line;
        }

        /// Runs of one planner on one problem, accumulated.
        struct Cell
        {
            std::size_t runs{0}, solved{0};
            double wall{0.0}, measuredWall{0.0}, cpu{0.0}, par10{0.0};
        };
    } // namespace

    ExecutionResults readExecutionResults(const std::string &directory,
                                          const std::vector<std::string> &expected)
    {
        ExecutionResults results;
        results.directory = directory;
        results.database = (fs::path(directory) / kBenchmarkDatabaseFile).string();
        const std::string &path = results.database;
        if (!fs::is_regular_file(path))
            throw Error(path +
                        ": no benchmark database (write one with `ompl_portfolio benchmark CONFIG --out " +
                        directory + "`)");
        const std::string commandFile = (fs::path(directory) / kBenchmarkCommandFile).string();
        if (fs::is_regular_file(commandFile))
            results.command = firstLineOf(commandFile);

        sqlite3 *raw = nullptr;
        if (sqlite3_open_v2(path.c_str(), &raw, SQLITE_OPEN_READONLY, nullptr) != SQLITE_OK)
        {
            sqlite3_close(raw);
            throw Error(path + ": cannot open the benchmark database");
        }
        std::unique_ptr<sqlite3, int (*)(sqlite3 *)> db(raw, sqlite3_close);
        for (const char *table : {"experiments", "plannerConfigs", "runs"})
        {
            SqliteStatement exists(
                db.get(), "SELECT count(*) FROM sqlite_master WHERE type = 'table' AND name = ?", path);
            exists.bind(1, std::string(table));
            if (!exists.step() || exists.integer(0) == 0)
                throw Error(path + ": not a benchmark database (no table '" + table + "')");
        }
        if (!hasColumn(db.get(), path, "runs", "cpu_time"))
            throw Error(path +
                        ": its runs have no CPU time (run property 'cpu time'): the benchmark was made "
                        "before the benchmark command recorded it; run it again");
        const bool problemIds = hasColumn(db.get(), path, "experiments", "problem_id");
        const bool portfolioColumn = hasColumn(db.get(), path, "runs", "chosen_planner");

        SqliteStatement runs(db.get(),
                             std::string("SELECT e.id, e.name, ") + (problemIds ? "e.problem_id" : "NULL") +
                                 ", e.timelimit, p.name, r.time, r.solved, r.cpu_time, " +
                                 (portfolioColumn ? "r.chosen_planner" : "NULL") +
                                 " FROM runs r"
                                 " JOIN plannerConfigs p ON r.plannerid = p.id"
                                 " JOIN experiments e ON r.experimentid = e.id ORDER BY e.id, p.id, r.id",
                             path);
        std::vector<std::int64_t> experimentIds;
        std::map<std::int64_t, std::map<std::string, Cell>> cells; // experiment -> method -> runs
        std::unordered_map<std::string, std::size_t> methodIndex;
        std::optional<double> limit;
        while (runs.step())
        {
            const std::int64_t experiment = runs.integer(0);
            if (experimentIds.empty() || experimentIds.back() != experiment)
            {
                experimentIds.push_back(experiment);
                const std::string id = runs.text(2);
                results.problems.push_back(id.empty() ? runs.text(1) : id);
                const double experimentLimit = runs.real(3);
                if (limit && *limit != experimentLimit)
                    throw Error(path + ": experiments have different time limits (" + fixed(*limit, 3) +
                                " s and " + fixed(experimentLimit, 3) + " s at '" + results.problems.back() +
                                "')");
                limit = experimentLimit;
            }
            std::string method = runs.text(4);
            if (method.rfind(kGeometricPrefix, 0) == 0)
                method.erase(0, std::string(kGeometricPrefix).size());
            // A PortfolioPlanner renamed in its .cfg (`portfolio.name = PortfolioSchedule`) is
            // still one: every run of it records the child it chose.
            const bool portfolioRun = !runs.isNull(8) && !runs.text(8).empty();
            if (!expected.empty() && !portfolioRun &&
                std::find(expected.begin(), expected.end(), method) == expected.end())
                throw Error(path + ": unexpected planner '" + method + "' (expected: " + joined(expected) +
                            ")");
            if (methodIndex.emplace(method, results.methods.size()).second)
            {
                results.methods.push_back(ExecutionMethod{});
                results.methods.back().method = method;
            }
            if (runs.isNull(7))
                throw Error(path + ": a run of " + method + " on '" + results.problems.back() +
                            "' has no CPU time");
            const double time = runs.real(5), cpu = runs.real(7);
            const bool solved = runs.integer(6) != 0;
            Cell &cell = cells[experiment][method];
            cell.runs += 1;
            cell.solved += solved ? 1 : 0;
            cell.wall += solved ? time : *limit;
            cell.measuredWall += time;
            cell.cpu += cpu;
            cell.par10 += solved ? time : 10.0 * *limit;
        }
        if (results.methods.empty())
            throw Error(path + ": has no runs");
        results.timeLimitSeconds = *limit;

        // Every method on every problem with the same number of runs: otherwise totals would
        // compare different problem sets (an interrupted run, or logs of different benchmarks).
        results.runsPerProblem = cells.begin()->second.begin()->second.runs;
        const std::string &firstMethod = cells.begin()->second.begin()->first;
        for (std::size_t e = 0; e < experimentIds.size(); ++e)
            for (ExecutionMethod &m : results.methods)
            {
                const auto &row = cells[experimentIds[e]];
                const auto it = row.find(m.method);
                const std::size_t n = it == row.end() ? 0 : it->second.runs;
                if (n != results.runsPerProblem)
                    throw Error(path + ": planner " + m.method + " has " + std::to_string(n) + " runs on '" +
                                results.problems[e] + "', " + firstMethod + " " +
                                std::to_string(results.runsPerProblem) + " on '" + results.problems.front() +
                                "' (an interrupted or mixed benchmark)");
                const Cell &cell = it->second;
                m.runs += cell.runs;
                m.solvedRuns += cell.solved;
                m.wallSeconds += cell.wall / static_cast<double>(cell.runs);
                m.measuredWallSeconds += cell.measuredWall / static_cast<double>(cell.runs);
                m.cpuSeconds += cell.cpu / static_cast<double>(cell.runs);
                m.par10Seconds += cell.par10;
            }
        for (ExecutionMethod &m : results.methods)
            m.par10Seconds /= static_cast<double>(m.runs);
        return results;
    }

    void compareWithLabels(ExecutionResults &results, const RuntimeDataset &dataset,
                           const std::vector<std::size_t> &heldOut)
    {
        std::unordered_map<std::string, std::size_t> byId;
        for (std::size_t i = 0; i < dataset.problems.size(); ++i)
            byId.emplace(dataset.problems[i].problem->id(), i);
        const std::set<std::size_t> heldOutSet(heldOut.begin(), heldOut.end());
        std::vector<std::size_t> labelled;
        std::size_t inHeldOut = 0;
        for (const std::string &id : results.problems)
        {
            const auto it = byId.find(id);
            if (it == byId.end())
                continue;
            labelled.push_back(it->second);
            inHeldOut += heldOutSet.count(it->second);
        }
        results.labelledProblems = labelled.size();
        results.heldOutProblems = inHeldOut;
        const std::size_t n = results.problems.size();
        if (labelled.size() < n)
            results.notes.push_back(std::to_string(n - labelled.size()) + " of the " + std::to_string(n) +
                                    " benchmark problems are not in the label data: no labelled totals");
        if (inHeldOut < n)
            results.notes.push_back(std::to_string(n - inHeldOut) + " of the " + std::to_string(n) +
                                    " benchmark problems are not held-out problems of this split: the "
                                    "models may have been trained on them");
        if (dataset.timeoutSeconds > 0 && std::fabs(results.timeLimitSeconds - dataset.timeoutSeconds) > 1e-9)
            results.notes.push_back("the benchmark's time limit (" + fixed(results.timeLimitSeconds, 3) +
                                    " s) differs from the labels' timeout (" +
                                    fixed(dataset.timeoutSeconds, 3) + " s)");
        if (labelled.size() < n)
            return;
        for (ExecutionMethod &m : results.methods)
        {
            const auto planner = std::find(dataset.planners.begin(), dataset.planners.end(), m.method);
            if (planner == dataset.planners.end())
                continue;
            const std::size_t p = static_cast<std::size_t>(planner - dataset.planners.begin());
            double total = 0.0;
            for (std::size_t i : labelled)
                total += dataset.problems[i].meanSeconds[p];
            m.labelledSeconds = total;
        }
    }

    nlohmann::ordered_json executionJson(const ExecutionResults &results)
    {
        nlohmann::ordered_json j = nlohmann::ordered_json::object();
        for (const ExecutionMethod &m : results.methods)
        {
            nlohmann::ordered_json row;
            row["wall_s"] = m.wallSeconds;
            row["wall_measured_s"] = m.measuredWallSeconds;
            row["cpu_s"] = m.cpuSeconds;
            row["solved_fraction"] = m.solvedFraction();
            row["par10"] = m.par10Seconds;
            row["runs"] = m.runs;
            row["solved_runs"] = m.solvedRuns;
            row["labelled_s"] = m.labelledSeconds ? nlohmann::ordered_json(*m.labelledSeconds) : nullptr;
            j[m.method] = row;
        }
        return j;
    }

    nlohmann::ordered_json executionSetupJson(const ExecutionResults &results)
    {
        auto optional = [](const std::optional<std::size_t> &v)
        { return v ? nlohmann::ordered_json(*v) : nlohmann::ordered_json(nullptr); };
        nlohmann::ordered_json j;
        j["directory"] = results.directory;
        j["database"] = results.database;
        j["command"] = results.command;
        j["time_limit_s"] = results.timeLimitSeconds;
        j["runs_per_problem"] = results.runsPerProblem;
        j["problems"] = results.problems.size();
        j["labelled_problems"] = optional(results.labelledProblems);
        j["held_out_problems"] = optional(results.heldOutProblems);
        j["definitions"] = {
            {"wall_s",
             "sum over problems of the mean wall time of solve() per run, unsolved runs counted as the "
             "limit"},
            {"wall_measured_s",
             "wall_s with every run's time as measured (above wall_s when a planner overruns "
             "the limit)"},
            {"cpu_s", "sum over problems of the mean process CPU time per run (all threads), as measured"},
            {"par10", "mean over runs of the wall time, unsolved runs counted as 10 x the limit"},
            {"labelled_s", "sum over the same problems of the label database's mean time of the planner"}};
        j["notes"] = results.notes;
        return j;
    }

    std::string executionMarkdown(const ExecutionResults &results)
    {
        std::ostringstream md;
        md << "## Real execution: the portfolio, its children and a parallel race\n\n";
        md << "Each method really solved each problem through `ompl_portfolio benchmark` "
              "(`ompl::tools::Benchmark`), from `"
           << results.database << "`, made with:\n\n```\n"
           << (results.command.empty()
                   ? "(not recorded: no " + std::string(kBenchmarkCommandFile) + " beside it)"
                   : results.command)
           << "\n```\n\n";
        md << "- " << results.problems.size() << " problems";
        if (results.heldOutProblems)
            md << " (" << *results.heldOutProblems << " of them held-out problems of this split)";
        md << ", " << results.runsPerProblem << " runs per method and problem, limit "
           << fixed(results.timeLimitSeconds, 2) << " s; only exact solutions count.\n\n";
        md << "| method | runs | solved | wall s | measured wall s | CPU s | CPU / measured wall | PAR10 s | "
              "labels s |\n";
        md << "|---|---:|---:|---:|---:|---:|---:|---:|---:|\n";
        for (const ExecutionMethod &m : results.methods)
            md << "| " << m.method << " | " << m.runs << " | " << fixed(100.0 * m.solvedFraction(), 1)
               << " % | " << fixed(m.wallSeconds, 3) << " | " << fixed(m.measuredWallSeconds, 3) << " | "
               << fixed(m.cpuSeconds, 3) << " | "
               << fixed(m.measuredWallSeconds > 0 ? m.cpuSeconds / m.measuredWallSeconds : NAN, 2) << " | "
               << fixed(m.par10Seconds, 4) << " | "
               << (m.labelledSeconds ? fixed(*m.labelledSeconds, 3) : "-") << " |\n";
        const auto lowest = [&](double ExecutionMethod::*field)
        {
            return std::min_element(results.methods.begin(), results.methods.end(),
                                    [&](const ExecutionMethod &a, const ExecutionMethod &b)
                                    { return a.*field < b.*field; })
                ->method;
        };
        md << "\nLowest wall time: " << lowest(&ExecutionMethod::wallSeconds)
           << "; lowest CPU time: " << lowest(&ExecutionMethod::cpuSeconds) << ".\n\n";
        md << "Wall s: sum over problems of the mean wall time of `solve()` per run (Benchmark's `time`; "
              "the portfolio's selection included), unsolved runs counted as the limit, as in the labels; "
              "measured wall s counts them as measured (above wall s for a planner that overruns the limit, "
              "as LazyRRT does). CPU s: the same sum of the process CPU time per run (all threads, so every "
              "child of a race "
              "counts), every run as measured: an unsolved race of N children costs up to N x the limit. "
              "It spans Benchmark's bookkeeping after `solve()` too (planner data, solution checks). "
              "PAR10: mean over runs of the wall time with unsolved runs as 10 x the limit. Labels s: the "
              "label database's mean times of the planner summed over the same problems (what Table I "
              "looks up).\n";
        if (!results.notes.empty())
        {
            md << "\nNotes on the execution runs:\n\n";
            for (const std::string &note : results.notes)
                md << "- " << note << "\n";
        }
        return md.str();
    }
} // namespace ompl_portfolio
