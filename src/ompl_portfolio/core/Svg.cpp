// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_portfolio/core/Svg.h"

#include "ompl_portfolio/core/Error.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

namespace ompl_portfolio
{
    namespace
    {
        /// Two decimals, no "-0.00": byte-stable coordinates.
        std::string number(double v)
        {
            if (!std::isfinite(v))
                throw Error("svg: coordinate is not finite");
            if (std::fabs(v) < 0.005)
                v = 0.0;
            char buffer[48];
            std::snprintf(buffer, sizeof buffer, "%.2f", v);
            return buffer;
        }

        std::string styleAttributes(const SvgStyle &style)
        {
            std::string a =
                " fill=\"" + xmlEscaped(style.fill) + "\" stroke=\"" + xmlEscaped(style.stroke) + "\"";
            if (style.stroke != "none")
                a += " stroke-width=\"" + number(style.strokeWidth) + "\"";
            if (style.opacity < 1.0)
                a += " opacity=\"" + number(style.opacity) + "\"";
            if (!style.dash.empty())
                a += " stroke-dasharray=\"" + xmlEscaped(style.dash) + "\"";
            return a;
        }

        std::string pointList(const std::vector<SvgPoint> &points)
        {
            std::string text;
            for (const SvgPoint &p : points)
                text += (text.empty() ? "" : " ") + number(p.x) + "," + number(p.y);
            return text;
        }

        struct Rgb
        {
            double r, g, b;
        };

        std::string hex(const Rgb &c)
        {
            const auto channel = [](double v)
            { return static_cast<int>(std::lround(std::clamp(v, 0.0, 255.0))); };
            char buffer[8];
            std::snprintf(buffer, sizeof buffer, "#%02x%02x%02x", channel(c.r), channel(c.g), channel(c.b));
            return buffer;
        }
    } // namespace

    SvgWriter::SvgWriter(double width, double height) : width_(width), height_(height)
    {
        if (!(width > 0.0 && height > 0.0 && std::isfinite(width) && std::isfinite(height)))
            throw Error("svg: document size must be positive, got " + std::to_string(width) + " x " +
                        std::to_string(height));
        rect(0.0, 0.0, width, height, SvgStyle{"#ffffff", "none", 0.0, 1.0, ""});
    }

    void SvgWriter::rect(double x, double y, double width, double height, const SvgStyle &style)
    {
        body_ += "<rect x=\"" + number(x) + "\" y=\"" + number(y) + "\" width=\"" +
                 number(std::max(0.0, width)) + "\" height=\"" + number(std::max(0.0, height)) + "\"" +
                 styleAttributes(style) + "/>\n";
    }

    void SvgWriter::line(double x1, double y1, double x2, double y2, const SvgStyle &style)
    {
        body_ += "<line x1=\"" + number(x1) + "\" y1=\"" + number(y1) + "\" x2=\"" + number(x2) + "\" y2=\"" +
                 number(y2) + "\"" + styleAttributes(style) + "/>\n";
    }

    void SvgWriter::polyline(const std::vector<SvgPoint> &points, const SvgStyle &style)
    {
        body_ += "<polyline points=\"" + pointList(points) + "\"" + styleAttributes(style) + "/>\n";
    }

    void SvgWriter::polygon(const std::vector<SvgPoint> &points, const SvgStyle &style)
    {
        body_ += "<polygon points=\"" + pointList(points) + "\"" + styleAttributes(style) + "/>\n";
    }

    void SvgWriter::circle(double cx, double cy, double radius, const SvgStyle &style)
    {
        body_ += "<circle cx=\"" + number(cx) + "\" cy=\"" + number(cy) + "\" r=\"" + number(radius) + "\"" +
                 styleAttributes(style) + "/>\n";
    }

    void SvgWriter::text(double x, double y, const std::string &text, const SvgTextStyle &style)
    {
        static const char *anchors[] = {"start", "middle", "end"};
        body_ += "<text x=\"" + number(x) + "\" y=\"" + number(y) + "\" font-size=\"" + number(style.size) +
                 "\" text-anchor=\"" + anchors[static_cast<int>(style.anchor)] + "\" fill=\"" +
                 xmlEscaped(style.colour) + "\"";
        if (style.bold)
            body_ += " font-weight=\"bold\"";
        if (style.halo)
            body_ +=
                " stroke=\"#ffffff\" stroke-width=\"3\" stroke-linejoin=\"round\" paint-order=\"stroke\"";
        if (style.rotationDegrees != 0.0)
            body_ += " transform=\"rotate(" + number(style.rotationDegrees) + " " + number(x) + " " +
                     number(y) + ")\"";
        body_ += ">" + xmlEscaped(text) + "</text>\n";
    }

