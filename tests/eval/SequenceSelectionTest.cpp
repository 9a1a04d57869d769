// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_portfolio/eval/SequenceSelection.h"
#include "ompl_portfolio/core/Error.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <map>

using namespace ompl_portfolio;

namespace
{
    using Sequence = std::vector<std::size_t>;

    /// Five cells, seven moves (cell -> cell, true time, predicted time):
    ///   m0 0->1  1.0  2.0      m1 0->1  4.0  1.0      m2 1->2  2.0  0.2      m3 1->1  0.5  1.0
    ///   m4 2->2  3.0  0.5      m5 1->2  1.0  3.0      m6 3->4  0.1  0.1 (no triple can use it)
    /// Triples: (0,2): a in {m0, m1} then (m2,m4) (m3,m2) (m3,m5) (m5,m4) - 8; (0,1): (a,m3,m3) - 2;
    /// (1,2): (m2,m4,m4) (m3,m2,m4) (m3,m3,m2) (m3,m3,m5) (m3,m5,m4) (m5,m4,m4) - 6;
    /// (1,1): (m3,m3,m3); (2,2): (m4,m4,m4). Every other condition has none.
    CellGraph handGraph()
    {
        return CellGraph(5, {{0, 1}, {0, 1}, {1, 2}, {1, 1}, {2, 2}, {1, 2}, {3, 4}});
    }
    const std::vector<double> kTrue{1.0, 4.0, 2.0, 0.5, 3.0, 1.0, 0.1};
    const std::vector<double> kPredicted{2.0, 1.0, 0.2, 1.0, 0.5, 3.0, 0.1};

    /// Hand-computed picks: {condition, the oracle's pick, the predictor's pick}.
    struct HandCase
    {
        InitialCondition condition;
        Sequence oracle, predicted;
        double oracleSeconds, predictedSeconds;
        std::uint64_t candidates;
    };
    const std::vector<HandCase> kHandCases{
        // Predicted (0,2): a = m1 (1.0) + cheapest rest (m2,m4) 0.7 = 1.7; true 4 + 2 + 3 = 9.
        {{0, 2}, {0, 3, 5}, {1, 2, 4}, 2.5, 9.0, 8},
        {{0, 1}, {0, 3, 3}, {1, 3, 3}, 2.0, 5.0, 2},
        // Predicted (1,2): (m2,m4,m4) 1.2 beats (m3,m2,m4) 1.7; true 2 + 3 + 3 = 8.
        {{1, 2}, {3, 3, 5}, {2, 4, 4}, 2.0, 8.0, 6},
        {{1, 1}, {3, 3, 3}, {3, 3, 3}, 1.5, 1.5, 1},
        {{2, 2}, {4, 4, 4}, {4, 4, 4}, 9.0, 9.0, 1},
    };

    double trueTime(const Sequence &s)
    {
        double total = 0.0;
        for (std::size_t m : s)
            total += kTrue[m];
        return total;
    }

    /// A random multigraph; integer costs produce many exact ties.
    struct RandomInstance
    {
        CellGraph graph;
        std::vector<double> costs;
    };
    RandomInstance randomInstance(std::uint64_t seed, bool integerCosts)
    {
        SplitMix64 rng(seed);
        const std::size_t cells = 2 + static_cast<std::size_t>(rng.integer(0, 6));
        const int moveCount = rng.integer(0, 40);
        std::vector<CellMove> moves;
        std::vector<double> costs;
        for (int m = 0; m < moveCount; ++m)
        {
            moves.push_back({static_cast<std::size_t>(rng.integer(0, static_cast<int>(cells) - 1)),
                             static_cast<std::size_t>(rng.integer(0, static_cast<int>(cells) - 1))});
            costs.push_back(integerCosts ? rng.integer(0, 3) : rng.uniform(-1.0, 5.0));
        }
        return {CellGraph(cells, std::move(moves)), std::move(costs)};
    }
} // namespace

