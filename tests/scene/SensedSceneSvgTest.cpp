// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_portfolio/scene/SensedSceneSvg.h"
#include "ompl_portfolio/core/Error.h"

#include "support/XmlCheck.h"

#include <octomap/OcTree.h>

#include <gtest/gtest.h>

using namespace ompl_portfolio;
using test::occurrences;
using test::xmlProblem;

namespace
{
    WorkspaceObject box(double x, double y, double z, double size)
    {
        WorkspaceObject o;
        o.pose.position = Eigen::Vector3d(x, y, z);
        o.extents = Eigen::Vector3d::Constant(size);
        return o;
    }
} // namespace

TEST(SensedSceneSvg, DrawsVoxelRunsSegmentedAndTrueBoxesInBothViews)
{
    // Three occupied 10 cm voxels in a row along x at one height, one more above the first.
    SensedScene sensed;
    sensed.resolution = 0.1;
    sensed.octree = std::make_shared<octomap::OcTree>(0.1);
    for (const auto &[x, z] : {std::pair{0.05, 0.05}, {0.15, 0.05}, {0.25, 0.05}, {0.05, 0.15}})
        sensed.octree->updateNode(octomap::point3d(static_cast<float>(x), 0.05f, static_cast<float>(z)),
                                  true);
    sensed.obstacles = {box(0.15, 0.05, 0.1, 0.3)};
    const std::vector<WorkspaceObject> truth{box(0.15, 0.05, 0.1, 0.28), box(0.8, 0.05, 0.05, 0.1)};
    const std::string svg = sensedSceneSvg(truth, sensed, "two boxes");
    EXPECT_EQ(xmlProblem(svg), "");
    EXPECT_NE(svg.find(">two boxes</text>"), std::string::npos);
    EXPECT_EQ(occurrences(svg, "stroke-dasharray=\"4 3\""), 2U * 2U) << "each true box in each view";
    EXPECT_EQ(occurrences(svg, "<polygon"), 3U * 2U) << "true and segmented boxes in both views";
    // Voxel rectangles: from above the four voxels are one run of three squares (the fourth is
    // above the first); from the side a run of three and the one above: 1 + 2.
    EXPECT_EQ(occurrences(svg, "fill=\"#9ecae1\""), 3U) << svg;
    EXPECT_NE(svg.find(">light blue: 4 occupied voxels (10.0 cm);<"), std::string::npos);
    EXPECT_NE(svg.find(">coloured: the 1 segmented objects; dashed: the 2 true obstacles<"),
              std::string::npos);
    EXPECT_EQ(sensedSceneSvg(truth, sensed, "two boxes"), svg) << "byte-stable";

    SensedScene empty;
    empty.octree = std::make_shared<octomap::OcTree>(0.1);
    EXPECT_THROW(sensedSceneSvg({}, empty, "nothing"), Error);
}
