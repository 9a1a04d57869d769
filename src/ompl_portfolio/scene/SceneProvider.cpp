// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_portfolio/scene/SceneProvider.h"

namespace ompl_portfolio
{
    Registry<SceneProviderPtr> &sceneProviders()
    {
        static Registry<SceneProviderPtr> registry("scene provider");
        return registry;
    }
} // namespace ompl_portfolio
