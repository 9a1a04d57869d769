// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include "ompl_portfolio/core/SplitMix64.h"

#include <cstddef>
#include <optional>
#include <vector>

namespace ompl_portfolio
{
    /// Spearman rank correlation (average ranks for ties); 0 if either side is constant.
    double spearman(const std::vector<double> &a, const std::vector<double> &b);

    /// How well per-problem scores ("lower is faster") pick planners, against true mean times.
    struct SelectionQuality
    {
        double selectedSeconds{0.0}; ///< sum of the true time of each problem's pick
        double oracleSeconds{0.0};     ///< sum of each problem's best time (the oracle)
        double accuracy{0.0};        ///< fraction of problems whose pick is the fastest
    };

    /// `scores[i][p]` and `times[i][p]`: problem i, planner p.
    SelectionQuality selectionQuality(const std::vector<std::vector<double>> &scores,
                                      const std::vector<std::vector<double>> &times);

    /// Gap closed = (sbs - selector) / (sbs - oracle), computed directly (1 = the oracle, 0 = no
    /// better than always using the single best solver, negative = worse). Totals in seconds over
    /// the same problems. std::nullopt when sbs <= oracle: the SBS is already perfect, there is no gap.
    std::optional<double> gapClosed(double sbsSeconds, double oracleSeconds, double selectorSeconds);

    /// Expected PAR10 time of one planner on one problem from its labels: the mean over runs of
    /// the run time, each unsolved run counted as 10 x the timeout. `meanSeconds` already counts an
    /// unsolved run as 1 x the timeout, so this is meanSeconds + 9 x timeout x unsolved / runs.
    /// Throws Error unless 0 <= solvedRuns <= runs, runs > 0 and timeoutSeconds > 0.
    double par10Seconds(double meanSeconds, int solvedRuns, int runs, double timeoutSeconds);

    /// Index of the lowest value; ties broken uniformly at random with `rng` (drawn from only when
    /// there is a tie, so untied choices never consume the stream). Throws Error if `v` is empty.
    std::size_t argminRandomTies(const std::vector<double> &v, SplitMix64 &rng);

    /// What a fixed choice of planners costs over a set of problems. `picks[i]` is problem i's
    /// planner; `times[i][p]` mean seconds and `par10[i][p]` PAR10 seconds of planner p.
    struct SelectionTotals
    {
        double totalSeconds{0.0}; ///< sum of the picks' mean times
        double oracleSeconds{0.0};   ///< sum of each problem's best mean time
        double par10Seconds{0.0}; ///< mean over problems of the picks' PAR10 times
        double mcpSeconds{0.0};   ///< misclassification penalty: mean of (pick's time - best time)
        double accuracy{0.0};     ///< fraction of problems whose pick has the best time (ties count)
    };
    /// Throws Error if the sizes disagree or a pick is out of range. All zero for no problems.
    SelectionTotals selectionTotals(const std::vector<std::size_t> &picks,
                                    const std::vector<std::vector<double>> &times,
                                    const std::vector<std::vector<double>> &par10);
} // namespace ompl_portfolio
