// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_portfolio/dataset/SelectionMetrics.h"

#include "ompl_portfolio/core/Error.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>

namespace ompl_portfolio
{
    namespace
    {
        /// Strict order with NaN after every number: a NaN score (a broken model) is never chosen
        /// over a number, and the order stays a strict weak ordering.
        bool lessNanLast(double a, double b)
        {
            return std::isnan(b) ? !std::isnan(a) : a < b;
        }

        bool sameScore(double a, double b)
        {
            return a == b || (std::isnan(a) && std::isnan(b));
        }

        std::vector<double> ranks(const std::vector<double> &v)
        {
            std::vector<std::size_t> order(v.size());
            std::iota(order.begin(), order.end(), 0);
            std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return lessNanLast(v[a], v[b]); });
            std::vector<double> r(v.size());
            for (std::size_t i = 0; i < order.size();)
            {
                std::size_t j = i;
                while (j + 1 < order.size() && sameScore(v[order[j + 1]], v[order[i]]))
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
            return static_cast<std::size_t>(std::min_element(v.begin(), v.end(), lessNanLast) - v.begin());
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
            q.oracleSeconds += times[i][best];
            hits += times[i][pick] == times[i][best] ? 1 : 0;
        }
        q.accuracy = scores.empty() ? 0.0 : static_cast<double>(hits) / static_cast<double>(scores.size());
        return q;
    }

    std::optional<double> gapClosed(double sbsSeconds, double oracleSeconds, double selectorSeconds)
    {
        if (!(sbsSeconds > oracleSeconds))
            return std::nullopt;
        return (sbsSeconds - selectorSeconds) / (sbsSeconds - oracleSeconds);
    }

    double par10Seconds(double meanSeconds, int solvedRuns, int runs, double timeoutSeconds)
    {
        if (runs <= 0 || solvedRuns < 0 || solvedRuns > runs || !(timeoutSeconds > 0))
            throw Error("par10: need 0 <= solved runs <= runs, runs > 0 and a positive timeout (got " +
                        std::to_string(solvedRuns) + " of " + std::to_string(runs) + " runs, timeout " +
                        std::to_string(timeoutSeconds) + " s)");
        const double unsolved = static_cast<double>(runs - solvedRuns) / static_cast<double>(runs);
        return meanSeconds + 9.0 * timeoutSeconds * unsolved;
    }

    std::size_t argminRandomTies(const std::vector<double> &v, SplitMix64 &rng)
    {
        if (v.empty())
            throw Error("argmin of an empty score vector");
        const std::size_t first = argmin(v);
        std::vector<std::size_t> tied;
        for (std::size_t i = first; i < v.size(); ++i)
            if (sameScore(v[i], v[first]))
                tied.push_back(i);
        if (tied.size() == 1)
            return first;
        return tied[static_cast<std::size_t>(rng.next() % tied.size())];
    }

    SelectionTotals selectionTotals(const std::vector<std::size_t> &picks,
                                    const std::vector<std::vector<double>> &times,
                                    const std::vector<std::vector<double>> &par10)
    {
        if (picks.size() != times.size() || picks.size() != par10.size())
            throw Error("selectionTotals: picks, times and PAR10 times cover different problems");
        SelectionTotals t;
        if (picks.empty())
            return t;
        std::size_t hits = 0;
        for (std::size_t i = 0; i < picks.size(); ++i)
        {
            if (picks[i] >= times[i].size() || times[i].size() != par10[i].size())
                throw Error("selectionTotals: problem " + std::to_string(i) + " has pick " +
                            std::to_string(picks[i]) + " for " + std::to_string(times[i].size()) +
                            " planners");
            const double best = times[i][argmin(times[i])];
            const double chosen = times[i][picks[i]];
            t.totalSeconds += chosen;
            t.oracleSeconds += best;
            t.par10Seconds += par10[i][picks[i]];
            t.mcpSeconds += chosen - best;
            hits += chosen == best ? 1 : 0;
        }
        const double n = static_cast<double>(picks.size());
        t.par10Seconds /= n;
        t.mcpSeconds /= n;
        t.accuracy = static_cast<double>(hits) / n;
        return t;
    }
} // namespace ompl_portfolio
