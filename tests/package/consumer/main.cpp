// SPDX-License-Identifier: BSD-3-Clause
// Generates a problem and plans it with RRTConnect through the installed library.
#include <ompl_portfolio/planning/Nav2dSetup.h>
#include <ompl_portfolio/planning/PlannerRegistry.h>
#include <ompl_portfolio/problems/Nav2dGenerator.h>

#include <ompl/base/PlannerTerminationCondition.h>

#include <cstdio>

int main()
{
    const ompl_portfolio::Nav2dProblem problem = ompl_portfolio::Nav2dGenerator().generate(1, 0);
    const ompl_portfolio::Nav2dPlanningContext context = ompl_portfolio::makePlanningContext(problem);
    auto planner = ompl_portfolio::planners().get("RRTConnect")(context.si);
    planner->setProblemDefinition(context.pdef);
    const auto status = planner->solve(ompl::base::timedPlannerTerminationCondition(5.0));
    std::printf("%s %s\n", problem.id.c_str(), status.asString().c_str());
    return status == ompl::base::PlannerStatus::EXACT_SOLUTION ? 0 : 1;
}
