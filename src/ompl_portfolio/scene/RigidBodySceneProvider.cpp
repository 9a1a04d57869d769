// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_portfolio/scene/RigidBodySceneProvider.h"

#include "ompl_portfolio/core/Error.h"

#include <ompl/base/goals/GoalState.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/base/spaces/SE3StateSpace.h>

namespace ompl_portfolio
{
    Eigen::Isometry3d rigidBodyPose(const ompl::base::State *state, bool se3)
    {
        Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
        if (se3)
        {
            const auto *s = state->as<ompl::base::SE3StateSpace::StateType>();
            const auto &r = s->rotation();
            pose.linear() = Eigen::Quaterniond(r.w, r.x, r.y, r.z).normalized().toRotationMatrix();
            pose.translation() = Eigen::Vector3d(s->getX(), s->getY(), s->getZ());
        }
        else
        {
            const auto *s = state->as<ompl::base::SE2StateSpace::StateType>();
            pose.linear() = Eigen::AngleAxisd(s->getYaw(), Eigen::Vector3d::UnitZ()).toRotationMatrix();
            pose.translation() = Eigen::Vector3d(s->getX(), s->getY(), 0.0);
        }
        return pose;
    }

    RigidBodySceneProvider::RigidBodySceneProvider(bool se3, const Eigen::AlignedBox3d &bounds,
                                                   std::vector<WorkspaceObject> world, WorkspaceObject body)
        : se3_(se3), bounds_(bounds), world_(std::move(world)), body_(std::move(body))
    {
        if (se3_)
            return;
        // Planar scenes live in z = 0 with zero thickness (Scene.h).
        bounds_.min().z() = bounds_.max().z() = 0.0;
        for (WorkspaceObject &object : world_)
        {
            object.pose.position.z() = 0.0;
            object.extents.z() = 0.0;
        }
        body_.extents.z() = 0.0;
    }

    WorkspaceObject RigidBodySceneProvider::bodyAt(const ompl::base::State *state, std::string name,
                                                   ObjectKind kind) const
    {
        WorkspaceObject object = body_;
        object.name = std::move(name);
        object.kind = kind;
        const Eigen::Isometry3d frame = rigidBodyPose(state, se3_) * body_.pose.isometry();
        if (se3_)
        {
            object.pose.position = frame.translation();
            object.pose.orientation = Eigen::Quaterniond(frame.linear());
        }
        else
            object.pose =
                Pose::planar(frame.translation().x(), frame.translation().y(),
                             state->as<ompl::base::SE2StateSpace::StateType>()->getYaw() + body_.pose.yaw());
        return object;
    }

    Scene RigidBodySceneProvider::sceneFor(const ompl::base::ProblemDefinition &pdef) const
    {
        const ompl::base::StateSpace &space = *pdef.getSpaceInformation()->getStateSpace();
        const bool fits = se3_ ? dynamic_cast<const ompl::base::SE3StateSpace *>(&space) != nullptr
                               : dynamic_cast<const ompl::base::SE2StateSpace *>(&space) != nullptr;
        if (!fits)
            throw Error(std::string("the scene needs an ") + (se3_ ? "SE3StateSpace" : "SE2StateSpace") +
                        ", not '" + space.getName() + "'");
        if (pdef.getStartStateCount() == 0)
            throw Error("the problem has no start state");
        const auto *goal = dynamic_cast<const ompl::base::GoalState *>(pdef.getGoal().get());
        if (goal == nullptr || goal->getState() == nullptr)
            throw Error("the problem's goal is not a single state (ompl::base::GoalState)");

        // Same order as Nav2dProblem::scene(): start, obstacles, goal.
        Scene scene;
        scene.dimension = se3_ ? 3 : 2;
        scene.bounds = bounds_;
        const unsigned starts = pdef.getStartStateCount();
        for (unsigned i = 0; i < starts; ++i)
            scene.objects.push_back(bodyAt(pdef.getStartState(i),
                                           starts == 1 ? "start" : "start" + std::to_string(i),
                                           ObjectKind::StartPose));
        scene.objects.insert(scene.objects.end(), world_.begin(), world_.end());
        scene.objects.push_back(bodyAt(goal->getState(), "goal", ObjectKind::GoalPose));
        return scene;
    }
} // namespace ompl_portfolio
