// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include "ompl_portfolio/problems/Nav2dProblem.h"
#include "ompl_portfolio/scene/SceneProvider.h"

#include <memory>
#include <vector>

namespace ompl_portfolio
{
    /// The scene of a rigid body moving among static obstacles, in SE(2) or SE(3): the
    /// obstacles plus the body at the problem's start state and at its goal state. The
    /// obstacles may come from box primitives (a problem file) or meshes; only their poses and
    /// extents matter for the workspace graph.
    class RigidBodySceneProvider : public SceneProvider
    {
    public:
        /// @param world         bounds, dimension (2 for SE(2), 3 for SE(3)) and obstacles
        /// @param bodyExtents   size of the moving body's bounding box in its own frame
        RigidBodySceneProvider(Scene world, const Eigen::Vector3d &bodyExtents);

        /// The obstacles and block of a nav2d problem; sceneFor() of the problem's own start
        /// and goal equals problem.scene().
        static std::shared_ptr<RigidBodySceneProvider> forProblem(const Nav2dProblem &problem);

        /// Throws Error if the space is not SE(2)/SE(3) as the world's dimension says, there is
        /// no start state, or the goal is not a single state (ompl::base::GoalState).
        Scene sceneFor(const ompl::base::ProblemDefinition &pdef) const override;

        const Scene &world() const { return world_; }
        const Eigen::Vector3d &bodyExtents() const { return bodyExtents_; }

    private:
        Scene world_;
        Eigen::Vector3d bodyExtents_;
    };
} // namespace ompl_portfolio
