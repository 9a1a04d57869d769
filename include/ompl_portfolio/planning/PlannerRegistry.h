// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include "ompl_portfolio/core/Registry.h"

#include <ompl/base/Planner.h>

#include <functional>
#include <string>
#include <vector>

namespace ompl_portfolio
{
    /// Makes a planner, with its default parameters, for a space.
    using PlannerFactory = std::function<ompl::base::PlannerPtr(const ompl::base::SpaceInformationPtr &)>;

    /// Registry of geometric planners by their OMPL class name ("RRT", "RRTConnect", "TRRT",
    /// "LazyRRT", "EST", "KPIECE1", "PRM", ...). OMPL's own planners are registered on first use;
    /// plugins add more.
    Registry<PlannerFactory> &plannerFactories();

    /// The paper's portfolio, in its order: RRT, RRTConnect, TRRT, LazyRRT.
    const std::vector<std::string> &defaultPortfolio();

    /// The `children` parameter of a meta-planner (PortfolioPlanner, RacePlanner): comma-separated
    /// names from plannerFactories(), blanks around them ignored. Throws Error for an unknown name (listing
    /// the known ones), a name given twice, or `parent`, the meta-planner's own name.
    std::vector<std::string> childPlannerNames(const std::string &names, const std::string &parent);

    /// Names joined with "," (the inverse of childPlannerNames).
    std::string joinPlannerNames(const std::vector<std::string> &names);

    /// A new planner from plannerFactories() per name, for `si`, with OMPL's default parameters (as the
    /// labels were made); each gets `pdef` if it is set.
    std::vector<ompl::base::PlannerPtr> makePlanners(const std::vector<std::string> &names,
                                                     const ompl::base::SpaceInformationPtr &si,
                                                     const ompl::base::ProblemDefinitionPtr &pdef = nullptr);

    /// Clears every planner no one else holds, then empties the list. OMPL 1.5.2's LazyPRM and
    /// LazyPRMstar free their roadmap's states in clear() but not in their destructors, so a
    /// meta-planner or benchmark that just dropped them would leak every state they made.
    void releasePlanners(std::vector<ompl::base::PlannerPtr> &planners);
} // namespace ompl_portfolio
