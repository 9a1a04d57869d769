// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include "ompl_portfolio/dataset/LabelDatabase.h"

#include <map>
#include <string>
#include <vector>

namespace ompl_portfolio
{
    /// What a label database holds and how much a per-problem planner choice could gain on it.
    /// A problem's time for a planner is its mean over runs with unsolved runs counted as the
    /// timeout. SBS and oracle totals are over the solved problems (at least one exact solution
    /// by some planner); unsolved problems are counted apart, as in algorithm-selection practice.
    /// Field `generator.scene` of a problem line (the arm family's "bookshelf_tall", ...), "" when
    /// the line has none (nav2d, rigid bodies, hand-written problems).
    std::string sceneFamilyOfLine(const std::string &problemLine);

    /// Winners and totals of the problems of one scene family (field `generator.scene` of their
    /// problem lines, e.g. the arm family's "bookshelf_tall"), counted as DatasetSummary counts.
    struct SceneFamilySummary
    {
        std::size_t comparedProblems{0};
        std::size_t unsolvedProblems{0};
        std::map<std::string, std::size_t> winners;
        std::map<std::string, double> totalSeconds; ///< per planner, over the solved problems
        double oracleTotalSeconds{0.0};
        /// Planner with the lowest total, and its total over the oracle's ("" / 0 if none solved).
        std::string sbs() const;
        double sbsOracleRatio() const;
    };

    struct DatasetSummary
    {
        std::size_t problems{0};
        std::size_t labelledProblems{0};
        std::size_t runs{0};
        std::vector<std::string> planners;
        int minRunsPerProblemPlanner{0};
        std::map<std::string, std::size_t> winners; ///< planner -> problems where it is fastest
        std::size_t comparedProblems{0};            ///< problems with runs of every planner
        std::size_t unsolvedProblems{0};            ///< of those, the ones no run solved
        std::string sbs;                            ///< lowest total mean time
        double sbsTotalSeconds{0.0};
        double oracleTotalSeconds{0.0};
        std::map<std::string, double> totalSeconds;      ///< per planner, over the solved problems
        std::map<std::string, double> solvedRunFraction; ///< per planner, over all its runs
        double timeoutSeconds{0.0};
        /// Per scene family, for problem lines that name one (empty otherwise).
        std::map<std::string, SceneFamilySummary> sceneFamilies;
    };

    /// Summarise a database. Only problems with runs of every planner that appears in the
    /// database take part in winners/SBS/oracle (a half-labelled problem would bias them).
    DatasetSummary summarize(const LabelDatabase &db);

    /// The summary as one JSON object (the `info --json` contract, docs/formats.md).
    std::string toJson(const DatasetSummary &summary);
} // namespace ompl_portfolio
