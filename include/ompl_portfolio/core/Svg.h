// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace ompl_portfolio
{
    /// A point in SVG pixel coordinates (x to the right, y down).
    struct SvgPoint
    {
        double x{0.0};
        double y{0.0};
    };

    /// How a shape is painted: SVG paint values ("#1f77b4", "none") and widths in pixels.
    struct SvgStyle
    {
        std::string fill{"none"};
        std::string stroke{"none"};
        double strokeWidth{1.0};
        double opacity{1.0};
        std::string dash; ///< stroke-dasharray, e.g. "4 3"; empty: solid
    };

    enum class TextAnchor
    {
        Start,
        Middle,
        End
    };

    /// How a text is set: size in pixels, anchor of (x, y), colour, weight, rotation in degrees
    /// about (x, y) (clockwise, as SVG's rotate()), and a white outline that keeps it readable
    /// on any fill.
    struct SvgTextStyle
    {
        double size{12.0};
        TextAnchor anchor{TextAnchor::Start};
        std::string colour{"#000000"};
        bool bold{false};
        double rotationDegrees{0.0};
        bool halo{false};
    };

    /// Builds one SVG document element by element. Coordinates are written with two decimals, so
    /// the same drawing gives the same bytes on every platform; text is XML-escaped. The document
    /// starts with a white background.
    class SvgWriter
    {
    public:
        /// Throws Error unless width and height are positive and finite.
        SvgWriter(double width, double height);

        double width() const { return width_; }
        double height() const { return height_; }

        void rect(double x, double y, double width, double height, const SvgStyle &style);
        void line(double x1, double y1, double x2, double y2, const SvgStyle &style);
        void polyline(const std::vector<SvgPoint> &points, const SvgStyle &style);
        void polygon(const std::vector<SvgPoint> &points, const SvgStyle &style);
        void circle(double cx, double cy, double radius, const SvgStyle &style);
        void text(double x, double y, const std::string &text, const SvgTextStyle &style = {});

        /// Later elements, until endGroup(), are clipped to this rectangle.
        void beginClippedGroup(double x, double y, double width, double height);
        /// Throws Error if no group is open.
        void endGroup();

        /// The complete document; throws Error if a group is still open.
        std::string document() const;

    private:
        double width_, height_;
        std::string body_;
        int openGroups_{0};
        int clipCount_{0};
    };

    /// `text` with &, <, >, " and ' replaced by XML entities.
    std::string xmlEscaped(const std::string &text);

    /// A colour of a diverging scale for t in [-1, 1] (clamped): blue at -1, near-white at 0, red
    /// at +1 (the ColorBrewer RdBu stops, interpolated in RGB). Throws Error for NaN.
    std::string divergingColour(double t);

    /// The i-th colour of a ten-colour qualitative palette (Tableau 10), repeating after ten.
    std::string categoricalColour(std::size_t index);

    /// One labelled position along a colour bar, t in [-1, 1] as for divergingColour.
    struct ColourBarTick
    {
        double t{0.0};
        std::string label;
    };

    /// A horizontal divergingColour bar from t = -1 (left) to +1 (right) in the rectangle, with
    /// tick marks and labels below it and `title` above it.
    void drawColourBar(SvgWriter &svg, double x, double y, double width, double height,
                       const std::vector<ColourBarTick> &ticks, const std::string &title);
} // namespace ompl_portfolio
