// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_portfolio/robot/ArmSceneProvider.h"

#include "ompl_portfolio/core/Error.h"
#include "ompl_portfolio/robot/GroupStateSpace.h"
#include "ompl_portfolio/robot/RobotCollisionChecker.h"

#include <ompl/base/SpaceInformation.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/base/goals/GoalStates.h>

namespace ompl_portfolio
{
    namespace
    {
        /// The shape's bounding box in the frame its origin is given in.
        Eigen::AlignedBox3d boxInParent(const robot::CollisionShape &shape)
        {
            const Eigen::AlignedBox3d local = robot::RobotCollisionChecker::localBounds(shape);
            Eigen::AlignedBox3d box;
            for (int corner = 0; corner < 8; ++corner)
                box.extend(shape.origin * local.corner(static_cast<Eigen::AlignedBox3d::CornerType>(corner)));
            return box;
        }
    } // namespace

    robot::CollisionShape ArmObstacle::collisionShape() const
    {
        robot::CollisionShape shape;
        shape.kind = kind;
        shape.size = size;
        shape.origin = pose.isometry();
        shape.mesh = mesh;
        return shape;
    }

    WorkspaceObject workspaceObjectOf(const ArmObstacle &obstacle)
    {
        WorkspaceObject object;
        object.name = obstacle.name;
        object.kind = ObjectKind::Obstacle;
        object.pose = obstacle.pose;
        const Eigen::AlignedBox3d bounds =
            robot::RobotCollisionChecker::localBounds(obstacle.collisionShape());
        // A primitive is centred on its pose; a mesh's vertices need not be.
        if (obstacle.kind == robot::CollisionShape::Kind::Mesh)
            object.pose.position = obstacle.pose.isometry() * bounds.center();
        object.extents = bounds.sizes();
        return object;
    }

    std::vector<WorkspaceObject> armWorkspaceObjects(const robot::RobotModel &model,
                                                     const robot::PlanningGroup &group,
                                                     const std::vector<double> &full,
                                                     const std::vector<ArmObstacle> &obstacles)
    {
        std::vector<WorkspaceObject> objects;
        for (const ArmObstacle &obstacle : obstacles)
            objects.push_back(workspaceObjectOf(obstacle));

        // A link is active when a group joint lies on its path to the root.
        std::vector<bool> groupJoint(model.joints().size(), false);
        for (int j : group.jointIndices())
            groupJoint[j] = true;
        const std::vector<Eigen::Isometry3d> poses = model.forwardKinematics(full);
        for (std::size_t l = 0; l < model.links().size(); ++l)
        {
            const robot::Link &link = model.links()[l];
            if (link.shapes.empty())
                continue;
            bool active = false;
            for (int at = static_cast<int>(l); model.links()[at].parentJoint >= 0 && !active;)
            {
                const int joint = model.links()[at].parentJoint;
                active = groupJoint[joint];
                at = model.joints()[joint].parentLink;
            }
            Eigen::AlignedBox3d box;
            for (const robot::CollisionShape &shape : link.shapes)
                box.extend(boxInParent(shape));
            WorkspaceObject object;
            object.name = link.name;
            object.kind = active ? ObjectKind::ActiveLink : ObjectKind::InactiveLink;
            object.pose.position = poses[l] * box.center();
            object.pose.orientation = Eigen::Quaterniond(poses[l].linear()).normalized();
            object.extents = box.sizes();
            objects.push_back(std::move(object));
        }
        return objects;
    }

    Eigen::AlignedBox3d armSceneBounds(const std::vector<WorkspaceObject> &objects)
    {
        Eigen::AlignedBox3d bounds(Eigen::Vector3d(-1.2, -1.2, -0.6), Eigen::Vector3d(1.2, 1.2, 1.6));
        for (const WorkspaceObject &object : objects)
        {
            const Eigen::Matrix3d r = object.pose.orientation.toRotationMatrix();
            const Eigen::Vector3d half = 0.5 * (r.cwiseAbs() * object.extents);
            bounds.extend(object.pose.position - half);
            bounds.extend(object.pose.position + half);
        }
        return bounds;
    }

    ArmSceneProvider::ArmSceneProvider(robot::RobotModel model, robot::PlanningGroup group,
                                       std::vector<double> base, std::vector<ArmObstacle> obstacles)
        : model_(std::move(model)), group_(std::move(group)), base_(std::move(base)),
          obstacles_(std::move(obstacles))
    {
        if (base_.size() != model_.joints().size())
            throw Error("arm scene provider: base configuration has " + std::to_string(base_.size()) +
                        " values, robot '" + model_.name() + "' has " +
                        std::to_string(model_.joints().size()) + " joints");
    }

    Scene armScene(const robot::RobotModel &model, const robot::PlanningGroup &group,
                   const std::vector<double> &base, const std::vector<ArmObstacle> &obstacles,
                   const std::vector<double> &start, const std::vector<double> &goal)
    {
        if (start.size() != group.size() || (!goal.empty() && goal.size() != group.size()))
            throw Error("arm scene: group '" + group.name() + "' has " + std::to_string(group.size()) +
                        " joints, the start has " + std::to_string(start.size()) + " values and the goal " +
                        std::to_string(goal.size()));
        // The end effector: the link the group's last joint moves.
        const int tipLink = model.joints()[group.jointIndices().back()].childLink;
        auto tipAt = [&](const std::vector<double> &values)
        {
            std::vector<double> full = base;
            group.scatter(values.data(), full.data());
            return model.forwardKinematics(full)[static_cast<std::size_t>(tipLink)].translation().eval();
        };
        std::vector<double> full = base;
        group.scatter(start.data(), full.data());
        Scene scene;
        scene.dimension = 3;
        scene.objects = armWorkspaceObjects(model, group, full, obstacles);
        scene.bounds = armSceneBounds(scene.objects);
        RobotQuery query;
        query.robot = model.name();
        query.group = group.name();
        query.start = start;
        query.goal = goal;
        query.startTip = tipAt(start);
        query.goalTip = goal.empty() ? query.startTip : tipAt(goal);
        scene.robot = std::move(query);
        return scene;
    }

    Scene ArmSceneProvider::sceneFor(const ompl::base::ProblemDefinition &pdef) const
    {
        const auto *space =
            dynamic_cast<const robot::GroupStateSpace *>(pdef.getSpaceInformation()->getStateSpace().get());
        if (!space || space->groupSize() != group_.size())
            throw Error("arm scene provider: the problem's state space is not the joint space of group '" +
                        group_.name() + "'");
        if (pdef.getStartStateCount() == 0)
            throw Error("arm scene provider: the problem has no start state");
        std::vector<double> start(group_.size()), goal;
        space->copyToGroupValues(pdef.getStartState(0), start.data());
        const ompl::base::State *goalState = nullptr;
        if (const auto *one = dynamic_cast<const ompl::base::GoalState *>(pdef.getGoal().get()))
            goalState = one->getState();
        else if (const auto *many = dynamic_cast<const ompl::base::GoalStates *>(pdef.getGoal().get());
                 many && many->getStateCount() > 0)
            goalState = many->getState(0);
        if (goalState)
        {
            goal.resize(group_.size());
            space->copyToGroupValues(goalState, goal.data());
        }
        return armScene(model_, group_, base_, obstacles_, start, goal);
    }
} // namespace ompl_portfolio
