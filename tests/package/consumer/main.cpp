// SPDX-License-Identifier: BSD-3-Clause
// A downstream program: registers the scene of its problem and plans with the PortfolioPlanner
// exactly as it would with any OMPL planner. No model path: the library's own model is used.
#include <ompl_portfolio/planning/Nav2dSetup.h>
#include <ompl_portfolio/planning/PortfolioPlanner.h>
#include <ompl_portfolio/problems/Nav2dGenerator.h>
#include <ompl_portfolio/scene/RigidBodySceneProvider.h>

#include <cstdio>

int main()
{
    const ompl_portfolio::Nav2dProblem problem = ompl_portfolio::Nav2dGenerator().generate(1, 0);
    const ompl_portfolio::Nav2dPlanningContext context = ompl_portfolio::makePlanningContext(problem);
    ompl_portfolio::sceneProviders().add("workspace",
                                         ompl_portfolio::RigidBodySceneProvider::forProblem(problem));

    auto planner = std::make_shared<ompl_portfolio::PortfolioPlanner>(context.si);
    planner->setProblemDefinition(context.pdef);
    const ompl::base::PlannerStatus status = planner->solve(5.0);
    const auto &selection = planner->lastSelection();
    std::printf("%s %s by %s%s\n", problem.id.c_str(), status.asString().c_str(),
                selection.ranking.front().c_str(),
                selection.fallbackReason.empty() ? " (predicted)" : " (fallback)");
    return status == ompl::base::PlannerStatus::EXACT_SOLUTION && selection.fallbackReason.empty() ? 0 : 1;
}
