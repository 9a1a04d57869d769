// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include "ompl_portfolio/core/Svg.h"

#include <optional>
#include <string>
#include <vector>

namespace ompl_portfolio
{
    /// One axis of a plot. Without a fixed range the data decide it: a linear axis is widened to
    /// whole tick steps, a logarithmic one to whole decades.
    struct PlotAxis
    {
        std::string label;
        bool logarithmic{false};
        std::optional<double> min, max;
    };

    /// Tick positions of a linear axis over [low, high]: multiples of a 1, 2 or 5 x 10^k step,
    /// about `target` of them, from the first multiple >= low to the last <= high.
    std::vector<double> linearTicks(double low, double high, int target = 6);

    /// Tick positions of a logarithmic axis over [low, high] (both > 0): the powers of ten inside
    /// it, every k-th decade when there are more than ten. Throws Error unless 0 < low <= high.
    std::vector<double> logTicks(double low, double high);

    /// A tick's label: printf's "%g" (0.001, 0.5, 20, 1e+06), never "-0".
    std::string tickLabel(double value);

    /// A small plot: a title, two axes with ticks and labels (linear or logarithmic), scatter
    /// series, straight or step lines, grouped bars over categories, an optional y = x diagonal,
    /// and a legend of the named series on the right. Deterministic: the same series give the
    /// same SVG bytes.
    class SvgPlot
    {
    public:
        SvgPlot(std::string title, PlotAxis x, PlotAxis y);

        /// Dots at (x[i], y[i]). Throws Error if the sizes differ or a value is not finite (or not
        /// positive on a logarithmic axis).
        void addScatter(const std::string &name, std::vector<double> x, std::vector<double> y,
                        const std::string &colour);

        enum class LineShape
        {
            Straight, ///< segments between consecutive points
            Steps     ///< horizontal to the next x, then vertical: a cumulative or empirical curve
        };
        /// A line through the points in the given order; same checks as addScatter.
        void addLine(const std::string &name, std::vector<double> x, std::vector<double> y,
                     const std::string &colour, LineShape shape = LineShape::Straight);

        /// Makes the x axis categorical: one band per category, bars of each series side by side
        /// (the x axis's range and logarithmic flag are then ignored). Throws Error after points
        /// or lines were added.
        void setCategories(std::vector<std::string> categories);
        /// One bar per category; throws Error without categories or if the sizes differ. Bars
        /// start at 0 on a linear y axis, at the bottom of a logarithmic one.
        void addBars(const std::string &name, std::vector<double> values, const std::string &colour);

        /// y = x over the part of the plot where both axes overlap, dashed grey, not in the legend.
        void addDiagonal() { diagonal_ = true; }

        /// Draws the plot into the given rectangle of `svg` (several plots can share a document).
        /// Throws Error if the plot has no data.
        void draw(SvgWriter &svg, double left, double top, double width, double height) const;

        /// A document holding only this plot.
        std::string svg(double width = 640.0, double height = 440.0) const;

    private:
        enum class SeriesKind
        {
            Scatter,
            Line,
            Bars
        };
        struct Series
        {
            std::string name, colour;
            SeriesKind kind;
            LineShape shape{LineShape::Straight};
            std::vector<double> x, y;
        };
        void check(const Series &series) const;

        std::string title_;
        PlotAxis xAxis_, yAxis_;
        std::vector<std::string> categories_;
        std::vector<Series> series_;
        bool diagonal_{false};
    };
} // namespace ompl_portfolio
