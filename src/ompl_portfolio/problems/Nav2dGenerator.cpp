// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_portfolio/problems/Nav2dGenerator.h"

#include "ompl_portfolio/core/Error.h"
#include "ompl_portfolio/core/SplitMix64.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace ompl_portfolio
{
    namespace
    {
        struct Barrier
        {
            double x, thickness, gapCenter, gapWidth;
        };

        constexpr int kMaxAttempts = 1000;
    } // namespace

    Nav2dGenerator::Nav2dGenerator(Nav2dParameters parameters) : parameters_(parameters)
    {
        const Nav2dParameters &p = parameters_;
        if (!(p.workspace > 0 && p.robotWidth > 0 && p.robotHeight > 0 && p.minBarriers >= 0 &&
              p.maxBarriers >= p.minBarriers && p.barrierThicknessMin > 0 &&
              p.barrierThicknessMax >= p.barrierThicknessMin && p.gapWidthMin > 0 &&
              p.gapWidthMax >= p.gapWidthMin && p.gapWidthMax < p.workspace && p.uncontrolledFraction >= 0 &&
              p.uncontrolledFraction <= 1 && p.uncontrolledGapWidthMin > 0 &&
              2 * p.barrierXMargin < p.workspace))
            throw Error("nav2d generator: inconsistent parameters");
    }

    Nav2dProblem Nav2dGenerator::generate(std::uint64_t seed, std::uint64_t index) const
    {
        const Nav2dParameters &p = parameters_;
        // One independent stream per (seed, index): problem i never depends on problems < i.
        SplitMix64 rng(SplitMix64(seed ^ 0x6e61763264ULL).next() + 0x9e3779b97f4a7c15ULL * (index + 1));
        // Barriers reach past the rows the block's centre can occupy by the block's half
        // diagonal, so the block cannot slip around an end: they "stretch the entire height".
        const double overhang = 0.5 * std::hypot(p.robotWidth, p.robotHeight) + 0.01;

        for (int attempt = 0; attempt < kMaxAttempts; ++attempt)
        {
            const bool controlled = rng.unit() >= p.uncontrolledFraction;
            const int count = rng.integer(p.minBarriers, p.maxBarriers);

            std::vector<Barrier> barriers;
            for (int tries = 0; tries < kMaxAttempts && static_cast<int>(barriers.size()) < count; ++tries)
            {
                const double x = rng.uniform(p.barrierXMargin, p.workspace - p.barrierXMargin);
                const bool spaced =
                    std::all_of(barriers.begin(), barriers.end(),
                                [&](const Barrier &b) { return std::abs(b.x - x) >= p.minBarrierSpacing; });
                if (controlled && !spaced)
                    continue;
                Barrier b;
                b.x = x;
                b.thickness = rng.uniform(p.barrierThicknessMin, p.barrierThicknessMax);
                b.gapWidth =
                    rng.uniform(controlled ? p.gapWidthMin : p.uncontrolledGapWidthMin, p.gapWidthMax);
                b.gapCenter = rng.uniform(0.5 * b.gapWidth, p.workspace - 0.5 * b.gapWidth);
                barriers.push_back(b);
            }
            if (static_cast<int>(barriers.size()) < count)
                continue;
            std::sort(barriers.begin(), barriers.end(),
                      [](const Barrier &a, const Barrier &b) { return a.x < b.x; });

            Nav2dProblem problem;
            char id[64];
            std::snprintf(id, sizeof id, "nav2d-s%llu-%06llu", static_cast<unsigned long long>(seed),
                          static_cast<unsigned long long>(index));
            problem.id = id;
            problem.family = "nav2d";
            problem.xMin = problem.yMin = 0.0;
            problem.xMax = problem.yMax = p.workspace;
            problem.robotWidth = p.robotWidth;
            problem.robotHeight = p.robotHeight;
            for (const Barrier &b : barriers)
            {
                const double bottom = -overhang, top = p.workspace + overhang;
                const double gapLow = b.gapCenter - 0.5 * b.gapWidth,
                             gapHigh = b.gapCenter + 0.5 * b.gapWidth;
                if (gapLow > bottom)
                    problem.obstacles.push_back(
                        {{b.x, 0.5 * (bottom + gapLow), 0.0}, b.thickness, gapLow - bottom});
                if (top > gapHigh)
                    problem.obstacles.push_back(
                        {{b.x, 0.5 * (gapHigh + top), 0.0}, b.thickness, top - gapHigh});
            }

            auto placeBlock = [&](double y, PlanarPose &pose)
            {
                for (int tries = 0; tries < kMaxAttempts; ++tries)
                {
                    pose = PlanarPose{rng.uniform(0.0, p.workspace), y, rng.angle()};
                    if (problem.collisionFree(pose))
                        return true;
                }
                return false;
            };
            if (!placeBlock(0.0, problem.start) || !placeBlock(p.workspace, problem.goal))
                continue;

            nlohmann::ordered_json g;
            g["name"] = "nav2d";
            g["seed"] = seed;
            g["index"] = index;
            g["controlled"] = controlled;
            nlohmann::ordered_json bj = nlohmann::ordered_json::array();
            for (const Barrier &b : barriers)
                bj.push_back({{"x", b.x},
                              {"thickness", b.thickness},
                              {"gap_center", b.gapCenter},
                              {"gap_width", b.gapWidth}});
            g["barriers"] = bj;
            g["parameters"] = {{"workspace", p.workspace},
                               {"robot_width", p.robotWidth},
                               {"robot_height", p.robotHeight},
                               {"min_barriers", p.minBarriers},
                               {"max_barriers", p.maxBarriers},
                               {"barrier_thickness_min", p.barrierThicknessMin},
                               {"barrier_thickness_max", p.barrierThicknessMax},
                               {"gap_width_min", p.gapWidthMin},
                               {"gap_width_max", p.gapWidthMax},
                               {"barrier_x_margin", p.barrierXMargin},
                               {"min_barrier_spacing", p.minBarrierSpacing},
                               {"uncontrolled_fraction", p.uncontrolledFraction},
                               {"uncontrolled_gap_width_min", p.uncontrolledGapWidthMin}};
            problem.generatorJson = g.dump();
            return problem;
        }
        throw Error("nav2d generator: no valid placement for problem " + std::to_string(index) + " of seed " +
                    std::to_string(seed) + " after " + std::to_string(kMaxAttempts) + " attempts");
    }
} // namespace ompl_portfolio
