// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include "ompl_portfolio/dataset/LabelDatabase.h"
#include "ompl_portfolio/label/RuntimeLabeller.h"
#include "ompl_portfolio/problems/ProblemFile.h"

#include <cstddef>
#include <string>
#include <vector>

namespace ompl_portfolio
{
    /// One (problem, planner, run index) that a labelling command should have stored.
    struct RunKey
    {
        std::string problemId;
        std::string planner;
        int runIndex{0};
    };

    /// Whether a label database holds exactly what `label` with the same problems and options
    /// stores when it finishes: every run of the shard, nothing else. A cluster task that was
    /// killed, a half-copied file or a database of another shard or budget is not complete.
    struct ShardCompleteness
    {
        int shardIndex{1};
        int shardCount{1};
        std::size_t problems{0};       ///< problems of the shard in the problem file
        std::size_t storedProblems{0}; ///< of those, stored in the database
        std::size_t expectedRuns{0};   ///< problems x planners x runs
        std::size_t presentRuns{0};    ///< of those, stored in the database
        /// Runs not stored yet, in problem-file, planner and run order.
        std::vector<RunKey> missing;
        /// Everything that makes the database unlike the command's result, one line each: a
        /// different timeout or budget rule, a problem outside the shard or with another
        /// definition, a run of an unlisted planner or index, a run with a foreign seed.
        std::vector<std::string> mismatches;

        bool complete() const { return missing.empty() && mismatches.empty(); }
        /// One line: "shard 2/4 complete: 12 problems, 96 runs" or what is missing and wrong.
        std::string summary() const;
        /// One JSON object (keys in a fixed order) for scripts.
        std::string toJson() const;
    };

    /// Compare a label database with what `labelProblems(problems, path, options)` stores when it
    /// runs to the end: the problems of the shard, and for each the run indices 0..runs-1 of every
    /// planner with the run's seed, the timeout and the budget rule. Reads only; problem lines are
    /// compared byte for byte.
    ShardCompleteness checkShardCompleteness(const std::vector<ProblemRecord> &problems,
                                             const LabelDatabase &db, const LabelOptions &options);
} // namespace ompl_portfolio
