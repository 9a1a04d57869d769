// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

namespace ompl_portfolio
{
    /// A confidence interval; both ends NaN when it could not be computed.
    struct Interval
    {
        double low{std::numeric_limits<double>::quiet_NaN()};
        double high{std::numeric_limits<double>::quiet_NaN()};
    };

    /// Seeded bootstrap resamples over `n` problems: `count` index lists, each `n` indices drawn
    /// uniformly with replacement (SplitMix64, so the same seed gives the same resamples on every
    /// platform). Statistics of several methods computed on the same resamples are paired.
    /// Empty lists for n = 0.
    std::vector<std::vector<std::size_t>> bootstrapResamples(std::size_t n, std::size_t count,
                                                             std::uint64_t seed);

    /// The q-quantile (q in [0, 1]) of `values` by linear interpolation between order statistics
    /// at position q x (n - 1) (Hyndman-Fan type 7). NaN values are ignored; NaN if none is left.
    double quantile(std::vector<double> values, double q);

    /// Percentile interval: the (1 - confidence) / 2 and (1 + confidence) / 2 quantiles of the
    /// bootstrap replicates `values` (e.g. confidence 0.95 gives the 2.5% and 97.5% quantiles).
    Interval percentileInterval(const std::vector<double> &values, double confidence = 0.95);
} // namespace ompl_portfolio