TEST(PoseCell, XSegmentBoundaries)
{
    EXPECT_EQ(xSegment(0.0), 0U);
    EXPECT_EQ(xSegment(-0.0), 0U);
    EXPECT_EQ(xSegment(std::nextafter(0.1, 0.0)), 0U);
    EXPECT_EQ(xSegment(0.1), 1U);
    EXPECT_EQ(xSegment(0.3), 3U) << "0.3 / 0.1 rounds below 3; the boundary is the double 0.3";
    EXPECT_EQ(xSegment(std::nextafter(0.3, 0.0)), 2U);
    EXPECT_EQ(xSegment(0.85), 8U);
    EXPECT_EQ(xSegment(std::nextafter(0.8, 0.0)), 7U);
    EXPECT_EQ(xSegment(0.9), 8U) << "the last segment includes the workspace edge";
    EXPECT_EQ(xSegment(std::nextafter(0.9, 1.0)), std::nullopt);
    EXPECT_EQ(xSegment(0.95), std::nullopt);
    EXPECT_EQ(xSegment(-1e-12), std::nullopt);
    EXPECT_EQ(xSegment(std::numeric_limits<double>::quiet_NaN()), std::nullopt);
}

TEST(PoseCell, ThetaQuadrantsWrap)
{
    EXPECT_EQ(thetaQuadrant(0.0), 0U);
    EXPECT_EQ(thetaQuadrant(0.25 * M_PI), 0U);
    EXPECT_EQ(thetaQuadrant(0.5 * M_PI), 1U);
    EXPECT_EQ(thetaQuadrant(std::nextafter(0.5 * M_PI, 0.0)), 0U);
    EXPECT_EQ(thetaQuadrant(M_PI), 2U);
    EXPECT_EQ(thetaQuadrant(-M_PI), 2U) << "-pi is pi";
    EXPECT_EQ(thetaQuadrant(-0.5 * M_PI), 3U) << "-pi/2 is 3 pi/2, the start of quadrant 3";
    EXPECT_EQ(thetaQuadrant(-1e-3), 3U);
    EXPECT_EQ(thetaQuadrant(-1e-17), 0U) << "-1e-17 + 2 pi rounds to 2 pi, which wraps to 0";
    EXPECT_EQ(thetaQuadrant(2.0 * M_PI), 0U);
    EXPECT_EQ(thetaQuadrant(2.5 * M_PI), 1U);
    EXPECT_EQ(thetaQuadrant(-3.5 * M_PI), 1U); // + 4 pi = pi/2
    EXPECT_EQ(thetaQuadrant(-3.75 * M_PI), 0U);
    EXPECT_EQ(thetaQuadrant(7.0), 0U); // 7 - 2 pi = 0.717
    EXPECT_THROW(thetaQuadrant(std::numeric_limits<double>::quiet_NaN()), Error);
    EXPECT_THROW(thetaQuadrant(std::numeric_limits<double>::infinity()), Error);
}

TEST(PoseCell, CombinesSegmentAndQuadrantIgnoringY)
{
    EXPECT_EQ(poseCell({0.0, 0.0, 0.0}), 0U);
    EXPECT_EQ(poseCell({0.05, 0.9, -0.5 * M_PI}), 3U);
    EXPECT_EQ(poseCell({0.35, 0.0, 3.0}), 3U * kThetaQuadrants + 1U);
    EXPECT_EQ(poseCell({0.35, 0.4, 3.0}), poseCell({0.35, 0.0, 3.0})) << "y is free";
    EXPECT_EQ(poseCell({0.9, 0.9, -0.1}), kPoseCells - 1);
    EXPECT_EQ(poseCell({0.91, 0.0, 0.0}), std::nullopt);
    EXPECT_THROW(poseCell({0.5, 0.0, std::numeric_limits<double>::quiet_NaN()}), Error);
}

TEST(CellGraph, HandTriplesByEnumerationAndShortestPath)
{
    const CellGraph graph = handGraph();
    const auto counts = graph.sequenceCounts(3);
    for (const HandCase &c : kHandCases)
    {
        EXPECT_EQ(counts[c.condition.startCell][c.condition.goalCell], c.candidates);
        for (bool enumerate : {true, false})
        {
            SplitMix64 ties(1);
            const auto pick = [&](const std::vector<double> &costs)
            {
                return enumerate ? graph.cheapestTripleByEnumeration(costs, c.condition, ties)
                                 : graph.cheapestSequence(costs, c.condition, 3, ties);
            };
            const auto oracle = pick(kTrue);
            const auto predicted = pick(kPredicted);
            ASSERT_TRUE(oracle && predicted);
            EXPECT_EQ(oracle->elements, c.oracle) << c.condition.startCell << "->" << c.condition.goalCell;
            EXPECT_EQ(predicted->elements, c.predicted)
                << c.condition.startCell << "->" << c.condition.goalCell;
            EXPECT_DOUBLE_EQ(oracle->cost, c.oracleSeconds);
            EXPECT_DOUBLE_EQ(trueTime(predicted->elements), c.predictedSeconds);
            EXPECT_EQ(oracle->cheapestCount, 1U);
        }
    }
    SplitMix64 ties(1);
    EXPECT_EQ(graph.cheapestTripleByEnumeration(kTrue, {2, 0}, ties), std::nullopt);
    EXPECT_EQ(graph.cheapestSequence(kTrue, {2, 0}, 3, ties), std::nullopt);
    EXPECT_EQ(graph.cheapestSequence(kTrue, {3, 4}, 3, ties), std::nullopt);
}

