// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_portfolio/dataset/Bootstrap.h"

#include "ompl_portfolio/core/Error.h"
#include "ompl_portfolio/core/Hash.h"
#include "ompl_portfolio/core/SplitMix64.h"

#include <algorithm>
#include <string>

namespace ompl_portfolio
{
    std::vector<std::vector<std::size_t>> bootstrapResamples(std::size_t n, std::size_t count,
                                                             std::uint64_t seed)
    {
        std::vector<std::vector<std::size_t>> resamples(count);
        if (n == 0)
            return resamples;
        SplitMix64 rng(mix64(seed));
        for (auto &resample : resamples)
        {
            resample.resize(n);
            for (std::size_t &i : resample)
                i = static_cast<std::size_t>(rng.next() % n);
        }
        return resamples;
    }

    double quantile(std::vector<double> values, double q)
    {
        if (!(q >= 0.0 && q <= 1.0))
            throw Error("quantile: q must lie in [0, 1], got " + std::to_string(q));
        values.erase(std::remove_if(values.begin(), values.end(), [](double v) { return std::isnan(v); }),
                     values.end());
        if (values.empty())
            return std::numeric_limits<double>::quiet_NaN();
        std::sort(values.begin(), values.end());
        const double position = q * static_cast<double>(values.size() - 1);
        const auto below = static_cast<std::size_t>(std::floor(position));
        const std::size_t above = std::min(below + 1, values.size() - 1);
        const double fraction = position - static_cast<double>(below);
        return values[below] + fraction * (values[above] - values[below]);
    }

    Interval percentileInterval(const std::vector<double> &values, double confidence)
    {
        if (!(confidence > 0.0 && confidence < 1.0))
            throw Error("percentile interval: confidence must lie in (0, 1), got " +
                        std::to_string(confidence));
        return Interval{quantile(values, 0.5 * (1.0 - confidence)),
                        quantile(values, 0.5 * (1.0 + confidence))};
    }
} // namespace ompl_portfolio
