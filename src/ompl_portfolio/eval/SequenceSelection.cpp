// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_portfolio/eval/SequenceSelection.h"

#include "ompl_portfolio/core/Error.h"
#include "ompl_portfolio/core/Hash.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace ompl_portfolio
{
    namespace
    {
        constexpr double kInfinity = std::numeric_limits<double>::infinity();

        std::uint64_t checkedAdd(std::uint64_t a, std::uint64_t b, const char *what)
        {
            std::uint64_t sum = 0;
            if (__builtin_add_overflow(a, b, &sum))
                throw Error(std::string("sequence selection: more than 2^64 ") + what);
            return sum;
        }

        std::uint64_t checkedMultiply(std::uint64_t a, std::uint64_t b, const char *what)
        {
            std::uint64_t product = 0;
            if (__builtin_mul_overflow(a, b, &product))
                throw Error(std::string("sequence selection: more than 2^64 ") + what);
            return product;
        }

        void requirePositiveLength(std::size_t length)
        {
            if (length == 0)
                throw Error("sequence selection: the sequence length must be at least 1");
        }

        /// The r-th tied choice, r uniform in [0, count); no draw without a tie (as argminRandomTies).
        std::uint64_t tiedRank(std::uint64_t count, SplitMix64 &ties)
        {
            return count > 1 ? ties.next() % count : 0;
        }
    } // namespace

    std::optional<std::size_t> xSegment(double x)
    {
        // Comparisons with k / 10.0 (the double nearest to k/10) rather than floor(x / 0.1):
        // 0.3 / 0.1 is 2.9999999999999996, which would put x = 0.3 in segment 2.
        if (!(x >= 0.0 && x <= static_cast<double>(kXSegments) / 10.0))
            return std::nullopt;
        std::size_t segment = 0;
        while (segment + 1 < kXSegments && x >= static_cast<double>(segment + 1) / 10.0)
            ++segment;
        return segment;
    }

    std::size_t thetaQuadrant(double theta)
    {
        if (!std::isfinite(theta))
            throw Error("sequence selection: pose angle " + std::to_string(theta) + " is not finite");
        const double turn = 2.0 * M_PI;
        double normalised = std::fmod(theta, turn);
        if (normalised < 0.0)
            normalised += turn;
        if (normalised >= turn) // a tiny negative angle plus 2 pi rounds to 2 pi
            normalised = 0.0;
        return std::min(kThetaQuadrants - 1, static_cast<std::size_t>(normalised / (0.5 * M_PI)));
    }

    std::optional<std::size_t> poseCell(const PlanarPose &pose)
    {
        const std::size_t quadrant = thetaQuadrant(pose.theta);
        const std::optional<std::size_t> segment = xSegment(pose.x);
        if (!segment)
            return std::nullopt;
        return *segment * kThetaQuadrants + quadrant;
    }

    CellGraph::CellGraph(std::size_t cells, std::vector<CellMove> moves)
        : cells_(cells), moves_(std::move(moves)), outgoing_(cells)
    {
        for (std::size_t m = 0; m < moves_.size(); ++m)
        {
            if (moves_[m].startCell >= cells_ || moves_[m].goalCell >= cells_)
                throw Error("sequence selection: move " + std::to_string(m) + " goes from cell " +
                            std::to_string(moves_[m].startCell) + " to cell " +
                            std::to_string(moves_[m].goalCell) + ", but there are only " +
                            std::to_string(cells_) + " cells");
            outgoing_[moves_[m].startCell].push_back(m);
        }
    }

    std::vector<std::vector<std::uint64_t>> CellGraph::sequenceCounts(std::size_t length) const
    {
        requirePositiveLength(length);
        using Matrix = std::vector<std::vector<std::uint64_t>>;
        Matrix single(cells_, std::vector<std::uint64_t>(cells_, 0));
        for (const CellMove &move : moves_)
            ++single[move.startCell][move.goalCell];
        Matrix counts = single;
        for (std::size_t step = 1; step < length; ++step)
        {
            Matrix next(cells_, std::vector<std::uint64_t>(cells_, 0));
            for (std::size_t s = 0; s < cells_; ++s)
                for (std::size_t via = 0; via < cells_; ++via)
                    if (counts[s][via] != 0)
                        for (std::size_t g = 0; g < cells_; ++g)
                            next[s][g] = checkedAdd(
                                next[s][g], checkedMultiply(counts[s][via], single[via][g], "sequences"),
                                "sequences");
            counts = std::move(next);
        }
        return counts;
    }

    std::vector<bool> CellGraph::onSomeSequence(std::size_t length) const
    {
        requirePositiveLength(length);
        // reachedBy[j][c]: some walk of j moves ends in c; leads[j][c]: some walk of j moves starts in c.
        std::vector<std::vector<bool>> reachedBy(length, std::vector<bool>(cells_, false));
        std::vector<std::vector<bool>> leads(length, std::vector<bool>(cells_, false));
        reachedBy[0].assign(cells_, true);
        leads[0].assign(cells_, true);
        for (std::size_t j = 1; j < length; ++j)
            for (const CellMove &move : moves_)
            {
                if (reachedBy[j - 1][move.startCell])
                    reachedBy[j][move.goalCell] = true;
                if (leads[j - 1][move.goalCell])
                    leads[j][move.startCell] = true;
            }
        std::vector<bool> used(moves_.size(), false);
        for (std::size_t m = 0; m < moves_.size(); ++m)
            for (std::size_t before = 0; before < length && !used[m]; ++before)
                used[m] =
                    reachedBy[before][moves_[m].startCell] && leads[length - 1 - before][moves_[m].goalCell];
        return used;
    }

    void CellGraph::checkQuery(const std::vector<double> &costs, const InitialCondition &condition) const
    {
        if (costs.size() != moves_.size())
            throw Error("sequence selection: " + std::to_string(costs.size()) + " costs for " +
                        std::to_string(moves_.size()) + " moves");
        for (std::size_t m = 0; m < costs.size(); ++m)
            if (!std::isfinite(costs[m]))
                throw Error("sequence selection: the cost of move " + std::to_string(m) + " is not finite (" +
                            std::to_string(costs[m]) + ")");
        if (condition.startCell >= cells_ || condition.goalCell >= cells_)
            throw Error("sequence selection: initial condition (cell " + std::to_string(condition.startCell) +
                        " to cell " + std::to_string(condition.goalCell) +
                        ") names a cell >= " + std::to_string(cells_));
    }

    std::optional<CheapestSequence> CellGraph::cheapestSequence(const std::vector<double> &costs,
                                                                const InitialCondition &condition,
                                                                std::size_t length, SplitMix64 &ties) const
    {
        checkQuery(costs, condition);
        requirePositiveLength(length);
        // toGo[k][c]: cheapest cost of k moves from c to the goal cell; ways[k][c]: how many
        // sequences reach it. Summed from the end (cost of the first move + rest), the order the
        // triple enumeration uses too, so both compare bit-identical sums.
        std::vector<std::vector<double>> toGo(length + 1, std::vector<double>(cells_, kInfinity));
        std::vector<std::vector<std::uint64_t>> ways(length + 1, std::vector<std::uint64_t>(cells_, 0));
        toGo[0][condition.goalCell] = 0.0;
        ways[0][condition.goalCell] = 1;
        for (std::size_t k = 1; k <= length; ++k)
            for (std::size_t c = 0; c < cells_; ++c)
                for (std::size_t m : outgoing_[c])
                {
                    const std::size_t next = moves_[m].goalCell;
                    if (ways[k - 1][next] == 0)
                        continue;
                    const double cost = costs[m] + toGo[k - 1][next];
                    if (cost < toGo[k][c])
                    {
                        toGo[k][c] = cost;
                        ways[k][c] = ways[k - 1][next];
                    }
                    else if (cost == toGo[k][c])
                        ways[k][c] = checkedAdd(ways[k][c], ways[k - 1][next], "equally cheap sequences");
                }
        if (ways[length][condition.startCell] == 0)
            return std::nullopt;

        CheapestSequence best;
        best.cost = toGo[length][condition.startCell];
        best.cheapestCount = ways[length][condition.startCell];
        // Unrank the r-th cheapest sequence in lexicographic order: moves leaving a cell are in
        // ascending index order, each cheapest continuation covering ways[k-1][next] ranks.
        std::uint64_t rank = tiedRank(best.cheapestCount, ties);
        std::size_t cell = condition.startCell;
        for (std::size_t k = length; k >= 1; --k)
            for (std::size_t m : outgoing_[cell])
            {
                const std::size_t next = moves_[m].goalCell;
                if (ways[k - 1][next] == 0 || costs[m] + toGo[k - 1][next] != toGo[k][cell])
                    continue;
                if (rank < ways[k - 1][next])
                {
                    best.elements.push_back(m);
                    cell = next;
                    break;
                }
                rank -= ways[k - 1][next];
            }
        return best;
    }

    std::optional<CheapestSequence> CellGraph::cheapestTripleByEnumeration(const std::vector<double> &costs,
                                                                           const InitialCondition &condition,
                                                                           SplitMix64 &ties) const
    {
        checkQuery(costs, condition);
        // Visits every triple (a, b, c) with a leaving the start cell, b leaving a's goal cell, c
        // leaving b's goal cell and ending in the goal cell, in lexicographic order.
        const auto forEachTriple = [&](const auto &visit)
        {
            for (std::size_t a : outgoing_[condition.startCell])
                for (std::size_t b : outgoing_[moves_[a].goalCell])
                    for (std::size_t c : outgoing_[moves_[b].goalCell])
                        if (moves_[c].goalCell == condition.goalCell)
                            visit(a, b, c, costs[a] + (costs[b] + costs[c]));
        };
        CheapestSequence best;
        best.cost = kInfinity;
        forEachTriple(
            [&](std::size_t, std::size_t, std::size_t, double cost)
            {
                if (cost < best.cost)
                {
                    best.cost = cost;
                    best.cheapestCount = 1;
                }
                else if (cost == best.cost)
                    best.cheapestCount = checkedAdd(best.cheapestCount, 1, "equally cheap sequences");
            });
        if (best.cheapestCount == 0)
            return std::nullopt;
        std::uint64_t rank = tiedRank(best.cheapestCount, ties);
        forEachTriple(
            [&](std::size_t a, std::size_t b, std::size_t c, double cost)
            {
                if (cost != best.cost || !best.elements.empty())
                    return;
                if (rank == 0)
                    best.elements = {a, b, c};
                else
                    --rank;
            });
        return best;
    }

    SequenceTable sequenceTable(const CellGraph &graph, const std::vector<double> &trueSeconds,
                                const std::vector<SequenceMethod> &methods, std::size_t length,
                                SequenceSearch search, std::size_t conditions, std::uint64_t seed)
    {
        const std::size_t moves = graph.moves().size();
        if (trueSeconds.size() != moves)
            throw Error("sequence selection: " + std::to_string(trueSeconds.size()) + " true times for " +
                        std::to_string(moves) + " moves");
        for (const SequenceMethod &method : methods)
            if (method.costs.size() != moves)
                throw Error("sequence selection: method '" + method.name + "' has " +
                            std::to_string(method.costs.size()) + " costs for " + std::to_string(moves) +
                            " moves");
        if (search == SequenceSearch::TripleEnumeration && length != 3)
            throw Error("sequence selection: triple enumeration needs length 3, got " +
                        std::to_string(length));

        SequenceTable table;
        table.length = length;
        table.search = search;
        table.possibleConditions = graph.cells() * graph.cells();
        const auto counts = graph.sequenceCounts(length);
        std::vector<InitialCondition> feasible;
        for (std::size_t s = 0; s < graph.cells(); ++s)
            for (std::size_t g = 0; g < graph.cells(); ++g)
                if (counts[s][g] > 0)
                    feasible.push_back({s, g});
        table.feasibleConditions = feasible.size();
        const std::vector<bool> used = graph.onSomeSequence(length);
        table.movesOnNoSequence = static_cast<std::size_t>(std::count(used.begin(), used.end(), false));

        const std::string stream = "table3/length" + std::to_string(length);
        SplitMix64 draws(mix64(seed ^ fnv1a64(stream + "/conditions")));
        const std::size_t drawn = std::min(conditions, feasible.size());
        for (std::size_t a = 0; a < drawn; ++a) // partial Fisher-Yates: a uniform draw without replacement
        {
            const std::size_t b = a + static_cast<std::size_t>(draws.next() % (feasible.size() - a));
            std::swap(feasible[a], feasible[b]);
            table.conditions.push_back(feasible[a]);
            table.candidates.push_back(counts[feasible[a].startCell][feasible[a].goalCell]);
        }

        for (const SequenceMethod &method : methods)
        {
            SplitMix64 ties(mix64(seed ^ fnv1a64(stream + "/" + method.name)));
            double total = 0.0;
            std::size_t repeated = 0;
            std::vector<std::vector<std::size_t>> picks;
            for (const InitialCondition &condition : table.conditions)
            {
                const std::optional<CheapestSequence> pick =
                    search == SequenceSearch::TripleEnumeration
                        ? graph.cheapestTripleByEnumeration(method.costs, condition, ties)
                        : graph.cheapestSequence(method.costs, condition, length, ties);
                if (!pick) // a drawn condition is feasible by construction
                    throw Error("sequence selection: internal error, no sequence for a feasible condition");
                for (std::size_t m : pick->elements)
                    total += trueSeconds[m];
                std::vector<std::size_t> sorted = pick->elements;
                std::sort(sorted.begin(), sorted.end());
                if (std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end())
                    ++repeated;
                picks.push_back(pick->elements);
            }
            table.methods.push_back(method.name);
            table.totalSeconds.push_back(total);
            table.picksWithRepeatedMove.push_back(repeated);
            table.picks.push_back(std::move(picks));
        }
        return table;
    }
} // namespace ompl_portfolio
