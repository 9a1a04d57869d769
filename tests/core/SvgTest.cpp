// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_portfolio/core/Svg.h"
#include "ompl_portfolio/core/Error.h"

#include "support/XmlCheck.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace ompl_portfolio;
using test::occurrences;
using test::xmlProblem;

TEST(XmlCheck, CatchesWhatItShould)
{
    // The checker itself, so that "well-formed" below means something.
    EXPECT_EQ(xmlProblem("<a><b x=\"1\"/>t &amp; u</a>"), "");
    EXPECT_NE(xmlProblem("<a><b></a>"), "");
    EXPECT_NE(xmlProblem("<a>1 < 2</a>"), "");
    EXPECT_NE(xmlProblem("<a>AT&T</a>"), "");
    EXPECT_NE(xmlProblem("<a x=1></a>"), "");
    EXPECT_NE(xmlProblem("<a x=\"1\" x=\"2\"></a>"), "");
    EXPECT_NE(xmlProblem("<a></a><b></b>"), "");
    EXPECT_NE(xmlProblem("<a>"), "");
}

TEST(SvgWriter, WellFormedDocumentWithEveryElement)
{
    SvgWriter svg(200, 100);
    svg.rect(1, 2, 30, 40, SvgStyle{"#ff0000", "#000000", 1.5, 0.5, "4 2"});
    svg.line(0, 0, 10, 10, SvgStyle{"none", "#00ff00", 1.0, 1.0, ""});
    svg.polyline({{0, 0}, {5, 5}, {10, 0}}, SvgStyle{"none", "#0000ff", 2.0, 1.0, ""});
    svg.polygon({{0, 0}, {5, 5}, {10, 0}}, SvgStyle{"#cccccc", "none", 1.0, 1.0, ""});
    svg.circle(50, 50, 3, SvgStyle{"#123456", "none", 1.0, 1.0, ""});
    svg.beginClippedGroup(0, 0, 100, 100);
    svg.text(10, 20, "R&D <fast> \"quoted\" 'x'",
             SvgTextStyle{12, TextAnchor::Middle, "#000000", true, -90, true});
    svg.endGroup();
    const std::string doc = svg.document();
    EXPECT_EQ(xmlProblem(doc), "") << doc;
    EXPECT_NE(doc.find("R&amp;D &lt;fast&gt; &quot;quoted&quot; &apos;x&apos;"), std::string::npos) << doc;
    EXPECT_NE(doc.find("viewBox=\"0 0 200.00 100.00\""), std::string::npos);
    EXPECT_NE(doc.find("<polyline points=\"0.00,0.00 5.00,5.00 10.00,0.00\""), std::string::npos) << doc;
    EXPECT_NE(doc.find("transform=\"rotate(-90.00 10.00 20.00)\""), std::string::npos) << doc;
    EXPECT_NE(doc.find("stroke-dasharray=\"4 2\""), std::string::npos);
    EXPECT_EQ(occurrences(doc, "<clipPath id=\"clip1\">"), 1U);
    EXPECT_EQ(occurrences(doc, "clip-path=\"url(#clip1)\""), 1U);
}

TEST(SvgWriter, CoordinatesAreByteStable)
{
    SvgWriter svg(10, 10);
    svg.circle(1.0 / 3.0, -0.001, 2.005, SvgStyle{});
    EXPECT_NE(svg.document().find("<circle cx=\"0.33\" cy=\"0.00\""), std::string::npos) << "no -0.00";
}

TEST(SvgWriter, RejectsBadSizesUnbalancedGroupsAndNonFiniteCoordinates)
{
    EXPECT_THROW(SvgWriter(0, 10), Error);
    EXPECT_THROW(SvgWriter(10, -1), Error);
    SvgWriter svg(10, 10);
    EXPECT_THROW(svg.endGroup(), Error);
    EXPECT_THROW(svg.circle(std::nan(""), 0, 1, SvgStyle{}), Error);
    svg.beginClippedGroup(0, 0, 5, 5);
    EXPECT_THROW(svg.document(), Error);
}

TEST(ColourScales, DivergingEndsAndMiddle)
{
    EXPECT_EQ(divergingColour(-1.0), "#2166ac");
    EXPECT_EQ(divergingColour(0.0), "#f7f7f7");
    EXPECT_EQ(divergingColour(1.0), "#b2182b");
    EXPECT_EQ(divergingColour(-7.0), "#2166ac") << "clamped";
    EXPECT_EQ(divergingColour(7.0), "#b2182b") << "clamped";
    // Halfway between the first two stops (33,102,172) and (146,197,222).
    EXPECT_EQ(divergingColour(-0.75), "#5a96c5");
    EXPECT_THROW(divergingColour(std::nan("")), Error);
    EXPECT_EQ(categoricalColour(0), categoricalColour(10));
    EXPECT_NE(categoricalColour(0), categoricalColour(1));
}

TEST(ColourBar, SegmentsTicksAndTitle)
{
    SvgWriter svg(300, 80);
    drawColourBar(svg, 10, 30, 200, 12, {{-1.0, "0.5x"}, {0.0, "1x"}, {1.0, "2x"}}, "ratio");
    const std::string doc = svg.document();
    EXPECT_EQ(xmlProblem(doc), "");
    EXPECT_EQ(occurrences(doc, "<rect"), 1U + 64U + 1U) << "background, segments, frame";
    EXPECT_NE(doc.find(">0.5x</text>"), std::string::npos);
    EXPECT_NE(doc.find(">ratio</text>"), std::string::npos);
    EXPECT_NE(doc.find("<text x=\"110.00\" y=\"57.00\""), std::string::npos) << "the 1x tick sits mid-bar";
}