    void SvgWriter::beginClippedGroup(double x, double y, double width, double height)
    {
        const std::string id = "clip" + std::to_string(++clipCount_);
        body_ += "<clipPath id=\"" + id + "\"><rect x=\"" + number(x) + "\" y=\"" + number(y) +
                 "\" width=\"" + number(width) + "\" height=\"" + number(height) + "\"/></clipPath>\n";
        body_ += "<g clip-path=\"url(#" + id + ")\">\n";
        ++openGroups_;
    }

    void SvgWriter::endGroup()
    {
        if (openGroups_ == 0)
            throw Error("svg: endGroup() without an open group");
        body_ += "</g>\n";
        --openGroups_;
    }

    std::string SvgWriter::document() const
    {
        if (openGroups_ != 0)
            throw Error("svg: " + std::to_string(openGroups_) + " group(s) still open");
        return "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" "
               "width=\"" +
               number(width_) + "\" height=\"" + number(height_) + "\" viewBox=\"0 0 " + number(width_) +
               " " + number(height_) + "\" font-family=\"DejaVu Sans, Helvetica, Arial, sans-serif\">\n" +
               body_ + "</svg>\n";
    }

    std::string xmlEscaped(const std::string &text)
    {
        std::string out;
        out.reserve(text.size());
        for (char c : text)
            switch (c)
            {
            case '&':
                out += "&amp;";
                break;
            case '<':
                out += "&lt;";
                break;
            case '>':
                out += "&gt;";
                break;
            case '"':
                out += "&quot;";
                break;
            case '\'':
                out += "&apos;";
                break;
            default:
                out += c;
            }
        return out;
    }

    std::string divergingColour(double t)
    {
        if (std::isnan(t))
            throw Error("colour scale: value is NaN");
        // ColorBrewer RdBu, five stops from blue to red.
        static const std::array<Rgb, 5> stops{
            {{33, 102, 172}, {146, 197, 222}, {247, 247, 247}, {244, 165, 130}, {178, 24, 43}}};
        const double s = (std::clamp(t, -1.0, 1.0) + 1.0) * 0.5 * (stops.size() - 1);
        const std::size_t i = std::min(static_cast<std::size_t>(s), stops.size() - 2);
        const double f = s - static_cast<double>(i);
        const Rgb &a = stops[i], &b = stops[i + 1];
        return hex({a.r + f * (b.r - a.r), a.g + f * (b.g - a.g), a.b + f * (b.b - a.b)});
    }

    std::string categoricalColour(std::size_t index)
    {
        static const char *palette[] = {"#4e79a7", "#f28e2b", "#e15759", "#76b7b2", "#59a14f",
                                        "#edc948", "#b07aa1", "#ff9da7", "#9c755f", "#bab0ac"};
        return palette[index % 10];
    }

    void drawColourBar(SvgWriter &svg, double x, double y, double width, double height,
                       const std::vector<ColourBarTick> &ticks, const std::string &title)
    {
        // Solid segments rather than a gradient: every renderer shows them alike.
        const int segments = 64;
        const double step = width / segments;
        for (int i = 0; i < segments; ++i)
        {
            const std::string colour = divergingColour(-1.0 + 2.0 * (i + 0.5) / segments);
            // A hair of overlap hides the seams some renderers draw between abutting rectangles.
            svg.rect(x + i * step, y, step + 0.3, height, SvgStyle{colour, "none", 0.0, 1.0, ""});
        }
        svg.rect(x, y, width, height, SvgStyle{"none", "#444444", 0.8, 1.0, ""});
        for (const ColourBarTick &tick : ticks)
        {
            const double tx = x + (std::clamp(tick.t, -1.0, 1.0) + 1.0) * 0.5 * width;
            svg.line(tx, y + height, tx, y + height + 4.0, SvgStyle{"none", "#444444", 0.8, 1.0, ""});
            svg.text(tx, y + height + 15.0, tick.label, SvgTextStyle{10.0, TextAnchor::Middle});
        }
        svg.text(x + 0.5 * width, y - 5.0, title, SvgTextStyle{11.0, TextAnchor::Middle});
    }
} // namespace ompl_portfolio
