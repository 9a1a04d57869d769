// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include "ompl_portfolio/scene/Scene.h"

#include <string>
#include <vector>

namespace ompl_portfolio
{
    /// Which hand-made features describe a scene: the planar narrow-gap set or the arm set.
    enum class FeatureSet
    {
        Planar,
        Arm
    };
    const char *toString(FeatureSet set);
    /// Arm for a scene with a robot (Scene::robot), Planar otherwise.
    FeatureSet featureSetOf(const Scene &scene);

    /// A handful of hand-made features of a scene, the inputs of the classical
    /// algorithm-selection baseline and of the applicability check.
    ///
    /// Planar: obstacle and barrier counts, the barriers between start and goal, the narrowest
    /// of their gaps relative to the block's thickness, their thickness, the start-goal
    /// distance, and how far the block is turned from horizontal at start and goal. Barriers are
    /// recovered from the scene as obstacles that share a centre x.
    ///
    /// Arm: obstacle count and volume within reach, how many obstacles lie near the end effector
    /// at start and goal and how close the nearest is, the joint-space distance (Euclidean and
    /// largest joint move), the end effector's travel, and the goal's height and reach. Throws
    /// Error if the scene has no goal joints (a goal that is not a state).
    std::vector<float> handMadeFeatures(const Scene &scene);
    /// Names of a set's features, in order.
    const std::vector<std::string> &handMadeFeatureNames(FeatureSet set);
    /// The set whose names are `names`; throws Error naming `origin` if none is.
    FeatureSet featureSetOfNames(const std::vector<std::string> &names, const std::string &origin);
} // namespace ompl_portfolio
