// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include "ompl_portfolio/geometry/OrientedBox2D.h"
#include "ompl_portfolio/problems/Nav2dProblem.h"
#include "ompl_portfolio/scene/RigidBodySceneProvider.h"

#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateValidityChecker.h>

#include <atomic>
#include <cstdint>
#include <memory>
#include <vector>

namespace ompl_portfolio
{
    /// Exact validity of the oriented block against the problem's rectangles (separating axis
    /// test), plus the SE(2) bounds of the block's centre. Counts its calls, so the labeller can
    /// record how many validity checks a planner made.
    class BlockValidityChecker : public ompl::base::StateValidityChecker
    {
    public:
        BlockValidityChecker(const ompl::base::SpaceInformationPtr &si, const Nav2dProblem &problem);

        bool isValid(const ompl::base::State *state) const override;

        std::uint64_t checks() const { return checks_.load(std::memory_order_relaxed); }
        void resetChecks() { checks_.store(0, std::memory_order_relaxed); }

    private:
        std::vector<OrientedBox2D> obstacles_;
        Eigen::Vector2d halfExtents_;
        mutable std::atomic<std::uint64_t> checks_{0};
    };

    /// The OMPL objects of one nav2d problem, ready for any geometric planner.
    struct Nav2dPlanningContext
    {
        ompl::base::SpaceInformationPtr si;
        ompl::base::ProblemDefinitionPtr pdef;
        std::shared_ptr<BlockValidityChecker> checker;
    };

    /// Largest motion (in SE(2) distance: translation plus rotation in radians) between two
    /// validity checks along an edge. Smaller than the thinnest barrier and the block's
    /// thickness, so no motion can jump through an obstacle between checks.
    inline constexpr double kNav2dMotionResolution = 0.01;

    /// SE(2) space with the problem's bounds, the block validity checker, the motion resolution
    /// above, and a problem definition with the problem's start and goal.
    Nav2dPlanningContext makePlanningContext(const Nav2dProblem &problem);

    /// The scene provider of a nav2d problem: its obstacles and its block in SE(2). sceneFor()
    /// of the problem's own start and goal equals problem.scene().
    std::shared_ptr<RigidBodySceneProvider> makeNav2dSceneProvider(const Nav2dProblem &problem);
} // namespace ompl_portfolio
