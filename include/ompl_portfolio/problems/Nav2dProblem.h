// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include "ompl_portfolio/geometry/OrientedBox2D.h"
#include "ompl_portfolio/scene/Scene.h"

#include <nlohmann/json_fwd.hpp>

#include <string>
#include <vector>

namespace ompl_portfolio
{
    /// A planar pose (x, y, theta) of the moving body.
    struct PlanarPose
    {
        double x{0.0};
        double y{0.0};
        double theta{0.0};
    };

    /// A rectangle given by its centre pose and its full side lengths.
    struct PlanarBox
    {
        PlanarPose pose;
        double width{0.0};  ///< along the box's local x axis
        double height{0.0}; ///< along the box's local y axis

        OrientedBox2D toOrientedBox() const;
    };

    /// A rigid rectangular block moving in SE(2) among rectangular obstacles: everything
    /// needed to rebuild the OMPL problem, plus where it came from.
    struct Nav2dProblem
    {
        std::string id;
        std::string family{"nav2d"};
        /// Bounds of the block's centre (the SE(2) state space's R^2 bounds).
        double xMin{0.0}, xMax{0.9}, yMin{0.0}, yMax{0.9};
        /// Block size: width along its local x axis, height along its local y axis.
        double robotWidth{0.1};
        double robotHeight{0.03};
        PlanarPose start;
        PlanarPose goal;
        std::vector<PlanarBox> obstacles;
        /// Generator name, seed and parameters as a JSON object (free-form per family).
        std::string generatorJson{"{}"};

        /// The block placed at a pose.
        PlanarBox robotAt(const PlanarPose &pose) const;
        /// True if the block at this pose overlaps no obstacle (bounds are not checked here).
        bool collisionFree(const PlanarPose &pose) const;
        /// The workspace scene: one object per obstacle plus the block at start and at goal.
        Scene scene() const;
    };

    /// Current version of the problem line format (docs/formats.md).
    inline constexpr const char *kProblemFormat = "ompl_portfolio.problem/1";

    /// One JSON object (a problem line) for this problem; keys in a fixed order, so equal
    /// problems serialise to identical bytes.
    std::string toJsonLine(const Nav2dProblem &problem);

    /// Parse one problem line; throws Error naming the field that is missing or wrong.
    Nav2dProblem problemFromJsonLine(const std::string &line);
} // namespace ompl_portfolio
