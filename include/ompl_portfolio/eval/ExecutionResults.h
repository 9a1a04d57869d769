// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include "ompl_portfolio/dataset/RuntimeDataset.h"

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace ompl_portfolio
{
    /// One planner's real runs over the problems of a benchmark. Per problem the mean over its
    /// runs is taken, then summed over problems, so a total is comparable with the label
    /// database's expected times (Table I's totals) on the same problems.
    struct ExecutionMethod
    {
        /// The planner's name in the benchmark, without OMPL's "geometric_" prefix.
        std::string method;
        std::size_t runs{0};
        std::size_t solvedRuns{0};
        /// Sum over problems of the mean wall time of solve() per run ("time"), unsolved runs
        /// counted as the limit (as the labels count them).
        double wallSeconds{0.0};
        /// The same with every run's wall time as measured: above wallSeconds when a planner
        /// overruns the limit (LazyRRT does), and the time that cpuSeconds compares with.
        double measuredWallSeconds{0.0};
        /// Sum over problems of the mean process CPU time per run ("cpu time"), every run as
        /// measured: an unsolved run costs a race of N children up to N x the limit, not the limit.
        double cpuSeconds{0.0};
        /// Mean over runs of the wall time, unsolved runs counted as 10 x the limit.
        double par10Seconds{0.0};
        /// Sum over the same problems of the label database's mean time of this planner
        /// (compareWithLabels; unset for methods that were not labelled, e.g. Portfolio, Race).
        std::optional<double> labelledSeconds;

        double solvedFraction() const { return runs ? static_cast<double>(solvedRuns) / runs : 0.0; }
    };

    /// A benchmark's runs, read back for the evaluation report.
    struct ExecutionResults
    {
        std::string directory; ///< the benchmark's output directory
        std::string database;  ///< directory/benchmark.db
        std::string command;   ///< from directory/command.txt; empty if that file is missing
        double timeLimitSeconds{0.0};
        std::size_t runsPerProblem{0};
        /// The experiments' problem ids (their names where they have none), in database order.
        std::vector<std::string> problems;
        /// In the database's planner order.
        std::vector<ExecutionMethod> methods;
        /// Set by compareWithLabels: benchmark problems in the label data and in its held-out split.
        std::optional<std::size_t> labelledProblems, heldOutProblems;
        /// Caveats (a limit that differs from the labels', problems outside the held-out split).
        std::vector<std::string> notes;
    };

    /// Read `directory`/benchmark.db (ompl_benchmark_statistics format, as written by
    /// `ompl_portfolio benchmark`). Throws Error naming the file if it is missing or not a
    /// benchmark database, has no runs, runs without "cpu time", a planner not in `expected`
    /// (unless `expected` is empty; a PortfolioPlanner instance under any name, known by its runs'
    /// "chosen planner", is always accepted), experiments with different time limits, or a planner with a
    /// different number of runs on some problem (an interrupted or mixed benchmark).
    ExecutionResults readExecutionResults(const std::string &directory,
                                          const std::vector<std::string> &expected = {});

    /// Fill labelledProblems, heldOutProblems and each labelled planner's labelledSeconds from
    /// `dataset` (labelledSeconds only if every benchmark problem is labelled), and note a time
    /// limit other than the labels' timeout and problems outside `heldOut` (dataset indices).
    void compareWithLabels(ExecutionResults &results, const RuntimeDataset &dataset,
                           const std::vector<std::size_t> &heldOut);

    /// The report's "Real execution" section (Markdown, from its "## " heading on): the command,
    /// limits, one row per method and how each number is computed.
    std::string executionMarkdown(const ExecutionResults &results);
} // namespace ompl_portfolio
