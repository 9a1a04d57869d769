// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include "ompl_portfolio/dataset/LabelDatabase.h"
#include "ompl_portfolio/planning/PlannerRegistry.h"
#include "ompl_portfolio/problems/ProblemFile.h"

#include <string>
#include <vector>

namespace ompl_portfolio
{
    enum class ProgressStyle
    {
        Automatic, ///< a bar on a terminal, periodic lines otherwise
        Bar,
        Lines,
        None
    };

    /// How to label. The defaults are the paper's: four RRT variants, 40 runs, 3 s.
    struct LabelOptions
    {
        std::vector<std::string> planners = defaultPortfolio();
        int runs{40};
        double timeoutSeconds{3.0};
        int jobs{0}; ///< 0: number of cores
        /// --shard I/N: only problems whose id hashes to share I (1-based) of N.
        int shardIndex{1};
        int shardCount{1};
        /// Budget rule: after this many consecutive timeouts of a planner on a problem, its
        /// remaining runs are recorded as censored timeouts without running. 0 disables.
        int censorAfter{3};
        ProgressStyle progress{ProgressStyle::Automatic};
        /// Seconds between commits (a kill loses at most this much work, never consistency).
        double commitInterval{0.5};
    };

    /// What a labelling call did.
    struct LabelReport
    {
        std::size_t problems{0};    ///< problems in this shard
        std::size_t alreadyDone{0}; ///< runs found in the database
        std::size_t executed{0};    ///< runs executed now
        std::size_t censored{0};    ///< runs recorded as censored now
        std::size_t killed{0};      ///< runs killed for overrunning the limit
        double elapsedSeconds{0.0};
        double solveSeconds{0.0}; ///< sum of wall times of the executed solve() calls
        int jobs{0};
        bool interrupted{false}; ///< stopped by SIGINT/SIGTERM; everything recorded is kept
    };

    /// True if the problem with this id belongs to share `index` (1-based) of `count`.
    bool inShard(const std::string &problemId, int index, int count);

    /// Check options, throwing Error on a bad value (unknown planner, runs < 1, timeout <= 0,
    /// shard outside 1..N, ...).
    void validate(const LabelOptions &options);

    /// Run every (problem, planner, run) of the shard that the database does not hold yet, in
    /// parallel worker processes, and store each result. Safe to kill at any moment: starting
    /// again with the same arguments continues where it stopped, without duplicates or gaps.
    LabelReport labelProblems(const std::vector<ProblemRecord> &problems, const std::string &databasePath,
                              const LabelOptions &options);

    /// Seed of one run: a hash of (problem id, planner, run index), never 0.
    std::uint32_t runSeed(const std::string &problemId, const std::string &planner, int runIndex);

    /// Execute one run in this process (what a worker does): seed OMPL, build the problem,
    /// solve with the limit, measure solve() only.
    RunRecord executeRun(const Problem &problem, const std::string &planner, int runIndex,
                         double timeoutSeconds);
} // namespace ompl_portfolio
