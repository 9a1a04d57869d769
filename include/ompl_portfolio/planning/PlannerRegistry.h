// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include "ompl_portfolio/core/Registry.h"

#include <ompl/base/Planner.h>

#include <functional>

namespace ompl_portfolio
{
    /// Makes a planner, with its default parameters, for a space.
    using PlannerFactory = std::function<ompl::base::PlannerPtr(const ompl::base::SpaceInformationPtr &)>;

    /// Registry of geometric planners by their OMPL class name ("RRT", "RRTConnect", "TRRT",
    /// "LazyRRT", "EST", "KPIECE1", "PRM", ...). OMPL's own planners are registered on first use;
    /// plugins add more.
    Registry<PlannerFactory> &planners();

    /// The paper's portfolio, in its order: RRT, RRTConnect, TRRT, LazyRRT.
    const std::vector<std::string> &defaultPortfolio();
} // namespace ompl_portfolio
