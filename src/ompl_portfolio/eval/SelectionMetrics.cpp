// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_portfolio/eval/SelectionMetrics.h"

#include "ompl_portfolio/core/Error.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace ompl_portfolio
{
    namespace
    {
        std::vector<double> ranks(const std::vector<double> &v)
        {
            std::vector<std::size_t> order(v.size());
            std::iota(order.begin(), order.end(), 0);
            std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return v[a] < v[b]; });
            std::vector<double> r(v.size());
            for (std::size_t i = 0; i < order.size();)
            {
                std::size_t j = i;
                while (j + 1 < order.size() && v[order[j + 1]] == v[order[i]])
                    ++j;
                const double average = 0.5 * static_cast<double>(i + j);
                for (std::size_t k = i; k <= j; ++k)
                    r[order[k]] = average;
                i = j + 1;
            }
            return r;
        }

        std::size_t argmin(const std::vector<double> &v)
        {
            return static_cast<std::size_t>(std::min_element(v.begin(), v.end()) - v.begin());
        }
    } // namespace

    double spearman(const std::vector<double> &a, const std::vector<double> &b)
    {
        if (a.size() != b.size())
            throw Error("spearman: sequences of different lengths");
        if (a.size() < 2)
            return 0.0;
        const std::vector<double> ra = ranks(a), rb = ranks(b);
        const double n = static_cast<double>(a.size());
        const double ma = std::accumulate(ra.begin(), ra.end(), 0.0) / n;
        const double mb = std::accumulate(rb.begin(), rb.end(), 0.0) / n;
        double sab = 0.0, saa = 0.0, sbb = 0.0;
        for (std::size_t i = 0; i < ra.size(); ++i)
        {
            sab += (ra[i] - ma) * (rb[i] - mb);
            saa += (ra[i] - ma) * (ra[i] - ma);
            sbb += (rb[i] - mb) * (rb[i] - mb);
        }
        return saa > 0 && sbb > 0 ? sab / std::sqrt(saa * sbb) : 0.0;
    }

    SelectionQuality selectionQuality(const std::vector<std::vector<double>> &scores,
                                      const std::vector<std::vector<double>> &times)
    {
        if (scores.size() != times.size())
            throw Error("selectionQuality: scores and times cover different problems");
        SelectionQuality q;
        std::size_t hits = 0;
        for (std::size_t i = 0; i < scores.size(); ++i)
        {
            const std::size_t pick = argmin(scores[i]), best = argmin(times[i]);
            q.selectedSeconds += times[i][pick];
            q.bestSeconds += times[i][best];
            hits += times[i][pick] == times[i][best] ? 1 : 0;
        }
        q.accuracy = scores.empty() ? 0.0 : static_cast<double>(hits) / static_cast<double>(scores.size());
        return q;
    }
} // namespace ompl_portfolio
