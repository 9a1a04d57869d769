// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_portfolio/dataset/SelectionMetrics.h"
#include "ompl_portfolio/core/Error.h"

#include <gtest/gtest.h>

#include <limits>
#include <set>

using namespace ompl_portfolio;

TEST(GapClosed, IsTheRatioOfSavedToAvailableTime)
{
    // SBS 10 s, VBS 6 s: a gap of 4 s.
    EXPECT_DOUBLE_EQ(*gapClosed(10.0, 6.0, 7.0), 0.75);
    EXPECT_DOUBLE_EQ(*gapClosed(10.0, 6.0, 6.0), 1.0);
    EXPECT_DOUBLE_EQ(*gapClosed(10.0, 6.0, 10.0), 0.0);
    // Worse than the SBS is negative, not mirrored (the sign bug the field warns about).
    EXPECT_DOUBLE_EQ(*gapClosed(10.0, 6.0, 12.0), -0.5);
}

TEST(GapClosed, UndefinedWithoutAGap)
{
    EXPECT_FALSE(gapClosed(5.0, 5.0, 5.0).has_value());
    EXPECT_FALSE(gapClosed(4.0, 5.0, 4.5).has_value());
}

TEST(Par10, AddsNineTimeoutsPerUnsolvedRun)
{
    // 8 of 10 runs solved, mean 0.5 s with the 2 failures at 1 s: 0.5 + 0.2 x 9 x 1 s.
    EXPECT_NEAR(par10Seconds(0.5, 8, 10, 1.0), 2.3, 1e-12);
    EXPECT_DOUBLE_EQ(par10Seconds(0.3, 10, 10, 1.0), 0.3);
    // Never solved: the mean is the timeout, PAR10 ten timeouts.
    EXPECT_DOUBLE_EQ(par10Seconds(3.0, 0, 4, 3.0), 30.0);
    EXPECT_THROW(par10Seconds(0.5, 11, 10, 1.0), Error);
    EXPECT_THROW(par10Seconds(0.5, 1, 0, 1.0), Error);
    EXPECT_THROW(par10Seconds(0.5, 1, 2, 0.0), Error);
}

TEST(ArgminRandomTies, BreaksTiesUniformlyAndOnlyConsumesOnTies)
{
    SplitMix64 rng(7), reference(7);
    EXPECT_EQ(argminRandomTies({0.3, 0.1, 0.2}, rng), 1U);
    EXPECT_EQ(rng.next(), reference.next()) << "an untied choice must not draw";
    std::set<std::size_t> seen;
    for (int i = 0; i < 200; ++i)
    {
        const std::size_t pick = argminRandomTies({1.0, 0.0, 0.0, 2.0, 0.0}, rng);
        EXPECT_TRUE(pick == 1 || pick == 2 || pick == 4) << pick;
        seen.insert(pick);
    }
    EXPECT_EQ(seen.size(), 3U);
    EXPECT_THROW(argminRandomTies({}, rng), Error);
}

TEST(SelectionTotals, HandComputedCase)
{
    const std::vector<std::vector<double>> times{{0.5, 0.2}, {0.1, 0.6}, {0.3, 0.3}};
    const std::vector<std::vector<double>> par10{{0.5, 2.0}, {0.1, 0.6}, {0.3, 3.0}};
    const SelectionTotals t = selectionTotals({0, 0, 1}, times, par10);
    EXPECT_NEAR(t.totalSeconds, 0.9, 1e-12);
    EXPECT_NEAR(t.oracleSeconds, 0.6, 1e-12);
    EXPECT_NEAR(t.mcpSeconds, 0.1, 1e-12);     // (0.3 + 0 + 0) / 3
    EXPECT_NEAR(t.par10Seconds, 1.2, 1e-12);   // (0.5 + 0.1 + 3.0) / 3
    EXPECT_NEAR(t.accuracy, 2.0 / 3.0, 1e-12); // the tie on problem 3 counts as a hit
    EXPECT_THROW(selectionTotals({0, 2, 0}, times, par10), Error);
    EXPECT_THROW(selectionTotals({0, 0}, times, par10), Error);
    EXPECT_EQ(selectionTotals({}, {}, {}).totalSeconds, 0.0);
}

TEST(ArgminRandomTies, NanScoresAreNeverChosenOverNumbersAndNeverCrash)
{
    const double nan = std::numeric_limits<double>::quiet_NaN();
    SplitMix64 rng(1);
    // Before: a NaN first left no tie and the draw divided by zero (SIGFPE).
    EXPECT_EQ(argminRandomTies({nan, 2.0, 1.0}, rng), 2U);
    EXPECT_EQ(argminRandomTies({3.0, nan, 1.0, nan}, rng), 2U);
    std::set<std::size_t> picks;
    for (int i = 0; i < 50; ++i)
        picks.insert(argminRandomTies({nan, nan, nan}, rng));
    EXPECT_EQ(picks, (std::set<std::size_t>{0, 1, 2})); // all NaN: a uniform tie, not a crash
}

TEST(SelectionQuality, NanScoresRankLast)
{
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const SelectionQuality q = selectionQuality({{nan, 2.0, 1.0}, {nan, nan, 0.5}}, {{1.0, 2.0, 3.0}, {1.0, 2.0, 3.0}});
    EXPECT_DOUBLE_EQ(q.selectedSeconds, 6.0);
    EXPECT_DOUBLE_EQ(q.oracleSeconds, 2.0);
    EXPECT_EQ(spearman({nan, 1.0, 2.0}, {3.0, 1.0, 2.0}), 1.0); // NaN ranks as the largest
}
