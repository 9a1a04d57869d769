// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include "ompl_portfolio/core/Registry.h"
#include "ompl_portfolio/scene/Scene.h"

#include <ompl/base/ProblemDefinition.h>

#include <memory>

namespace ompl_portfolio
{
    /// Tells a planner what its workspace looks like. The provider knows the world (obstacles
    /// from a problem file, meshes, an OctoMap) and the robot, so it also turns the problem's
    /// start and goal states into workspace objects (the moving body's start/goal poses, or an
    /// arm's link poses).
    class SceneProvider
    {
    public:
        virtual ~SceneProvider() = default;

        /// The scene for this problem: static objects plus the objects derived from its start
        /// and goal. Throws Error if the problem does not fit the provider (e.g. wrong space).
        virtual Scene sceneFor(const ompl::base::ProblemDefinition &pdef) const = 0;
    };

    using SceneProviderPtr = std::shared_ptr<const SceneProvider>;

    /// The process-wide registry of scene providers by name.
    Registry<SceneProviderPtr> &sceneProviders();
} // namespace ompl_portfolio
