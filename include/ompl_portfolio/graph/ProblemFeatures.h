// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include "ompl_portfolio/scene/Scene.h"

#include <string>
#include <vector>

namespace ompl_portfolio
{
    /// A handful of hand-made features of a planar narrow-gap scene, the inputs of the classical
    /// algorithm-selection baseline: obstacle and barrier counts, the barriers between start and
    /// goal, the narrowest of their gaps relative to the block's thickness, their thickness, the
    /// start-goal distance, and how far the block is turned from horizontal at start and goal.
    /// Barriers are recovered from the scene as obstacles that share a centre x.
    std::vector<float> handMadeFeatures(const Scene &scene);

    /// Names of the features, in order.
    const std::vector<std::string> &handMadeFeatureNames();
} // namespace ompl_portfolio
