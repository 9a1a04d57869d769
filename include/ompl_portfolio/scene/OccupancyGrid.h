// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include "ompl_portfolio/scene/Scene.h"

#include <array>
#include <vector>

namespace ompl_portfolio
{
    /// How a scene is rasterised (defaults: 32 x 32 cells, 4 x 4 samples per cell).
    struct GridOptions
    {
        int resolution{32}; ///< cells per side
        int samples{4};     ///< sample points per cell and axis

        bool operator==(const GridOptions &other) const
        {
            return resolution == other.resolution && samples == other.samples;
        }
    };

    /// The obstacles of a planar scene rasterised over its workspace bounds into `resolution` x
    /// `resolution` cells. Each cell holds the fraction of its `samples` x `samples` sample points
    /// (the centres of a regular sub-grid) that lie inside (or on the edge of) any obstacle box:
    /// `samples` = 1 is the plain rule "1 if the cell's centre is in an obstacle"; more samples
    /// keep obstacles thinner than a cell visible (nav2d barriers are 0.02-0.05 thick, a cell of
    /// 32 over 0.9 is 0.028) and show partly open cells in narrow gaps.
    /// Cell (i, j) is column i along x and row j along y, spanning
    /// [min.x + i * dx, min.x + (i + 1) * dx] x [min.y + j * dy, ...]; its value is at index
    /// j * resolution + i. Throws Error for a non-planar scene or a non-box obstacle.
    std::vector<float> occupancyGrid(const Scene &scene, const GridOptions &options);

    /// The moving body's start and goal poses normalised for a network: x and y mapped from the
    /// workspace bounds to [-1, 1], theta (in (-pi, pi]) divided by pi; order start x, y, theta,
    /// goal x, y, theta. Throws Error if the scene lacks a start or a goal.
    std::array<float, 6> normalisedStartGoal(const Scene &scene);
} // namespace ompl_portfolio
