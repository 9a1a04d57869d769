// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_portfolio/dataset/Bootstrap.h"
#include "ompl_portfolio/core/Error.h"

#include <gtest/gtest.h>

#include <numeric>

using namespace ompl_portfolio;

TEST(Quantile, InterpolatesBetweenOrderStatistics)
{
    const std::vector<double> v{5.0, 1.0, 4.0, 2.0, 3.0};
    EXPECT_DOUBLE_EQ(quantile(v, 0.5), 3.0);
    EXPECT_DOUBLE_EQ(quantile(v, 0.25), 2.0);
    EXPECT_DOUBLE_EQ(quantile(v, 0.1), 1.4); // position 0.4 between 1 and 2
    EXPECT_DOUBLE_EQ(quantile(v, 0.0), 1.0);
    EXPECT_DOUBLE_EQ(quantile(v, 1.0), 5.0);
    const double nan = std::numeric_limits<double>::quiet_NaN();
    EXPECT_DOUBLE_EQ(quantile({nan, 1.0, 3.0}, 0.5), 2.0);
    EXPECT_TRUE(std::isnan(quantile({nan}, 0.5)));
    EXPECT_THROW(quantile(v, 1.5), Error);
}

TEST(PercentileInterval, NinetyFivePercentOfZeroToHundred)
{
    std::vector<double> v(101);
    std::iota(v.begin(), v.end(), 0.0);
    const Interval i = percentileInterval(v, 0.95);
    EXPECT_NEAR(i.low, 2.5, 1e-9);
    EXPECT_NEAR(i.high, 97.5, 1e-9);
    EXPECT_THROW(percentileInterval(v, 1.0), Error);
}

TEST(BootstrapResamples, SeededWithReplacementInRange)
{
    const auto a = bootstrapResamples(7, 50, 3), b = bootstrapResamples(7, 50, 3),
               c = bootstrapResamples(7, 50, 4);
    ASSERT_EQ(a.size(), 50U);
    EXPECT_EQ(a, b);
    EXPECT_NE(a, c);
    bool repeated = false;
    for (const auto &r : a)
    {
        ASSERT_EQ(r.size(), 7U);
        std::vector<int> counts(7, 0);
        for (std::size_t i : r)
        {
            ASSERT_LT(i, 7U);
            repeated |= ++counts[i] > 1;
        }
    }
    EXPECT_TRUE(repeated) << "drawing with replacement repeats indices";
    EXPECT_TRUE(bootstrapResamples(0, 3, 1)[0].empty());
}

TEST(BootstrapResamples, MeanIntervalCoversTheMean)
{
    // 40 values 0..39: the bootstrap distribution of the mean is centred on 19.5 with standard
    // error about 11.5 / sqrt(40) = 1.8, so the 95% interval is roughly 19.5 +- 3.6.
    std::vector<double> values(40);
    std::iota(values.begin(), values.end(), 0.0);
    std::vector<double> means;
    for (const auto &r : bootstrapResamples(values.size(), 1000, 11))
    {
        double sum = 0.0;
        for (std::size_t i : r)
            sum += values[i];
        means.push_back(sum / static_cast<double>(r.size()));
    }
    const Interval i = percentileInterval(means);
    EXPECT_LT(i.low, 19.5);
    EXPECT_GT(i.high, 19.5);
    EXPECT_GT(i.high - i.low, 5.0);
    EXPECT_LT(i.high - i.low, 9.5);
}
