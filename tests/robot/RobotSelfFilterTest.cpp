// SPDX-License-Identifier: BSD-3-Clause
#include "RobotFiles.h"

#include "ompl_portfolio/core/Error.h"
#include "ompl_portfolio/robot/RobotSelfFilter.h"

#include <gtest/gtest.h>

using namespace ompl_portfolio;
using namespace ompl_portfolio::robot;

TEST(RobotSelfFilter, RemovesPointsOnAndNearTheLinksOnly)
{
    const test::ShippedRobot panda = test::loadShippedRobot("panda");
    const RobotModel &m = panda.model;
    const std::vector<double> q = panda.srdf.configuration(m, "ready", m.defaultConfiguration());
    const Eigen::Vector3d flange =
        m.forwardKinematics(q)[static_cast<std::size_t>(m.linkIndex("panda_link8"))].translation();
    DepthScan scan;
    // On the flange, 1 cm under the base (a pedestal's top), and 0.5 m from any link.
    scan.points = {flange, Eigen::Vector3d(0.0, 0.0, -0.01), Eigen::Vector3d(0.0, 0.0, -0.5),
                   flange + Eigen::Vector3d(0.0, 0.0, 0.5)};
    std::vector<DepthScan> scans{scan, scan};
    EXPECT_EQ(removeRobotPoints(scans, m, q, 0.03), 4u);
    for (const DepthScan &filtered : scans)
    {
        ASSERT_EQ(filtered.points.size(), 2u);
        EXPECT_EQ(filtered.points[0], Eigen::Vector3d(0.0, 0.0, -0.5));
        EXPECT_EQ(filtered.points[1], flange + Eigen::Vector3d(0.0, 0.0, 0.5));
    }
    // Without padding the point under the base stays.
    scans = {scan};
    EXPECT_EQ(removeRobotPoints(scans, m, q, 0.0), 1u);
    EXPECT_EQ(scans[0].points.size(), 3u);

    EXPECT_THROW(removeRobotPoints(scans, m, q, -0.01), Error);
    EXPECT_THROW(removeRobotPoints(scans, m, {0.0}, 0.03), Error);
}
