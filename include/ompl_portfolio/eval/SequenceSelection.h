// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include "ompl_portfolio/core/SplitMix64.h"
#include "ompl_portfolio/problems/Nav2dProblem.h"

#include <cstddef>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace ompl_portfolio
{
    /// The cells of the paper's task-and-motion planning experiment (Table III): a start or goal
    /// pose is reduced to (x segment, theta quadrant); y is ignored. Cell index = segment x
    /// kThetaQuadrants + quadrant.
    /// @par References
    /// Odense, Gupta, Macready, "Neural-Guided Runtime Prediction of Planners for Improved Motion
    /// and Task Planning with Graph Neural Networks", Table III.
    inline constexpr std::size_t kXSegments = 9;
    inline constexpr std::size_t kThetaQuadrants = 4;
    inline constexpr std::size_t kPoseCells = kXSegments * kThetaQuadrants;

    /// Segment k of [0, 0.9] covers [k/10, (k+1)/10); the last one, [0.8, 0.9], includes 0.9.
    /// Boundaries are the doubles nearest to k/10, so x = 0.3 is in segment 3. std::nullopt for x
    /// outside [0, 0.9] or NaN: such a pose is in no cell.
    std::optional<std::size_t> xSegment(double x);

    /// theta normalised to [0, 2 pi); quadrant q covers [q pi/2, (q+1) pi/2), so -pi/2 is in
    /// quadrant 3 and pi (or -pi) in quadrant 2. Throws Error if theta is not finite.
    std::size_t thetaQuadrant(double theta);

    /// The cell of a pose, std::nullopt if its x is in no segment. Throws Error for a non-finite theta.
    std::optional<std::size_t> poseCell(const PlanarPose &pose);

    /// A sub-problem as a move between cells: from its start pose's cell to its goal pose's cell.
    struct CellMove
    {
        std::size_t startCell{0};
        std::size_t goalCell{0};
    };

    /// What a sequence must connect: its first element starts in startCell, its last ends in goalCell.
    struct InitialCondition
    {
        std::size_t startCell{0};
        std::size_t goalCell{0};

        bool operator==(const InitialCondition &other) const
        {
            return startCell == other.startCell && goalCell == other.goalCell;
        }
    };

    /// The cheapest sequence for one initial condition.
    struct CheapestSequence
    {
        std::vector<std::size_t> elements; ///< move indices in order; consecutive ones share a cell
        double cost{0.0};                  ///< sum of their costs
        std::uint64_t cheapestCount{0};    ///< sequences with this cost; the choice among them is uniform
    };

    /// Sub-problems as the edges of a multigraph over cells. A sequence of L elements is a walk of
    /// L moves: element i's goal cell is element i+1's start cell. A move may occur more than once
    /// in a sequence (the same sub-problem solved again), which is what makes the shortest-path
    /// search over (length, cell) exact.
    ///
    /// Ties: among the sequences of minimal cost one is chosen uniformly at random, as the
    /// r-th in lexicographic order of move indices with r drawn from `ties` (only when there is a
    /// tie). Both searches below use this rule, so with the same stream they make the same choice.
    class CellGraph
    {
    public:
        /// Throws Error if a move names a cell >= cells.
        CellGraph(std::size_t cells, std::vector<CellMove> moves);

        std::size_t cells() const { return cells_; }
        const std::vector<CellMove> &moves() const { return moves_; }

        /// counts[start][goal]: the number of sequences of `length` moves from start to goal.
        /// Throws Error if length is 0 or a count exceeds 64 bits.
        std::vector<std::vector<std::uint64_t>> sequenceCounts(std::size_t length) const;

        /// For each move, whether it lies on some sequence of `length` moves (any initial
        /// condition). Throws Error if length is 0.
        std::vector<bool> onSomeSequence(std::size_t length) const;

        /// The cheapest sequence of exactly `length` moves for `condition`, by dynamic programming
        /// over (moves still to go, cell): O(length x moves). `costs[m]` is move m's cost (any
        /// finite value). std::nullopt if no sequence connects the condition. Throws Error if the
        /// costs do not match the moves or are not finite, the condition names an unknown cell,
        /// length is 0, or the number of cheapest sequences exceeds 64 bits.
        std::optional<CheapestSequence> cheapestSequence(const std::vector<double> &costs,
                                                         const InitialCondition &condition,
                                                         std::size_t length, SplitMix64 &ties) const;

        /// The paper's construction: every triple of moves that connects `condition` is
        /// enumerated and the cheapest kept. The reference for cheapestSequence(..., 3, ...), which
        /// it matches exactly (same sums in the same order, same tie rule). Same errors.
        std::optional<CheapestSequence> cheapestTripleByEnumeration(const std::vector<double> &costs,
                                                                    const InitialCondition &condition,
                                                                    SplitMix64 &ties) const;

    private:
        void checkQuery(const std::vector<double> &costs, const InitialCondition &condition) const;

        std::size_t cells_;
        std::vector<CellMove> moves_;
        std::vector<std::vector<std::size_t>> outgoing_; ///< [cell]: move indices leaving it, ascending
    };

    /// How a SequenceTable finds each method's sequence.
    enum class SequenceSearch
    {
        TripleEnumeration, ///< the paper's: enumerate every triple (length 3 only)
        ShortestPath       ///< CellGraph::cheapestSequence, any length
    };

    /// A method's opinion for sequence selection: the predicted cost of every move.
    struct SequenceMethod
    {
        std::string name;
        std::vector<double> costs; ///< [move]
    };

    /// Sequences of one length chosen by every method for the same random initial conditions.
    struct SequenceTable
    {
        std::size_t length{0};
        SequenceSearch search{SequenceSearch::ShortestPath};
        std::size_t possibleConditions{0};        ///< cells^2
        std::size_t feasibleConditions{0};        ///< conditions with at least one sequence
        std::vector<InitialCondition> conditions; ///< the drawn ones, distinct, all feasible
        std::vector<std::uint64_t> candidates;    ///< [condition]: sequences connecting it
        std::size_t movesOnNoSequence{0};         ///< moves no sequence of this length can use
        std::vector<std::string> methods;         ///< in input order
        std::vector<double> totalSeconds;         ///< [method]: sum over conditions of the pick's true time
        std::vector<std::size_t> picksWithRepeatedMove; ///< [method]: picks using a move twice or more
        std::vector<std::vector<std::vector<std::size_t>>> picks; ///< [method][condition]: move indices
    };

    /// For `conditions` initial conditions drawn uniformly without replacement from the feasible
    /// ones (all of them if fewer are feasible; the same draw for every method and both searches,
    /// seeded by `seed` and `length`), each method picks the sequence of lowest summed cost; its
    /// true time is the sum of `trueSeconds` over its elements. Ties are broken at random from a
    /// stream seeded by (seed, length, method name), the same for both searches. Throws Error if
    /// the sizes of trueSeconds or a method's costs differ from the number of moves, or
    /// TripleEnumeration is asked for a length other than 3.
    SequenceTable sequenceTable(const CellGraph &graph, const std::vector<double> &trueSeconds,
                                const std::vector<SequenceMethod> &methods, std::size_t length,
                                SequenceSearch search, std::size_t conditions, std::uint64_t seed);

    /// Table III of an evaluation: the paper's triples plus shortest-path sequences of other lengths.
    struct TampTable
    {
        std::string planner; ///< whose true times are summed
        std::size_t heldOutProblems{0};
        std::vector<std::string> problemsWithoutCell; ///< ids of problems with a start or goal in no cell
        /// Families of held-out problems that have no workspace cells (all but nav2d), with how
        /// many problems of each were left out.
        std::map<std::string, std::size_t> otherFamilies;
        std::vector<std::string> skipped;         ///< "method: reason" for methods left out
        SequenceTable triples;                    ///< TripleEnumeration, length 3
        std::vector<SequenceTable> shortestPaths; ///< ShortestPath, one per requested length
        /// Whether the shortest-path search of length 3 made exactly the enumeration's picks;
        /// std::nullopt if length 3 was not requested.
        std::optional<bool> shortestPathMatchesTriples;
    };
} // namespace ompl_portfolio
