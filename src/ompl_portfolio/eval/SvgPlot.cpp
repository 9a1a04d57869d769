// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_portfolio/eval/SvgPlot.h"

#include "ompl_portfolio/core/Error.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace ompl_portfolio
{
    namespace
    {
        /// 1, 2 or 5 x 10^k, the smallest not below `raw`.
        double niceStep(double raw)
        {
            const double decade = std::pow(10.0, std::floor(std::log10(raw)));
            const double f = raw / decade;
            return (f <= 1.0 ? 1.0 : f <= 2.0 ? 2.0 : f <= 5.0 ? 5.0 : 10.0) * decade;
        }

        /// 10^exponent, correctly rounded (std::pow need not be for negative exponents).
        double powerOfTen(int exponent)
        {
            return std::stod("1e" + std::to_string(exponent));
        }

        /// Visible range of an axis, in data units.
        struct Range
        {
            double low, high;
        };

        Range axisRange(const PlotAxis &axis, const std::vector<double> &values, bool includeZero)
        {
            if (values.empty() && !(axis.min && axis.max))
                throw Error("plot: axis '" + axis.label + "' has no data and no fixed range");
            double low = values.empty() ? *axis.min : *std::min_element(values.begin(), values.end());
            double high = values.empty() ? *axis.max : *std::max_element(values.begin(), values.end());
            if (axis.logarithmic)
            {
                low = powerOfTen(static_cast<int>(std::floor(std::log10(low) + 1e-9)));
                high = powerOfTen(static_cast<int>(std::ceil(std::log10(high) - 1e-9)));
                if (high <= low)
                    high = low * 10.0;
            }
            else
            {
                if (includeZero)
                {
                    low = std::min(low, 0.0);
                    high = std::max(high, 0.0);
                }
                if (high <= low)
                {
                    const double pad = low == 0.0 ? 1.0 : 0.1 * std::fabs(low);
                    high += pad;
                    if (!(includeZero && low == 0.0))
                        low -= pad;
                }
                const double step = niceStep((high - low) / 5.0);
                low = std::floor(low / step + 1e-9) * step;
                high = std::ceil(high / step - 1e-9) * step;
            }
            if (axis.min)
                low = *axis.min;
            if (axis.max)
                high = *axis.max;
            if (!(low < high) || (axis.logarithmic && low <= 0.0))
                throw Error("plot: axis '" + axis.label + "' has an empty or invalid range [" +
                            std::to_string(low) + ", " + std::to_string(high) + "]");
            return {low, high};
        }

        /// Maps data values of one axis onto pixels.
        struct Scale
        {
            Range range;
            bool logarithmic;
            double pixelLow, pixelHigh;

            double operator()(double v) const
            {
                const double f = logarithmic ? (std::log10(v) - std::log10(range.low)) /
                                                   (std::log10(range.high) - std::log10(range.low))
                                             : (v - range.low) / (range.high - range.low);
                return pixelLow + f * (pixelHigh - pixelLow);
            }
        };

        const SvgStyle kGrid{"none", "#e4e4e4", 0.8, 1.0, ""};
        const SvgStyle kFrame{"none", "#555555", 1.0, 1.0, ""};
    } // namespace

    std::vector<double> linearTicks(double low, double high, int target)
    {
        if (!(low < high) || !std::isfinite(low) || !std::isfinite(high))
            throw Error("plot: linear ticks need low < high, got [" + std::to_string(low) + ", " +
                        std::to_string(high) + "]");
        const double step = niceStep((high - low) / std::max(1, target - 1));
        std::vector<double> ticks;
        // Integer multiples, so no rounding error accumulates from tick to tick.
        for (long k = static_cast<long>(std::ceil(low / step - 1e-9)); k * step <= high + 1e-9 * step; ++k)
            ticks.push_back(k == 0 ? 0.0 : static_cast<double>(k) * step);
        return ticks;
    }

    std::vector<double> logTicks(double low, double high)
    {
        if (!(low > 0.0 && low <= high) || !std::isfinite(high))
            throw Error("plot: logarithmic ticks need 0 < low <= high, got [" + std::to_string(low) + ", " +
                        std::to_string(high) + "]");
        const int first = static_cast<int>(std::ceil(std::log10(low) - 1e-9));
        const int last = static_cast<int>(std::floor(std::log10(high) + 1e-9));
        const int every = std::max(1, (last - first + 10) / 10);
        std::vector<double> ticks;
        for (int e = first; e <= last; e += every)
            ticks.push_back(powerOfTen(e));
        return ticks;
    }

    std::string tickLabel(double value)
    {
        char buffer[32];
        std::snprintf(buffer, sizeof buffer, "%g", value == 0.0 ? 0.0 : value);
        return buffer;
    }

    SvgPlot::SvgPlot(std::string title, PlotAxis x, PlotAxis y)
        : title_(std::move(title)), xAxis_(std::move(x)), yAxis_(std::move(y))
    {
    }

    void SvgPlot::check(const Series &series) const
    {
        const auto fail = [&](const std::string &what)
        { throw Error("plot '" + title_ + "': series '" + series.name + "' " + what); };
        if (series.kind != SeriesKind::Bars && series.x.size() != series.y.size())
            fail("has " + std::to_string(series.x.size()) + " x values but " +
                 std::to_string(series.y.size()) + " y values");
        if (series.kind == SeriesKind::Bars && series.y.size() != categories_.size())
            fail("has " + std::to_string(series.y.size()) + " bars for " +
                 std::to_string(categories_.size()) + " categories");
        const auto checkValues =
            [&](const std::vector<double> &values, const PlotAxis &axis, const char *name)
        {
            for (double v : values)
            {
                if (!std::isfinite(v))
                    fail(std::string("has a non-finite ") + name + " value");
                if (axis.logarithmic && v <= 0.0)
                    fail(std::string("has ") + name + " value " + tickLabel(v) +
                         " <= 0 on a logarithmic axis");
            }
        };
        if (categories_.empty())
            checkValues(series.x, xAxis_, "x");
        checkValues(series.y, yAxis_, "y");
    }

    void SvgPlot::addScatter(const std::string &name, std::vector<double> x, std::vector<double> y,
                             const std::string &colour)
    {
        Series s{name, colour, SeriesKind::Scatter, LineShape::Straight, std::move(x), std::move(y)};
        if (!categories_.empty())
            throw Error("plot '" + title_ + "': points on a categorical axis");
        check(s);
        series_.push_back(std::move(s));
    }

    void SvgPlot::addLine(const std::string &name, std::vector<double> x, std::vector<double> y,
                          const std::string &colour, LineShape shape)
    {
        Series s{name, colour, SeriesKind::Line, shape, std::move(x), std::move(y)};
        if (!categories_.empty())
            throw Error("plot '" + title_ + "': a line on a categorical axis");
        check(s);
        series_.push_back(std::move(s));
    }

    void SvgPlot::setCategories(std::vector<std::string> categories)
    {
        if (!series_.empty())
            throw Error("plot '" + title_ + "': categories must be set before any series");
        if (categories.empty())
            throw Error("plot '" + title_ + "': no categories");
        categories_ = std::move(categories);
    }

    void SvgPlot::addBars(const std::string &name, std::vector<double> values, const std::string &colour)
    {
        if (categories_.empty())
            throw Error("plot '" + title_ + "': bars need categories (setCategories)");
        Series s{name, colour, SeriesKind::Bars, LineShape::Straight, {}, std::move(values)};
        check(s);
        series_.push_back(std::move(s));
    }

    void SvgPlot::draw(SvgWriter &svg, double left, double top, double width, double height) const
    {
        if (series_.empty())
            throw Error("plot '" + title_ + "': nothing to draw");
        std::vector<double> xs, ys;
        bool bars = false;
        std::size_t legendChars = 0, barSeries = 0;
        for (const Series &s : series_)
        {
            xs.insert(xs.end(), s.x.begin(), s.x.end());
            ys.insert(ys.end(), s.y.begin(), s.y.end());
            bars = bars || s.kind == SeriesKind::Bars;
            barSeries += s.kind == SeriesKind::Bars ? 1 : 0;
            legendChars = std::max(legendChars, s.name.size());
        }
        const double legendWidth = legendChars == 0 ? 0.0 : 30.0 + 6.3 * static_cast<double>(legendChars);
        const double plotLeft = left + 64.0, plotTop = top + 30.0;
        const double plotWidth = width - 64.0 - 16.0 - legendWidth, plotHeight = height - 30.0 - 46.0;
        if (plotWidth < 40.0 || plotHeight < 40.0)
            throw Error("plot '" + title_ + "': " + std::to_string(width) + " x " + std::to_string(height) +
                        " px is too small");

        const Range yRange = axisRange(yAxis_, ys, bars && !yAxis_.logarithmic);
        const Scale y{yRange, yAxis_.logarithmic, plotTop + plotHeight, plotTop};
        const bool categorical = !categories_.empty();
        const Range xRange =
            categorical ? Range{0.0, static_cast<double>(categories_.size())} : axisRange(xAxis_, xs, false);
        const Scale x{xRange, !categorical && xAxis_.logarithmic, plotLeft, plotLeft + plotWidth};

        svg.text(left + 0.5 * width, top + 18.0, title_,
                 SvgTextStyle{14.0, TextAnchor::Middle, "#000000", true});
        // Grid and ticks.
        const std::vector<double> yTicks =
            yAxis_.logarithmic ? logTicks(yRange.low, yRange.high) : linearTicks(yRange.low, yRange.high);
        for (double t : yTicks)
        {
            svg.line(plotLeft, y(t), plotLeft + plotWidth, y(t), kGrid);
            svg.line(plotLeft - 4.0, y(t), plotLeft, y(t), kFrame);
            svg.text(plotLeft - 7.0, y(t) + 4.0, tickLabel(t), SvgTextStyle{11.0, TextAnchor::End});
        }
        if (categorical)
            for (std::size_t c = 0; c < categories_.size(); ++c)
                svg.text(x(c + 0.5), plotTop + plotHeight + 16.0, categories_[c],
                         SvgTextStyle{11.0, TextAnchor::Middle});
        else
            for (double t : xAxis_.logarithmic ? logTicks(xRange.low, xRange.high)
                                               : linearTicks(xRange.low, xRange.high))
            {
                svg.line(x(t), plotTop, x(t), plotTop + plotHeight, kGrid);
                svg.line(x(t), plotTop + plotHeight, x(t), plotTop + plotHeight + 4.0, kFrame);
                svg.text(x(t), plotTop + plotHeight + 16.0, tickLabel(t),
                         SvgTextStyle{11.0, TextAnchor::Middle});
            }
        svg.text(plotLeft + 0.5 * plotWidth, plotTop + plotHeight + 36.0, xAxis_.label,
                 SvgTextStyle{12.0, TextAnchor::Middle});
        svg.text(left + 16.0, plotTop + 0.5 * plotHeight, yAxis_.label,
                 SvgTextStyle{12.0, TextAnchor::Middle, "#000000", false, -90.0});

        // Data, clipped to the plot area (fixed ranges may cut series).
        svg.beginClippedGroup(plotLeft, plotTop, plotWidth, plotHeight);
        if (diagonal_ && !categorical)
        {
            const double low = std::max(xRange.low, yRange.low), high = std::min(xRange.high, yRange.high);
            if (low < high)
                svg.line(x(low), y(low), x(high), y(high), SvgStyle{"none", "#888888", 1.2, 1.0, "5 4"});
        }
        std::size_t barIndex = 0;
        const double band = categorical ? plotWidth / static_cast<double>(categories_.size()) : 0.0;
        for (const Series &s : series_)
        {
            if (s.kind == SeriesKind::Scatter)
                for (std::size_t i = 0; i < s.x.size(); ++i)
                    svg.circle(x(s.x[i]), y(s.y[i]), 2.3, SvgStyle{s.colour, "none", 0.0, 0.6, ""});
            else if (s.kind == SeriesKind::Line)
            {
                std::vector<SvgPoint> points;
                for (std::size_t i = 0; i < s.x.size(); ++i)
                {
                    if (s.shape == LineShape::Steps && i > 0)
                        points.push_back({x(s.x[i]), y(s.y[i - 1])});
                    points.push_back({x(s.x[i]), y(s.y[i])});
                }
                svg.polyline(points, SvgStyle{"none", s.colour, 1.8, 1.0, ""});
            }
            else
            {
                const double barWidth = 0.8 * band / static_cast<double>(barSeries);
                const double base = yAxis_.logarithmic ? y(yRange.low) : y(std::max(0.0, yRange.low));
                for (std::size_t c = 0; c < s.y.size(); ++c)
                {
                    const double bx = plotLeft + band * (static_cast<double>(c) + 0.1) +
                                      barWidth * static_cast<double>(barIndex);
                    const double top = y(s.y[c]);
                    svg.rect(bx, std::min(top, base), barWidth, std::fabs(base - top),
                             SvgStyle{s.colour, "none", 0.0, 1.0, ""});
                }
                ++barIndex;
            }
        }
        svg.endGroup();
        svg.rect(plotLeft, plotTop, plotWidth, plotHeight, kFrame);

        // Legend, right of the plot area.
        double legendY = plotTop + 10.0;
        const double legendX = plotLeft + plotWidth + 14.0;
        for (const Series &s : series_)
        {
            if (s.name.empty())
                continue;
            if (s.kind == SeriesKind::Scatter)
                svg.circle(legendX + 8.0, legendY - 4.0, 4.0, SvgStyle{s.colour, "none", 0.0, 1.0, ""});
            else if (s.kind == SeriesKind::Line)
                svg.line(legendX, legendY - 4.0, legendX + 16.0, legendY - 4.0,
                         SvgStyle{"none", s.colour, 2.5, 1.0, ""});
            else
                svg.rect(legendX + 2.0, legendY - 10.0, 12.0, 12.0, SvgStyle{s.colour, "none", 0.0, 1.0, ""});
            svg.text(legendX + 22.0, legendY, s.name, SvgTextStyle{11.0});
            legendY += 17.0;
        }
    }

    std::string SvgPlot::svg(double width, double height) const
    {
        SvgWriter writer(width, height);
        draw(writer, 0.0, 0.0, width, height);
        return writer.document();
    }
} // namespace ompl_portfolio
