// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_portfolio/scene/RigidBodySceneProvider.h"

#include "ompl_portfolio/core/Error.h"

#include <ompl/base/goals/GoalState.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/base/spaces/SE3StateSpace.h>

namespace ompl_portfolio
{
    namespace
    {
        Pose poseOf(const ompl::base::StateSpace &space, const ompl::base::State *state, int dimension)
        {
            if (dimension == 2)
            {
                if (dynamic_cast<const ompl::base::SE2StateSpace *>(&space) == nullptr)
                    throw Error("a planar scene needs an SE(2) state space, not '" + space.getName() + "'");
                const auto *s = state->as<ompl::base::SE2StateSpace::StateType>();
                return Pose::planar(s->getX(), s->getY(), s->getYaw());
            }
            if (dynamic_cast<const ompl::base::SE3StateSpace *>(&space) == nullptr)
                throw Error("a spatial scene needs an SE(3) state space, not '" + space.getName() + "'");
            const auto *s = state->as<ompl::base::SE3StateSpace::StateType>();
            const auto &q = s->rotation();
            Pose pose;
            pose.position = Eigen::Vector3d(s->getX(), s->getY(), s->getZ());
            pose.orientation = Eigen::Quaterniond(q.w, q.x, q.y, q.z).normalized();
            return pose;
        }
    } // namespace

    RigidBodySceneProvider::RigidBodySceneProvider(Scene world, const Eigen::Vector3d &bodyExtents)
        : world_(std::move(world)), bodyExtents_(bodyExtents)
    {
        if (world_.dimension != 2 && world_.dimension != 3)
            throw Error("scene dimension must be 2 or 3, not " + std::to_string(world_.dimension));
    }

    std::shared_ptr<RigidBodySceneProvider> RigidBodySceneProvider::forProblem(const Nav2dProblem &problem)
    {
        Scene world = problem.scene();
        std::vector<WorkspaceObject> obstacles;
        for (WorkspaceObject &object : world.objects)
            if (object.kind == ObjectKind::Obstacle)
                obstacles.push_back(std::move(object));
        world.objects = std::move(obstacles);
        return std::make_shared<RigidBodySceneProvider>(
            std::move(world), Eigen::Vector3d(problem.robotWidth, problem.robotHeight, 0.0));
    }

    Scene RigidBodySceneProvider::sceneFor(const ompl::base::ProblemDefinition &pdef) const
    {
        if (pdef.getStartStateCount() == 0)
            throw Error("the problem has no start state");
        const auto *goal = dynamic_cast<const ompl::base::GoalState *>(pdef.getGoal().get());
        if (goal == nullptr || goal->getState() == nullptr)
            throw Error("the problem's goal is not a single state (ompl::base::GoalState)");
        const ompl::base::StateSpace &space = *pdef.getSpaceInformation()->getStateSpace();

        auto body = [&](const char *name, ObjectKind kind, const ompl::base::State *state)
        {
            WorkspaceObject object;
            object.name = name;
            object.kind = kind;
            object.pose = poseOf(space, state, world_.dimension);
            object.extents = bodyExtents_;
            object.shape = ShapeKind::Box;
            return object;
        };

        // Same order as Nav2dProblem::scene(): start, obstacles, goal.
        Scene scene;
        scene.dimension = world_.dimension;
        scene.bounds = world_.bounds;
        scene.objects.reserve(world_.objects.size() + 2);
        scene.objects.push_back(body("start", ObjectKind::StartPose, pdef.getStartState(0)));
        scene.objects.insert(scene.objects.end(), world_.objects.begin(), world_.objects.end());
        scene.objects.push_back(body("goal", ObjectKind::GoalPose, goal->getState()));
        return scene;
    }
} // namespace ompl_portfolio
