// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_portfolio/scene/SensedSceneSvg.h"

#include "ompl_portfolio/core/Error.h"
#include "ompl_portfolio/core/Svg.h"
#include "ompl_portfolio/scene/SceneSvg.h"

#include <octomap/OcTree.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <set>
#include <utility>

namespace ompl_portfolio
{
    namespace
    {
        struct Leaf
        {
            Eigen::Vector3d centre;
            double size;
        };

        /// One projection: workspace axes (a, b) drawn right and up from (left, top).
        struct Panel
        {
            int a, b;
            double left, top, width, height;
        };
    } // namespace

    std::string sensedSceneSvg(const std::vector<WorkspaceObject> &truth, const SensedScene &sensed,
                               const std::string &title)
    {
        std::vector<Leaf> leaves;
        if (sensed.octree)
            for (auto it = sensed.octree->begin_leafs(), end = sensed.octree->end_leafs(); it != end; ++it)
                if (sensed.octree->isNodeOccupied(*it))
                    leaves.push_back({Eigen::Vector3d(it.getX(), it.getY(), it.getZ()), it.getSize()});
        Eigen::AlignedBox3d extent;
        for (const Leaf &leaf : leaves)
        {
            extent.extend(leaf.centre - Eigen::Vector3d::Constant(0.5 * leaf.size));
            extent.extend(leaf.centre + Eigen::Vector3d::Constant(0.5 * leaf.size));
        }
        for (const std::vector<WorkspaceObject> *objects : {&truth, &sensed.obstacles})
            for (const WorkspaceObject &o : *objects)
            {
                const Eigen::Vector3d reach =
                    o.pose.orientation.toRotationMatrix().cwiseAbs() * (0.5 * o.extents);
                extent.extend(o.pose.position - reach);
                extent.extend(o.pose.position + reach);
            }
        if (extent.isEmpty() || !(extent.sizes().maxCoeff() > 0.0))
            throw Error("sensed scene picture '" + title +
                        "': nothing to draw (no occupied voxel, no object)");

        const double margin = 20.0, panelSize = 360.0, header = 34.0, footer = 40.0;
        const Eigen::Vector3d size = extent.sizes();
        const double scale = panelSize / size.maxCoeff();
        const Panel top{0, 1, margin, header, size.x() * scale, size.y() * scale};
        const Panel side{0, 2, 2 * margin + top.width, header, size.x() * scale, size.z() * scale};
        const double height = header + std::max(top.height, side.height);
        SvgWriter svg(3 * margin + top.width + side.width, height + footer);
        svg.text(margin, 16, title, SvgTextStyle{12.0, TextAnchor::Start, "#000000", true, 0.0, false});
        svg.text(top.left, 30, "top (x right, y up)", SvgTextStyle{10.0});
        svg.text(side.left, 30, "side (x right, z up)", SvgTextStyle{10.0});

        const double cell = sensed.resolution > 0.0 ? sensed.resolution : 0.01 * size.maxCoeff();
        for (const Panel *panel : {&top, &side})
        {
            const auto map = [&](double u, double v) -> SvgPoint
            {
                return {panel->left + (u - extent.min()[panel->a]) * scale,
                        panel->top + panel->height - (v - extent.min()[panel->b]) * scale};
            };
            svg.rect(panel->left, panel->top, panel->width, panel->height,
                     SvgStyle{"#fbfbfb", "#cccccc", 0.5, 1.0, ""});
            // Voxel squares on a grid of the octree's resolution (a pruned leaf covers several),
            // one per projected square, runs along the first axis merged: rows (v) of columns (u).
            std::set<std::pair<std::int64_t, std::int64_t>> squares; // (row, column)
            for (const Leaf &leaf : leaves)
            {
                const auto first = [&](int axis)
                {
                    return static_cast<std::int64_t>(
                        std::floor((leaf.centre[axis] - 0.5 * leaf.size - extent.min()[axis]) / cell + 0.5));
                };
                const auto count = std::max<std::int64_t>(1, std::llround(leaf.size / cell));
                for (std::int64_t j = 0; j < count; ++j)
                    for (std::int64_t i = 0; i < count; ++i)
                        squares.insert({first(panel->b) + j, first(panel->a) + i});
            }
            for (auto it = squares.begin(); it != squares.end();)
            {
                auto run = it;
                std::int64_t length = 1;
                while (std::next(run) != squares.end() && std::next(run)->first == it->first &&
                       std::next(run)->second == it->second + length)
                {
                    ++run;
                    ++length;
                }
                const SvgPoint low = map(extent.min()[panel->a] + cell * static_cast<double>(it->second),
                                         extent.min()[panel->b] + cell * static_cast<double>(it->first + 1));
                svg.rect(low.x, low.y, cell * scale * static_cast<double>(length), cell * scale,
                         // A hairline of the fill colour closes the anti-aliasing seams between rows.
                         SvgStyle{"#9ecae1", "#9ecae1", 0.4, 1.0, ""});
                it = std::next(run);
            }
            const auto outline = [&](const WorkspaceObject &o, const SvgStyle &style)
            {
                std::vector<SvgPoint> points;
                for (const SvgPoint &p : projectedOutline(o, panel->a, panel->b))
                    points.push_back(map(p.x, p.y));
                svg.polygon(points, style);
            };
            for (const WorkspaceObject &o : truth)
                outline(o, SvgStyle{"none", "#555555", 1.0, 1.0, "4 3"});
            for (std::size_t k = 0; k < sensed.obstacles.size(); ++k)
                outline(sensed.obstacles[k], SvgStyle{"none", categoricalColour(k), 1.6, 1.0, ""});
        }
        char voxels[128];
        std::snprintf(voxels, sizeof voxels, "light blue: %zu occupied voxels (%.1f cm);", leaves.size(),
                      100.0 * sensed.resolution);
        svg.text(margin, height + 16.0, voxels, SvgTextStyle{10.0});
        svg.text(margin, height + 30.0,
                 "coloured: the " + std::to_string(sensed.obstacles.size()) +
                     " segmented objects; dashed: the " + std::to_string(truth.size()) + " true obstacles",
                 SvgTextStyle{10.0});
        return svg.document();
    }
} // namespace ompl_portfolio
