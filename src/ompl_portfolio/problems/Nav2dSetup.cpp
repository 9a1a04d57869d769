// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_portfolio/problems/Nav2dSetup.h"

#include <ompl/base/ScopedState.h>
#include <ompl/base/spaces/SE2StateSpace.h>

#include <cmath>

namespace ompl_portfolio
{
    BlockValidityChecker::BlockValidityChecker(const ompl::base::SpaceInformationPtr &si,
                                               const Nav2dProblem &problem)
        : ompl::base::StateValidityChecker(si),
          halfExtents_(0.5 * problem.robotWidth, 0.5 * problem.robotHeight)
    {
        for (const PlanarBox &box : problem.obstacles)
            obstacles_.push_back(box.toOrientedBox());
    }

    bool BlockValidityChecker::isValid(const ompl::base::State *state) const
    {
        checks_.fetch_add(1, std::memory_order_relaxed);
        if (!si_->satisfiesBounds(state))
            return false;
        const auto *se2 = state->as<ompl::base::SE2StateSpace::StateType>();
        const OrientedBox2D block({se2->getX(), se2->getY()}, se2->getYaw(), halfExtents_);
        for (const OrientedBox2D &obstacle : obstacles_)
            if (block.intersects(obstacle))
                return false;
        return true;
    }

    namespace
    {
        /// Problem lines hold headings in (-pi, pi], OMPL's SO(2) bounds are [-pi, pi): the one
        /// heading they disagree on, pi (e.g. the x mirror of 0), is OMPL's -pi. Every other value
        /// goes to OMPL exactly as written (one outside both ranges stays an invalid start).
        double omplHeading(double theta)
        {
            return theta == M_PI ? -M_PI : theta;
        }
    } // namespace

    Nav2dPlanningContext makePlanningContext(const Nav2dProblem &problem)
    {
        auto space = std::make_shared<ompl::base::SE2StateSpace>();
        ompl::base::RealVectorBounds bounds(2);
        bounds.setLow(0, problem.xMin);
        bounds.setHigh(0, problem.xMax);
        bounds.setLow(1, problem.yMin);
        bounds.setHigh(1, problem.yMax);
        space->setBounds(bounds);

        Nav2dPlanningContext context;
        context.si = std::make_shared<ompl::base::SpaceInformation>(space);
        context.checker = std::make_shared<BlockValidityChecker>(context.si, problem);
        context.si->setStateValidityChecker(context.checker);
        context.si->setStateValidityCheckingResolution(kNav2dMotionResolution / space->getMaximumExtent());
        context.si->setup();

        ompl::base::ScopedState<ompl::base::SE2StateSpace> start(space), goal(space);
        start->setXY(problem.start.x, problem.start.y);
        start->setYaw(omplHeading(problem.start.theta));
        goal->setXY(problem.goal.x, problem.goal.y);
        goal->setYaw(omplHeading(problem.goal.theta));
        context.pdef = std::make_shared<ompl::base::ProblemDefinition>(context.si);
        context.pdef->setStartAndGoalStates(start, goal);
        return context;
    }

    std::shared_ptr<RigidBodySceneProvider> makeNav2dSceneProvider(const Nav2dProblem &problem)
    {
        Scene scene = problem.scene();
        std::vector<WorkspaceObject> obstacles;
        for (WorkspaceObject &object : scene.objects)
            if (object.kind == ObjectKind::Obstacle)
                obstacles.push_back(std::move(object));
        WorkspaceObject block;
        block.extents = Eigen::Vector3d(problem.robotWidth, problem.robotHeight, 0.0);
        return std::make_shared<RigidBodySceneProvider>(false, scene.bounds, std::move(obstacles),
                                                        std::move(block));
    }
} // namespace ompl_portfolio