TEST(CellGraph, ShortestPathOfOtherLengths)
{
    const CellGraph graph = handGraph();
    SplitMix64 ties(1);
    // Length 1: the single move m6; length 2 from 0 to 2: (m0,m5) 2.0 beats (m0,m2) 3, (m1,m5) 5, (m1,m2) 6.
    EXPECT_EQ(graph.cheapestSequence(kTrue, {3, 4}, 1, ties)->elements, (Sequence{6}));
    EXPECT_EQ(graph.cheapestSequence(kTrue, {0, 2}, 2, ties)->elements, (Sequence{0, 5}));
    EXPECT_EQ(graph.sequenceCounts(2)[0][2], 4U);
    // Length 5 from 0 to 2: m0, then the self-loop m3 as often as it pays, then m5: 1 + 3 x 0.5 + 1.
    const auto five = graph.cheapestSequence(kTrue, {0, 2}, 5, ties);
    ASSERT_TRUE(five);
    EXPECT_EQ(five->elements, (Sequence{0, 3, 3, 3, 5}));
    EXPECT_DOUBLE_EQ(five->cost, 3.5);
}

TEST(CellGraph, MovesOnNoSequence)
{
    const CellGraph graph = handGraph();
    const std::vector<bool> used = graph.onSomeSequence(3);
    EXPECT_EQ(used, (std::vector<bool>{true, true, true, true, true, true, false}));
    EXPECT_TRUE(graph.onSomeSequence(1)[6]);
}

TEST(CellGraph, TiesAreBrokenUniformlyAndIdenticallyByBothSearches)
{
    // Two equally cheap triples from 0 to 1: (m0, m2, m2) and (m1, m2, m2); m3 makes a dearer one.
    const CellGraph graph(2, {{0, 1}, {0, 1}, {1, 1}, {0, 0}});
    const std::vector<double> costs{1.0, 1.0, 0.0, 5.0};
    std::map<Sequence, int> chosen;
    for (std::uint64_t seed = 0; seed < 400; ++seed)
    {
        SplitMix64 a(seed), b(seed);
        const auto enumerated = graph.cheapestTripleByEnumeration(costs, {0, 1}, a);
        const auto searched = graph.cheapestSequence(costs, {0, 1}, 3, b);
        ASSERT_TRUE(enumerated && searched);
        EXPECT_EQ(enumerated->cheapestCount, 2U);
        EXPECT_EQ(searched->cheapestCount, 2U);
        EXPECT_EQ(enumerated->elements, searched->elements);
        ++chosen[enumerated->elements];
    }
    ASSERT_EQ(chosen.size(), 2U);
    EXPECT_GT(chosen[(Sequence{0, 2, 2})], 150);
    EXPECT_GT(chosen[(Sequence{1, 2, 2})], 150);
}

