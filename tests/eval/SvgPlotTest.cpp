// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_portfolio/eval/SvgPlot.h"
#include "ompl_portfolio/core/Error.h"

#include "support/XmlCheck.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace ompl_portfolio;
using test::occurrences;
using test::xmlProblem;

namespace
{
    void expectTicks(const std::vector<double> &ticks, const std::vector<double> &expected)
    {
        ASSERT_EQ(ticks.size(), expected.size());
        for (std::size_t i = 0; i < ticks.size(); ++i)
            EXPECT_DOUBLE_EQ(ticks[i], expected[i]) << "tick " << i;
    }
} // namespace

TEST(PlotTicks, LogTicksArePowersOfTenInsideTheRange)
{
    expectTicks(logTicks(0.001, 100.0), {0.001, 0.01, 0.1, 1.0, 10.0, 100.0});
    expectTicks(logTicks(0.003, 20.0), {0.01, 0.1, 1.0, 10.0});
    expectTicks(logTicks(1.0, 1.0), {1.0});
    expectTicks(logTicks(2.0, 9.0), {}); // no power of ten inside
    // More than ten decades: every second one.
    expectTicks(logTicks(1e-6, 1e6), {1e-6, 1e-4, 1e-2, 1.0, 1e2, 1e4, 1e6});
    EXPECT_EQ(tickLabel(logTicks(0.001, 0.001).front()), "0.001")
        << "exactly 10^-3, not 0.0010000000000000002";
    EXPECT_THROW(logTicks(0.0, 1.0), Error);
    EXPECT_THROW(logTicks(-1.0, 1.0), Error);
    EXPECT_THROW(logTicks(10.0, 1.0), Error);
}

TEST(PlotTicks, LinearTicksUseOneTwoFiveSteps)
{
    expectTicks(linearTicks(0.0, 10.0), {0, 2, 4, 6, 8, 10});
    expectTicks(linearTicks(0.0, 9.3), {0, 2, 4, 6, 8});
    expectTicks(linearTicks(-1.0, 1.0), {-1.0, -0.5, 0.0, 0.5, 1.0});
    expectTicks(linearTicks(0.0, 0.3, 4), {0.0, 0.1, 0.2, 0.3});
    expectTicks(linearTicks(0.0, 380.0), {0, 100, 200, 300});
    EXPECT_EQ(tickLabel(linearTicks(0.0, 0.3, 4)[3]), "0.3");
    EXPECT_EQ(tickLabel(-0.0), "0");
    EXPECT_THROW(linearTicks(1.0, 1.0), Error);
}

TEST(SvgPlot, ScatterWithLogAxesAndDiagonal)
{
    SvgPlot plot("predicted vs true", PlotAxis{"true (s)", true, {}, {}},
                 PlotAxis{"predicted (s)", true, {}, {}});
    plot.addDiagonal();
    plot.addScatter("RRT", {0.002, 0.02, 0.5}, {0.003, 0.01, 0.9}, "#4e79a7");
    plot.addScatter("RRTConnect", {0.004}, {0.005}, "#f28e2b");
    const std::string doc = plot.svg();
    EXPECT_EQ(xmlProblem(doc), "") << doc;
    EXPECT_EQ(occurrences(doc, "<circle"), 4U + 2U) << "four points and two legend markers";
    // Data 0.002..0.9 -> axes over whole decades 0.001..1, ticked at every power of ten.
    for (const char *label : {">0.001</text>", ">0.01</text>", ">0.1</text>", ">1</text>"})
        EXPECT_EQ(occurrences(doc, label), 2U) << label << " on both axes";
    EXPECT_EQ(occurrences(doc, "stroke-dasharray=\"5 4\""), 1U) << "the diagonal";
    EXPECT_NE(doc.find(">RRTConnect</text>"), std::string::npos) << "legend";
    EXPECT_NE(doc.find(">predicted vs true</text>"), std::string::npos);
    EXPECT_EQ(plot.svg(), doc) << "deterministic";
}

TEST(SvgPlot, PointsLandWhereTheScaleSays)
{
    // Fixed ranges: x in [0, 10] over the plot area, which starts 64 px from the left and
    // spans 640 - 64 - 16 = 560 px without a legend (unnamed series).
    SvgPlot plot("t", PlotAxis{"x", false, 0.0, 10.0}, PlotAxis{"y", true, 0.01, 100.0});
    plot.addScatter("", {5.0}, {1.0}, "#000000");
    const std::string doc = plot.svg(640, 440);
    // y: 0.01..100 is four decades over 440 - 30 - 46 = 364 px from y = 30; 1 is halfway.
    EXPECT_NE(doc.find("<circle cx=\"344.00\" cy=\"212.00\""), std::string::npos) << doc;
}

TEST(SvgPlot, StepLinesAndBars)
{
    SvgPlot line("cumulative", PlotAxis{"problems", false, {}, {}}, PlotAxis{"total (s)", false, {}, {}});
    line.addLine("a", {0, 1, 2}, {1, 3, 3}, "#111111", SvgPlot::LineShape::Steps);
    line.addLine("b", {0, 1, 2}, {2, 2, 4}, "#222222");
    const std::string lines = line.svg();
    EXPECT_EQ(xmlProblem(lines), "");
    EXPECT_EQ(occurrences(lines, "<polyline"), 2U);

    SvgPlot bars("winners", PlotAxis{"planner", false, {}, {}}, PlotAxis{"problems", false, {}, {}});
    bars.setCategories({"RRT", "RRTConnect", "TRRT"});
    bars.addBars("fastest", {3, 10, 1}, "#333333");
    bars.addBars("GNN picks", {2, 12, 0}, "#4e79a7");
    const std::string doc = bars.svg();
    EXPECT_EQ(xmlProblem(doc), "") << doc;
    EXPECT_EQ(occurrences(doc, "fill=\"#4e79a7\""), 3U + 1U) << "three bars and a legend swatch";
    EXPECT_NE(doc.find(">TRRT</text>"), std::string::npos) << "category label";
    EXPECT_NE(doc.find(">0</text>"), std::string::npos) << "bars start at zero";
}

TEST(SvgPlot, RejectsBadSeries)
{
    SvgPlot plot("p", PlotAxis{"x", true, {}, {}}, PlotAxis{"y", false, {}, {}});
    EXPECT_THROW(plot.addScatter("s", {1, 2}, {1}, "#000000"), Error);
    EXPECT_THROW(plot.addScatter("s", {0.0}, {1}, "#000000"), Error) << "0 on a log axis";
    EXPECT_THROW(plot.addLine("s", {1.0}, {std::nan("")}, "#000000"), Error);
    EXPECT_THROW(plot.addBars("b", {1}, "#000000"), Error) << "no categories";
    EXPECT_THROW(plot.svg(), Error) << "nothing to draw";
    plot.addScatter("s", {1.0}, {1.0}, "#000000");
    EXPECT_THROW(plot.setCategories({"a"}), Error) << "after points";
    EXPECT_THROW(plot.svg(60, 60), Error) << "too small";
    try
    {
        plot.addScatter("bad", {-1.0}, {1.0}, "#000000");
        FAIL();
    }
    catch (const Error &e)
    {
        EXPECT_NE(std::string(e.what()).find("'bad'"), std::string::npos) << e.what();
    }
}
