// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include "ompl_portfolio/robot/PlanningGroup.h"
#include "ompl_portfolio/robot/RobotModel.h"
#include "ompl_portfolio/scene/SceneProvider.h"

#include <memory>
#include <string>
#include <vector>

namespace ompl_portfolio
{
    /// A named collision primitive or triangle mesh of an arm's scene, posed in the robot's root
    /// frame. The pose keeps its quaternion as given, so a problem line reads back to the same bytes.
    struct ArmObstacle
    {
        std::string name;
        robot::CollisionShape::Kind kind{robot::CollisionShape::Kind::Box};
        Eigen::Vector3d size{Eigen::Vector3d::Zero()}; ///< as robot::CollisionShape::size (mesh: scale)
        Pose pose;
        /// Kind::Mesh only: the triangles in the obstacle frame (checked exactly, FCL BVH).
        std::shared_ptr<const TriangleMesh> mesh;

        /// The primitive with `origin` = the pose (root frame).
        robot::CollisionShape collisionShape() const;
    };

    /// The bounding box of a collision primitive or mesh as a workspace object (centre pose, full
    /// extents along its own axes: for a mesh the box of its vertices in the obstacle frame, an
    /// oriented box node of the scene graph).
    WorkspaceObject workspaceObjectOf(const ArmObstacle &obstacle);

    /// The paper's 3D workspace objects of an arm: one per obstacle, then one per robot link
    /// that has collision geometry, at the configuration `full` (one value per model joint): the
    /// bounding box of the link's shapes in the link frame, posed by forward kinematics.
    /// Links that a group joint moves are ObjectKind::ActiveLink, the others InactiveLink.
    std::vector<WorkspaceObject> armWorkspaceObjects(const robot::RobotModel &model,
                                                     const robot::PlanningGroup &group,
                                                     const std::vector<double> &full,
                                                     const std::vector<ArmObstacle> &obstacles);

    /// Workspace bounds of an arm scene: the robot's reach box (2.4 x 2.4 x 2.2 m around the root,
    /// z from -0.6) grown to hold every object.
    Eigen::AlignedBox3d armSceneBounds(const std::vector<WorkspaceObject> &objects);

    /// The scene of an arm problem (dimension 3): armWorkspaceObjects at `start` (group values over
    /// `base`), bounds by armSceneBounds, and Scene::robot with both joint vectors and the
    /// end-effector points. `goal` may be empty (a goal that is not one state): the scene then
    /// has no goal joints and goalTip equals startTip.
    Scene armScene(const robot::RobotModel &model, const robot::PlanningGroup &group,
                   const std::vector<double> &base, const std::vector<ArmObstacle> &obstacles,
                   const std::vector<double> &start, const std::vector<double> &goal);
    /// The scene of an arm planning problem: armScene() at the problem's first start state and,
    /// when the goal is a state (ompl::base::GoalState, or the first of ompl::base::GoalStates), that goal.
    /// The state space must be the robot::GroupStateSpace of `group`; the joints outside the group keep
    /// `base`.
    class ArmSceneProvider : public SceneProvider
    {
    public:
        /// Throws Error if `base` does not hold one value per model joint.
        ArmSceneProvider(robot::RobotModel model, robot::PlanningGroup group, std::vector<double> base,
                         std::vector<ArmObstacle> obstacles);

        /// Throws Error if the space is not a GroupStateSpace of the group's size or there is no
        /// start state.
        Scene sceneFor(const ompl::base::ProblemDefinition &pdef) const override;

    private:
        robot::RobotModel model_;
        robot::PlanningGroup group_;
        std::vector<double> base_;
        std::vector<ArmObstacle> obstacles_;
    };
} // namespace ompl_portfolio
