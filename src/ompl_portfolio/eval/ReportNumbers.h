// SPDX-License-Identifier: BSD-3-Clause
#pragma once

// Numbers as the evaluation's reports print them; internal to eval/.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace ompl_portfolio::report
{
    /// The median (mean of the two middle values for an even count); 0 for no values.
    inline double median(std::vector<double> values)
    {
        if (values.empty())
            return 0.0;
        std::sort(values.begin(), values.end());
        const std::size_t mid = values.size() / 2;
        return values.size() % 2 == 1 ? values[mid] : 0.5 * (values[mid - 1] + values[mid]);
    }

    /// `v` with `digits` decimals, "n/a" if not finite, never "-0.000".
    inline std::string fixed(double v, int digits)
    {
        if (!std::isfinite(v))
            return "n/a";
        if (std::fabs(v) < 0.5 * std::pow(10.0, -digits))
            v = 0.0;
        char buffer[64];
        std::snprintf(buffer, sizeof buffer, "%.*f", digits, v);
        return buffer;
    }
} // namespace ompl_portfolio::report
