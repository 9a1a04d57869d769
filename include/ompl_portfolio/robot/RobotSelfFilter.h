// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include "ompl_portfolio/robot/RobotModel.h"
#include "ompl_portfolio/scene/DepthCamera.h"

#include <cstddef>
#include <vector>

namespace octomap
{
    class OcTree;
}

namespace ompl_portfolio::robot
{
    /// Padding of removeRobotPoints for arm scenes: 3 cm, the padding of MoveIt's depth self
    /// filter (`padding_offset`), more than one 2 cm voxel.
    inline constexpr double kDefaultSelfFilterPadding = 0.03;

    /// A robot's self filter: removes from every scan's `points` the points on or near the robot
    /// posed at `configuration` (one value per model joint), i.e. inside a link shape's bounding
    /// box (RobotCollisionChecker::localBounds) grown by `padding` on every side, as a robot
    /// removes itself from its depth images before they reach the octree. Besides the robot's own
    /// links this clears what it stands on within `padding`: without it the voxels of a mount
    /// reach up to one resolution beyond its surface and touch the base. The depth images are not
    /// changed. Returns the number of points removed; throws Error for a negative padding or a
    /// configuration of the wrong size.
    std::size_t removeRobotPoints(std::vector<DepthScan> &scans, const RobotModel &model,
                                  const std::vector<double> &configuration, double padding);

    /// The same self filter on a map that already holds the robot (an octree saved without one):
    /// every occupied voxel (pruned leaves expanded to the finest resolution) whose centre lies
    /// inside a link shape's bounding box grown by `padding`, with the robot posed at
    /// `configuration`, is set free (clamped to the tree's minimum log-odds). Returns the number
    /// of voxels cleared; errors as removeRobotPoints.
    std::size_t removeRobotVoxels(octomap::OcTree &tree, const RobotModel &model,
                                  const std::vector<double> &configuration, double padding);
} // namespace ompl_portfolio::robot
