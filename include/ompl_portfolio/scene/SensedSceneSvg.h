// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include "ompl_portfolio/scene/Scene.h"
#include "ompl_portfolio/scene/SensedScene.h"

#include <string>
#include <vector>

namespace ompl_portfolio
{
    /// An SVG of a sensed scene in two projections at one scale, top (x right, y up) and side
    /// (x right, z up): the octree's occupied voxels as light blue squares (voxels that project
    /// onto the same square drawn once, runs along x merged into one rectangle), the segmented
    /// objects' boxes as outlines of one colour each, and the true obstacles `truth` as dashed
    /// grey outlines, under `title` and above a legend with the counts. Byte-stable (SvgWriter).
    /// Throws Error when there is nothing to draw (no occupied voxel and no object).
    std::string sensedSceneSvg(const std::vector<WorkspaceObject> &truth, const SensedScene &sensed,
                               const std::string &title);
} // namespace ompl_portfolio
