// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_portfolio/scene/SceneSvg.h"
#include "ompl_portfolio/core/Error.h"
#include "ompl_portfolio/problems/Nav2dProblem.h"

#include "support/XmlCheck.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace ompl_portfolio;
using test::occurrences;
using test::xmlProblem;

namespace
{
    Nav2dProblem twoObstacles()
    {
        Nav2dProblem p;
        p.id = "p";
        p.start = {0.2, 0.0, 0.0};
        p.goal = {0.7, 0.9, 0.5};
        p.obstacles.push_back(PlanarBox{PlanarPose{0.45, 0.2, 0.0}, 0.04, 0.4});
        p.obstacles.push_back(PlanarBox{PlanarPose{0.45, 0.8, 0.0}, 0.04, 0.2});
        return p;
    }
} // namespace

TEST(PlanarCorners, RotatedBox)
{
    WorkspaceObject o;
    o.pose = Pose::planar(1.0, 2.0, M_PI / 2);
    o.extents = Eigen::Vector3d(2.0, 1.0, 0.0);
    const std::vector<SvgPoint> c = planarCorners(o);
    ASSERT_EQ(c.size(), 4U);
    // Local (-1, -0.5) turned by 90 degrees is (0.5, -1).
    EXPECT_NEAR(c[0].x, 1.5, 1e-12);
    EXPECT_NEAR(c[0].y, 1.0, 1e-12);
    EXPECT_NEAR(c[2].x, 0.5, 1e-12);
    EXPECT_NEAR(c[2].y, 3.0, 1e-12);
}

TEST(SceneSvg, DrawsEveryObjectWithYUp)
{
    const Scene scene = twoObstacles().scene();
    SvgWriter svg(400, 400);
    SceneDrawing drawing;
    drawing.fills = {"", "#ff0000", "#0000ff", ""};
    drawing.labels = {"S", "0", "1", "G"};
    drawPlanarScene(svg, scene, 0, 0, 400, 400, drawing);
    const std::string doc = svg.document();
    EXPECT_EQ(xmlProblem(doc), "") << doc;
    EXPECT_EQ(occurrences(doc, "<polygon"), 4U);
    EXPECT_EQ(occurrences(doc, "fill=\"#ff0000\""), 1U);
    for (const char *label : {">S</text>", ">0</text>", ">1</text>", ">G</text>"})
        EXPECT_EQ(occurrences(doc, label), 1U) << label;
    // Obstacle 1 is higher in the workspace than obstacle 0, so it is higher (smaller y) in the SVG.
    const auto labelY = [&](const std::string &label)
    {
        const std::size_t end = doc.find(">" + label + "</text>");
        const std::size_t y = doc.rfind(" y=\"", end);
        return std::stod(doc.substr(y + 4));
    };
    EXPECT_LT(labelY("1"), labelY("0"));
    EXPECT_LT(labelY("G"), labelY("S"));
}

TEST(SceneSvg, DefaultLabelsStartAndGoal)
{
    SvgWriter svg(300, 300);
    drawPlanarScene(svg, twoObstacles().scene(), 10, 10, 280, 280);
    const std::string doc = svg.document();
    EXPECT_EQ(occurrences(doc, ">start</text>"), 1U);
    EXPECT_EQ(occurrences(doc, ">goal</text>"), 1U);
    EXPECT_EQ(occurrences(doc, "stroke-dasharray=\"4 3\""), 1U) << "the bounds of the body's centre";
}

TEST(SceneSvg, RejectsNonPlanarScenesAndMismatchedStyles)
{
    SvgWriter svg(100, 100);
    Scene scene = twoObstacles().scene();
    SceneDrawing wrong;
    wrong.fills = {"#000000"};
    EXPECT_THROW(drawPlanarScene(svg, scene, 0, 0, 100, 100, wrong), Error);
    wrong = SceneDrawing{};
    wrong.labels = {"a", "b"};
    EXPECT_THROW(drawPlanarScene(svg, scene, 0, 0, 100, 100, wrong), Error);
    scene.dimension = 3;
    EXPECT_THROW(drawPlanarScene(svg, scene, 0, 0, 100, 100), Error);
}
