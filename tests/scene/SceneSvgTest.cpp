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
    drawSceneFromAbove(svg, scene, 0, 0, 400, 400, drawing);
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
    drawSceneFromAbove(svg, twoObstacles().scene(), 10, 10, 280, 280);
    const std::string doc = svg.document();
    EXPECT_EQ(occurrences(doc, ">start</text>"), 1U);
    EXPECT_EQ(occurrences(doc, ">goal</text>"), 1U);
    EXPECT_EQ(occurrences(doc, "stroke-dasharray=\"4 3\""), 1U) << "the bounds of the body's centre";
}

TEST(SceneSvg, RejectsMismatchedStyles)
{
    SvgWriter svg(100, 100);
    Scene scene = twoObstacles().scene();
    SceneDrawing wrong;
    wrong.fills = {"#000000"};
    EXPECT_THROW(drawSceneFromAbove(svg, scene, 0, 0, 100, 100, wrong), Error);
    wrong = SceneDrawing{};
    wrong.labels = {"a", "b"};
    EXPECT_THROW(drawSceneFromAbove(svg, scene, 0, 0, 100, 100, wrong), Error);
}

TEST(SceneSvg, ThreeDimensionalScenesAreSeenFromAboveHighestLast)
{
    // A 1 x 0.5 x 2 box turned 90 degrees about x lies on its side: from above it covers 1 x 2.
    Scene scene;
    scene.dimension = 3;
    scene.bounds = Eigen::AlignedBox3d(Eigen::Vector3d(-2, -2, 0), Eigen::Vector3d(2, 2, 2));
    WorkspaceObject lying;
    lying.name = "lying";
    lying.pose.position = Eigen::Vector3d(0, 0, 1.5);
    lying.pose.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX()));
    lying.extents = Eigen::Vector3d(1.0, 0.5, 2.0);
    WorkspaceObject floor = lying;
    floor.name = "floor";
    floor.pose = Pose();
    floor.extents = Eigen::Vector3d(3.0, 3.0, 0.1);
    floor.kind = ObjectKind::InactiveLink;
    scene.objects = {lying, floor};
    SvgWriter svg(400, 400);
    SceneDrawing drawing;
    drawing.labels = {"high", "low"};
    drawSceneFromAbove(svg, scene, 0, 0, 400, 400, drawing);
    const std::string doc = svg.document();
    EXPECT_EQ(xmlProblem(doc), "") << doc;
    EXPECT_EQ(occurrences(doc, "<polygon"), 2U);
    EXPECT_EQ(occurrences(doc, "fill=\"#4e79a7\""), 1U) << "an inactive link";
    EXPECT_LT(doc.find(">low</text>"), doc.find(">high</text>")) << "the floor is drawn first";
    // The lying box's outline is a rectangle: 4 corners (coincident projected corners dropped).
    const std::size_t polygon = doc.rfind("<polygon");
    const std::string points = doc.substr(polygon, doc.find("/>", polygon) - polygon);
    EXPECT_EQ(occurrences(points, ","), 4U) << points;
}
