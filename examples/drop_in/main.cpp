// SPDX-License-Identifier: BSD-3-Clause
// A plain OMPL program that plans with the PortfolioPlanner exactly as with any OMPL planner:
// SimpleSetup, setPlanner, solve. It registers a scene provider that tells the planner where the
// obstacles are; the runtime model is the one compiled into the library. Built against the
// installed package by `scripts/test` (ctest PackageConsumer).
#include <ompl_portfolio/problems/Nav2dSetup.h>
#include <ompl_portfolio/planning/PortfolioPlanner.h>
#include <ompl_portfolio/problems/Nav2dGenerator.h>
#include <ompl_portfolio/scene/RigidBodySceneProvider.h>

#include <ompl/geometric/SimpleSetup.h>

#include <cstdio>

int main()
{
    // Any SE(2) problem with a box workspace; here one of the library's generated problems.
    const ompl_portfolio::Nav2dProblem problem = ompl_portfolio::Nav2dGenerator().generate(1, 0);
    const ompl_portfolio::Nav2dPlanningContext context = ompl_portfolio::makePlanningContext(problem);
    ompl_portfolio::sceneProviders().add("workspace",
                                         ompl_portfolio::RigidBodySceneProvider::forProblem(problem));

    ompl::geometric::SimpleSetup setup(context.si);
    setup.getProblemDefinition()->addStartState(context.pdef->getStartState(0));
    setup.setGoal(context.pdef->getGoal());
    setup.setPlanner(std::make_shared<ompl_portfolio::PortfolioPlanner>(setup.getSpaceInformation()));

    const ompl::base::PlannerStatus status = setup.solve(5.0);
    const auto &portfolio = *setup.getPlanner()->as<ompl_portfolio::PortfolioPlanner>();
    const auto &selection = portfolio.lastSelection();
    std::printf("%s %s by %s%s\n", problem.id.c_str(), status.asString().c_str(),
                selection.ranking.front().c_str(),
                selection.fallbackReason.empty() ? " (predicted)" : " (fallback)");
    return status == ompl::base::PlannerStatus::EXACT_SOLUTION && selection.fallbackReason.empty() ? 0 : 1;
}