TEST(CellGraph, ShortestPathEqualsTripleEnumerationOnRandomInstances)
{
    std::size_t compared = 0, tied = 0;
    for (std::uint64_t seed = 1; seed <= 300; ++seed)
    {
        const bool integerCosts = seed % 2 == 0;
        const RandomInstance instance = randomInstance(seed, integerCosts);
        const CellGraph &graph = instance.graph;
        const std::vector<CellMove> &moves = graph.moves();
        const auto counts = graph.sequenceCounts(3);
        for (std::size_t s = 0; s < graph.cells(); ++s)
            for (std::size_t g = 0; g < graph.cells(); ++g)
            {
                // Brute force over all move triples: the count and the minimum cost.
                std::uint64_t count = 0;
                double minimum = std::numeric_limits<double>::infinity();
                for (std::size_t a = 0; a < moves.size(); ++a)
                    for (std::size_t b = 0; b < moves.size(); ++b)
                        for (std::size_t c = 0; c < moves.size(); ++c)
                            if (moves[a].startCell == s && moves[a].goalCell == moves[b].startCell &&
                                moves[b].goalCell == moves[c].startCell && moves[c].goalCell == g)
                            {
                                ++count;
                                minimum = std::min(minimum,
                                                   instance.costs[a] + instance.costs[b] + instance.costs[c]);
                            }
                ASSERT_EQ(counts[s][g], count);
                SplitMix64 a(seed * 1000 + s * 10 + g), b(seed * 1000 + s * 10 + g);
                const auto enumerated = graph.cheapestTripleByEnumeration(instance.costs, {s, g}, a);
                const auto searched = graph.cheapestSequence(instance.costs, {s, g}, 3, b);
                ASSERT_EQ(enumerated.has_value(), count > 0);
                ASSERT_EQ(searched.has_value(), count > 0);
                if (count == 0)
                    continue;
                ++compared;
                tied += enumerated->cheapestCount > 1 ? 1 : 0;
                EXPECT_EQ(searched->elements, enumerated->elements) << "seed " << seed;
                EXPECT_EQ(searched->cost, enumerated->cost) << "seed " << seed;
                EXPECT_EQ(searched->cheapestCount, enumerated->cheapestCount) << "seed " << seed;
                EXPECT_NEAR(enumerated->cost, minimum, 1e-9);
                double sum = 0.0;
                for (std::size_t m : enumerated->elements)
                    sum += instance.costs[m];
                EXPECT_NEAR(sum, enumerated->cost, 1e-9);
            }
    }
    EXPECT_GT(compared, 500U) << "the random instances must have many feasible conditions";
    EXPECT_GT(tied, 100U) << "and many ties";
}

TEST(CellGraph, RejectsBadInput)
{
    EXPECT_THROW(CellGraph(2, {{0, 2}}), Error);
    const CellGraph graph = handGraph();
    SplitMix64 ties(1);
    EXPECT_THROW(graph.cheapestSequence({1.0}, {0, 2}, 3, ties), Error);
    std::vector<double> bad = kTrue;
    bad[2] = std::numeric_limits<double>::quiet_NaN();
    EXPECT_THROW(graph.cheapestSequence(bad, {0, 2}, 3, ties), Error);
    EXPECT_THROW(graph.cheapestTripleByEnumeration(bad, {0, 2}, ties), Error);
    bad[2] = std::numeric_limits<double>::infinity();
    EXPECT_THROW(graph.cheapestTripleByEnumeration(bad, {0, 2}, ties), Error);
    EXPECT_THROW(graph.cheapestSequence(kTrue, {0, 5}, 3, ties), Error);
    EXPECT_THROW(graph.cheapestTripleByEnumeration(kTrue, {5, 0}, ties), Error);
    EXPECT_THROW(graph.cheapestSequence(kTrue, {0, 2}, 0, ties), Error);
    EXPECT_THROW(graph.sequenceCounts(0), Error);
    try
    {
        CellGraph(3, {{0, 1}, {1, 7}});
        FAIL() << "a move to an unknown cell must throw";
    }
    catch (const Error &e)
    {
        EXPECT_NE(std::string(e.what()).find("move 1"), std::string::npos) << e.what();
    }
}

TEST(CellGraph, CountsOverflowIsAnError)
{
    // 2^16 parallel moves on one cell: 2^64 sequences of length 4.
    const CellGraph graph(1, std::vector<CellMove>(65536, CellMove{0, 0}));
    EXPECT_EQ(graph.sequenceCounts(3)[0][0], std::uint64_t{1} << 48);
    EXPECT_THROW(graph.sequenceCounts(4), Error);
}

TEST(SequenceTable, HandTotalsOverAllFeasibleConditions)
{
    const CellGraph graph = handGraph();
    const std::vector<SequenceMethod> methods{{"Perfect", kTrue}, {"predictor", kPredicted}};
    for (SequenceSearch search : {SequenceSearch::TripleEnumeration, SequenceSearch::ShortestPath})
    {
        const SequenceTable t = sequenceTable(graph, kTrue, methods, 3, search, 100, 7);
        EXPECT_EQ(t.possibleConditions, 25U);
        EXPECT_EQ(t.feasibleConditions, 5U);
        ASSERT_EQ(t.conditions.size(), 5U) << "fewer feasible conditions than asked: all of them";
        EXPECT_EQ(t.movesOnNoSequence, 1U);
        ASSERT_EQ(t.methods, (std::vector<std::string>{"Perfect", "predictor"}));
        EXPECT_NEAR(t.totalSeconds[0], 2.5 + 2.0 + 2.0 + 1.5 + 9.0, 1e-12);
        EXPECT_NEAR(t.totalSeconds[1], 9.0 + 5.0 + 8.0 + 1.5 + 9.0, 1e-12);
        for (std::size_t k = 0; k < t.conditions.size(); ++k)
        {
            const auto hand = std::find_if(kHandCases.begin(), kHandCases.end(),
                                           [&](const HandCase &c) { return c.condition == t.conditions[k]; });
            ASSERT_NE(hand, kHandCases.end()) << "only feasible conditions are drawn";
            EXPECT_EQ(t.candidates[k], hand->candidates);
            EXPECT_EQ(t.picks[0][k], hand->oracle);
            EXPECT_EQ(t.picks[1][k], hand->predicted);
        }
        // Repeats: Perfect's (0,3,3), (3,3,5), (3,3,3), (4,4,4); the predictor's (1,3,3), (2,4,4), (3,3,3),
        // (4,4,4).
        EXPECT_EQ(t.picksWithRepeatedMove, (std::vector<std::size_t>{4, 4}));
    }
}

