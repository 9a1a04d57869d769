// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_portfolio/problems/Nav2dFamily.h"

#include "ompl_portfolio/problems/MeshExport.h"
#include "ompl_portfolio/problems/Nav2dSetup.h"

namespace ompl_portfolio
{
    PlanningContext Nav2dFamilyProblem::planningContext() const
    {
        const Nav2dPlanningContext context = makePlanningContext(problem_);
        const auto checker = context.checker;
        return PlanningContext{context.si, context.pdef, [checker] { return checker->checks(); },
                               [checker] { checker->resetChecks(); }};
    }

    SceneProviderPtr Nav2dFamilyProblem::sceneProvider() const
    {
        return makeNav2dSceneProvider(problem_);
    }

    std::string Nav2dFamilyProblem::toJsonLine() const
    {
        return ompl_portfolio::toJsonLine(problem_);
    }

    std::optional<RigidBodyProblem> Nav2dFamilyProblem::exportMeshes(const std::string &directory) const
    {
        return exportNav2dMeshes(problem_, directory);
    }

    ProblemPtr makeNav2dFamilyProblem(Nav2dProblem problem)
    {
        return std::make_shared<Nav2dFamilyProblem>(std::move(problem));
    }

    const Nav2dProblem *asNav2d(const Problem &problem)
    {
        const auto *nav2d = dynamic_cast<const Nav2dFamilyProblem *>(&problem);
        return nav2d ? &nav2d->nav2d() : nullptr;
    }
} // namespace ompl_portfolio
