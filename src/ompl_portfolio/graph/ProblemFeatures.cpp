// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_portfolio/graph/ProblemFeatures.h"

#include "ompl_portfolio/core/Error.h"

#include <algorithm>
#include <cmath>
#include <map>

namespace ompl_portfolio
{
    const std::vector<std::string> &handMadeFeatureNames()
    {
        static const std::vector<std::string> names{
            "obstacles",           "barriers",          "barriers_crossed",    "narrowest_crossed_gap_ratio",
            "narrowest_gap_ratio", "crossed_thickness", "start_goal_distance", "start_goal_dx",
            "start_turn",          "goal_turn"};
        return names;
    }

    std::vector<float> handMadeFeatures(const Scene &scene)
    {
        const WorkspaceObject *start = nullptr, *goal = nullptr;
        std::map<double, std::vector<const WorkspaceObject *>> barriers; // by centre x
        std::size_t obstacles = 0;
        for (const WorkspaceObject &o : scene.objects)
        {
            if (o.kind == ObjectKind::StartPose)
                start = &o;
            else if (o.kind == ObjectKind::GoalPose)
                goal = &o;
            else if (o.kind == ObjectKind::Obstacle)
            {
                ++obstacles;
                barriers[o.pose.position.x()].push_back(&o);
            }
        }
        if (!start || !goal)
            throw Error("hand-made features need the moving body's start and goal in the scene");
        const double thickness = std::max(1e-9, std::min(start->extents.x(), start->extents.y()));
        const double lo = scene.bounds.min().y(), hi = scene.bounds.max().y();
        const double x0 = std::min(start->pose.position.x(), goal->pose.position.x());
        const double x1 = std::max(start->pose.position.x(), goal->pose.position.x());

        double narrowest = hi - lo, narrowestCrossed = hi - lo, crossedThickness = 0.0;
        int crossed = 0;
        for (const auto &[x, boxes] : barriers)
        {
            // The widest free interval of [lo, hi] left by this barrier's boxes is its gap.
            std::vector<std::pair<double, double>> spans;
            double width = 0.0;
            for (const WorkspaceObject *b : boxes)
            {
                spans.emplace_back(b->pose.position.y() - 0.5 * b->extents.y(),
                                   b->pose.position.y() + 0.5 * b->extents.y());
                width = std::max(width, b->extents.x());
            }
            std::sort(spans.begin(), spans.end());
            double gap = 0.0, free = lo;
            for (const auto &[a, b] : spans)
            {
                gap = std::max(gap, std::min(a, hi) - free);
                free = std::max(free, b);
            }
            gap = std::max(gap, hi - free);
            narrowest = std::min(narrowest, gap);
            if (x > x0 && x < x1)
            {
                ++crossed;
                narrowestCrossed = std::min(narrowestCrossed, gap);
                crossedThickness += width;
            }
        }
        auto turn = [](const WorkspaceObject &o) { return std::abs(std::sin(o.pose.yaw())); };
        return {static_cast<float>(obstacles),
                static_cast<float>(barriers.size()),
                static_cast<float>(crossed),
                static_cast<float>(narrowestCrossed / thickness),
                static_cast<float>(narrowest / thickness),
                static_cast<float>(crossedThickness),
                static_cast<float>((goal->pose.position - start->pose.position).norm()),
                static_cast<float>(x1 - x0),
                static_cast<float>(turn(*start)),
                static_cast<float>(turn(*goal))};
    }
} // namespace ompl_portfolio