TEST(SequenceTable, DrawsDistinctFeasibleConditionsTheSameForEverySearchAndMethod)
{
    const RandomInstance instance = randomInstance(11, false);
    std::vector<SequenceMethod> methods{{"truth", instance.costs}, {"noise", {}}};
    SplitMix64 noise(3);
    for (std::size_t m = 0; m < instance.costs.size(); ++m)
        methods[1].costs.push_back(noise.unit());
    const auto counts = instance.graph.sequenceCounts(3);
    const SequenceTable enumerated =
        sequenceTable(instance.graph, instance.costs, methods, 3, SequenceSearch::TripleEnumeration, 4, 5);
    const SequenceTable searched =
        sequenceTable(instance.graph, instance.costs, methods, 3, SequenceSearch::ShortestPath, 4, 5);
    ASSERT_GE(enumerated.feasibleConditions, 5U) << "choose an instance with more feasible conditions";
    ASSERT_EQ(enumerated.conditions.size(), 4U);
    EXPECT_EQ(enumerated.conditions, searched.conditions);
    EXPECT_EQ(enumerated.picks, searched.picks);
    EXPECT_EQ(enumerated.totalSeconds, searched.totalSeconds);
    for (std::size_t a = 0; a < 4; ++a)
    {
        EXPECT_GT(counts[enumerated.conditions[a].startCell][enumerated.conditions[a].goalCell], 0U);
        for (std::size_t b = a + 1; b < 4; ++b)
            EXPECT_FALSE(enumerated.conditions[a] == enumerated.conditions[b]);
    }
    EXPECT_LE(enumerated.totalSeconds[0], enumerated.totalSeconds[1] + 1e-12) << "the truth is optimal";
    const SequenceTable otherSeed =
        sequenceTable(instance.graph, instance.costs, methods, 3, SequenceSearch::ShortestPath, 4, 6);
    EXPECT_EQ(
        sequenceTable(instance.graph, instance.costs, methods, 3, SequenceSearch::ShortestPath, 4, 5).picks,
        searched.picks)
        << "seeded";
    EXPECT_EQ(otherSeed.conditions.size(), 4U);
}

TEST(SequenceTable, NoFeasibleConditionGivesAnEmptyTable)
{
    const CellGraph graph(3, {{0, 1}, {1, 2}});
    const SequenceTable t =
        sequenceTable(graph, {1.0, 2.0}, {{"m", {1.0, 1.0}}}, 3, SequenceSearch::TripleEnumeration, 100, 1);
    EXPECT_EQ(t.feasibleConditions, 0U);
    EXPECT_TRUE(t.conditions.empty());
    EXPECT_EQ(t.movesOnNoSequence, 2U);
    EXPECT_EQ(t.totalSeconds, std::vector<double>{0.0});
}

TEST(SequenceTable, RejectsBadInput)
{
    const CellGraph graph = handGraph();
    const std::vector<SequenceMethod> methods{{"Perfect", kTrue}};
    EXPECT_THROW(sequenceTable(graph, kTrue, methods, 5, SequenceSearch::TripleEnumeration, 10, 1), Error);
    EXPECT_THROW(sequenceTable(graph, {1.0}, methods, 3, SequenceSearch::ShortestPath, 10, 1), Error);
    try
    {
        sequenceTable(graph, kTrue, {{"short", {1.0, 2.0}}}, 3, SequenceSearch::ShortestPath, 10, 1);
        FAIL() << "a method without a cost per move must throw";
    }
    catch (const Error &e)
    {
        EXPECT_NE(std::string(e.what()).find("'short'"), std::string::npos) << e.what();
    }
}
