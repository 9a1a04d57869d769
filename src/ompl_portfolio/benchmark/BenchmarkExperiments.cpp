// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_portfolio/benchmark/BenchmarkExperiments.h"

#include "ompl_portfolio/planning/Nav2dSetup.h"
#include "ompl_portfolio/scene/RigidBodySceneProvider.h"

namespace ompl_portfolio
{
    BenchmarkExperiment nav2dExperiment(const Nav2dProblem &problem)
    {
        const Nav2dPlanningContext context = makePlanningContext(problem);
        BenchmarkExperiment experiment;
        experiment.name = problem.id;
        experiment.setup = std::make_shared<ompl::geometric::SimpleSetup>(context.si);
        // SimpleSetup owns its problem definition: give it the context's start and goal.
        experiment.setup->getProblemDefinition()->addStartState(context.pdef->getStartState(0));
        experiment.setup->setGoal(context.pdef->getGoal());
        experiment.scene = RigidBodySceneProvider::forProblem(problem);
        experiment.takeValidityChecks = [checker = context.checker]
        {
            const std::uint64_t checks = checker->checks();
            checker->resetChecks();
            return checks;
        };
        experiment.properties["problem_id"] = problem.id;
        experiment.properties["family"] = problem.family;
        return experiment;
    }
} // namespace ompl_portfolio
