// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include "ompl_portfolio/problems/ArmFamily.h"

#include <string>

namespace ompl_portfolio
{
    /// An SVG of an arm problem in two projections, top (x right, y up) and side (x right, z
    /// up), at one scale: obstacles grey, the robot's collision shapes at the start green and at
    /// the goal purple (boxes and cylinders as the outline of their projected bounding box,
    /// spheres as circles), with a legend and the problem id. Byte-stable (SvgWriter).
    std::string armProblemSvg(const ArmFamilyProblem &problem);
} // namespace ompl_portfolio
