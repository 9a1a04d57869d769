// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_portfolio/problems/Nav2dFamily.h"

#include "ompl_portfolio/problems/MeshExport.h"
#include "ompl_portfolio/problems/Nav2dSetup.h"

#include <ompl/base/spaces/SE2StateSpace.h>

#include <cstdio>

namespace ompl_portfolio
{
    namespace
    {
        /// The obstacles the block overlaps at an SE(2) state, e.g. "obstacle 0 (centre 0.45,
        /// 0.45, size 0.3 x 0.04)".
        std::string collisionsOf(const Nav2dProblem &problem, const ompl::base::State *state)
        {
            const auto *se2 = state->as<ompl::base::SE2StateSpace::StateType>();
            const OrientedBox2D block =
                problem.robotAt(PlanarPose{se2->getX(), se2->getY(), se2->getYaw()}).toOrientedBox();
            std::string hits;
            for (std::size_t i = 0; i < problem.obstacles.size(); ++i)
            {
                const PlanarBox &box = problem.obstacles[i];
                if (!block.intersects(box.toOrientedBox()))
                    continue;
                char text[160];
                std::snprintf(text, sizeof text, "obstacle %zu (centre %.6g, %.6g, size %.6g x %.6g)", i,
                              box.pose.x, box.pose.y, box.width, box.height);
                hits += (hits.empty() ? "" : ", ") + std::string(text);
            }
            return hits;
        }
    } // namespace

    PlanningContext Nav2dFamilyProblem::planningContext() const
    {
        const Nav2dPlanningContext context = makePlanningContext(problem_);
        const auto checker = context.checker;
        return PlanningContext{context.si, context.pdef, [checker] { return checker->checks(); },
                               [checker] { checker->resetChecks(); },
                               [problem = problem_](const ompl::base::State *state)
                               { return collisionsOf(problem, state); }};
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
