// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_portfolio/scene/OccupancyGrid.h"

#include "ompl_portfolio/core/Error.h"
#include "ompl_portfolio/geometry/OrientedBox2D.h"

#include <algorithm>
#include <cmath>

namespace ompl_portfolio
{
    std::vector<float> occupancyGrid(const Scene &scene, const GridOptions &options)
    {
        const int resolution = options.resolution, samples = options.samples;
        if (resolution < 1 || samples < 1)
            throw Error("occupancy grid: the resolution and the samples per cell must be positive");
        if (scene.dimension != 2)
            throw Error("occupancy grid: only planar scenes can be rasterised");
        std::vector<OrientedBox2D> boxes;
        for (const WorkspaceObject &o : scene.objects)
        {
            if (o.kind != ObjectKind::Obstacle)
                continue;
            if (o.shape != ShapeKind::Box)
                throw Error("occupancy grid: obstacle '" + o.name + "' is not a box");
            boxes.emplace_back(o.pose.position.head<2>(), o.pose.yaw(), 0.5 * o.extents.head<2>());
        }
        const Eigen::Vector2d lo = scene.bounds.min().head<2>(), size = scene.bounds.sizes().head<2>();
        std::vector<float> grid(static_cast<std::size_t>(resolution) * static_cast<std::size_t>(resolution),
                                0.0f);
        const int points = resolution * samples; // sample points per axis
        for (int sj = 0; sj < points; ++sj)
            for (int si = 0; si < points; ++si)
            {
                const Eigen::Vector2d point(lo.x() + (si + 0.5) * size.x() / points,
                                            lo.y() + (sj + 0.5) * size.y() / points);
                if (std::any_of(boxes.begin(), boxes.end(),
                                [&point](const OrientedBox2D &box) { return box.contains(point); }))
                    grid[static_cast<std::size_t>(sj / samples) * static_cast<std::size_t>(resolution) +
                         static_cast<std::size_t>(si / samples)] += 1.0f;
            }
        const float perCell = static_cast<float>(samples * samples);
        for (float &cell : grid)
            cell /= perCell;
        return grid;
    }

    std::array<float, 6> normalisedStartGoal(const Scene &scene)
    {
        const WorkspaceObject *start = nullptr, *goal = nullptr;
        for (const WorkspaceObject &o : scene.objects)
        {
            if (o.kind == ObjectKind::StartPose)
                start = &o;
            else if (o.kind == ObjectKind::GoalPose)
                goal = &o;
        }
        if (!start || !goal)
            throw Error("start/goal inputs need the moving body's start and goal in the scene");
        const Eigen::Vector3d lo = scene.bounds.min(), size = scene.bounds.sizes();
        auto unit = [](double value, double from, double extent)
        { return static_cast<float>(extent > 0 ? 2.0 * (value - from) / extent - 1.0 : 0.0); };
        std::array<float, 6> inputs{};
        int k = 0;
        for (const WorkspaceObject *o : {start, goal})
        {
            inputs[static_cast<std::size_t>(k++)] = unit(o->pose.position.x(), lo.x(), size.x());
            inputs[static_cast<std::size_t>(k++)] = unit(o->pose.position.y(), lo.y(), size.y());
            inputs[static_cast<std::size_t>(k++)] = static_cast<float>(o->pose.yaw() / M_PI);
        }
        return inputs;
    }
} // namespace ompl_portfolio
