// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <cstddef>
#include <vector>

namespace ompl_portfolio
{
    /// Spearman rank correlation (average ranks for ties); 0 if either side is constant.
    double spearman(const std::vector<double> &a, const std::vector<double> &b);

    /// How well per-problem scores ("lower is faster") pick planners, against true mean times.
    struct SelectionQuality
    {
        double selectedSeconds{0.0}; ///< sum of the true time of each problem's pick
        double bestSeconds{0.0};     ///< sum of each problem's best time (the oracle)
        double accuracy{0.0};        ///< fraction of problems whose pick is the fastest
    };

    /// `scores[i][p]` and `times[i][p]`: problem i, planner p.
    SelectionQuality selectionQuality(const std::vector<std::vector<double>> &scores,
                                      const std::vector<std::vector<double>> &times);
} // namespace ompl_portfolio
