// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include "ompl_portfolio/problems/Nav2dProblem.h"
#include "ompl_portfolio/problems/RigidBodyProblem.h"

#include <string>

namespace ompl_portfolio
{
    /// Thickness (along z) of the extruded nav2d obstacles, centred at z = 0.
    inline constexpr double kNav2dWorldThickness = 0.1;
    /// Thickness of the extruded nav2d block: more than the world's, so a block whose footprint
    /// lies inside an obstacle's still crosses the obstacle's top and bottom faces (FCL meshes
    /// are surfaces; a body entirely inside another touches no triangle of it).
    inline constexpr double kNav2dRobotThickness = 0.2;

    /// Write a nav2d problem as meshes into `directory` (created if missing): `world.obj` (each
    /// obstacle rectangle extruded to kNav2dWorldThickness), `robot.obj` (the block, centred at
    /// its frame's origin, kNav2dRobotThickness thick) and `problem.cfg` (the OMPL.app [problem]
    /// section: SE(2), the problem's start, goal and bounds). Returns that problem with the
    /// meshes' full paths.
    RigidBodyProblem exportNav2dMeshes(const Nav2dProblem &problem, const std::string &directory);

    /// Write the fixed SE(3) "window room" scene into `directory` (same three files): a closed
    /// 4 x 2 x 2 room split at x = 2 by a wall with a 0.6 x 0.6 window in its middle, and a
    /// 0.8 x 0.2 x 0.2 box robot that starts at (1, 1, 1) turned 90 degrees about z - too long
    /// for the window that way - and must turn to pass it to the goal at (3, 1, 1).
    RigidBodyProblem exportWindowRoomMeshes(const std::string &directory);
} // namespace ompl_portfolio
