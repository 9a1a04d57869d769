// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include "ompl_portfolio/scene/SceneProvider.h"

#include <ompl/base/State.h>

#include <memory>
#include <vector>

namespace ompl_portfolio
{
    /// The body frame's pose for a state of an SE(2) (`se3` false) or SE(3) state space.
    Eigen::Isometry3d rigidBodyPose(const ompl::base::State *state, bool se3);

    /// The scene of a rigid body moving among static obstacles, in SE(2) or SE(3): the
    /// obstacles plus the body at each start state and at the goal state. The obstacles may
    /// come from box primitives (a problem file) or meshes; the graph only needs their poses and
    /// extents. SE(2) scenes are planar (Scene.h): z = 0, yaw only, no thickness.
    class RigidBodySceneProvider : public SceneProvider
    {
    public:
        /// @param se3     SE(3) state spaces (true) or SE(2)
        /// @param bounds  the workspace bounds (of the body frame's origin)
        /// @param world   the obstacles, in the workspace frame
        /// @param body    the body's bounding box in the body frame: pose (centre relative to the
        ///                body frame), extents, optional geometry; name and kind are replaced
        RigidBodySceneProvider(bool se3, const Eigen::AlignedBox3d &bounds,
                               std::vector<WorkspaceObject> world, WorkspaceObject body);

        /// Throws Error if the space is not the provider's SE(2)/SE(3) space, there is no start
        /// state, or the goal is not a single state (ompl::base::GoalState).
        Scene sceneFor(const ompl::base::ProblemDefinition &pdef) const override;

    private:
        WorkspaceObject bodyAt(const ompl::base::State *state, std::string name, ObjectKind kind) const;

        bool se3_;
        Eigen::AlignedBox3d bounds_;
        std::vector<WorkspaceObject> world_;
        WorkspaceObject body_;
    };
} // namespace ompl_portfolio
