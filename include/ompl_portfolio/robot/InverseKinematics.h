// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include "ompl_portfolio/core/SplitMix64.h"
#include "ompl_portfolio/robot/PlanningGroup.h"
#include "ompl_portfolio/robot/RobotModel.h"

#include <Eigen/Geometry>

#include <functional>
#include <optional>
#include <vector>

namespace ompl_portfolio::robot
{
    /// Settings of InverseKinematics::solve. The defaults converge on nearly every reachable pose
    /// of the shipped 7-DOF arms within a few restarts (tests/robot/InverseKinematicsTest.cpp).
    struct IkOptions
    {
        int restarts{30};                  ///< random initial configurations after the given seed
        int iterations{150};               ///< damped least-squares steps per attempt
        double damping{0.05};              ///< lambda of (J J^T + lambda^2 I)
        double maxStep{0.3};               ///< largest joint change per step (rad or m)
        double positionTolerance{1e-3};    ///< metres
        double orientationTolerance{1e-2}; ///< radians
        bool orientation{true};            ///< false: position only (3 rows of the Jacobian)
    };

    /// Damped-least-squares inverse kinematics of a planning group for one tip link, with random
    /// restarts (MotionBenchMaker's way of turning end-effector poses into goal configurations).
    /// The Jacobian is analytic from the joint axes of the forward kinematics. Bounded joints are
    /// clamped into their limits after each step, continuous joints wrapped into [-pi, pi).
    ///
    /// @par References
    /// Wampler, "Manipulator inverse kinematic solutions based on vector formulations and damped
    /// least-squares methods", IEEE Trans. SMC 16(1), 1986. Buss, "Introduction to inverse
    /// kinematics with Jacobian transpose, pseudoinverse and damped least squares methods", 2004.
    class InverseKinematics
    {
    public:
        /// Throws ompl_portfolio::Error when no group joint moves `tipLink`.
        InverseKinematics(const RobotModel &model, PlanningGroup group, int tipLink);

        /// Group values (group order) putting the tip link at `target` (root frame), or nullopt.
        /// `full` holds the other joints' values (one per model joint); `seed`, if given, is
        /// tried first; restarts draw uniformly within the limits from `rng`. `accept`, if set,
        /// may reject a converged solution (e.g. one in collision), which counts as a failed try.
        std::optional<std::vector<double>>
        solve(const Eigen::Isometry3d &target, const std::vector<double> &full, SplitMix64 &rng,
              const IkOptions &options = {}, const std::vector<double> *seed = nullptr,
              const std::function<bool(const std::vector<double> &)> &accept = {}) const;

        /// Uniform group values within the limits (continuous joints in [-pi, pi)).
        std::vector<double> randomGroupValues(SplitMix64 &rng) const;

        /// The tip link's pose for the group values over `full`.
        Eigen::Isometry3d tipPose(const std::vector<double> &groupValues, std::vector<double> full) const;

        const PlanningGroup &group() const { return group_; }
        int tipLink() const { return tip_; }

    private:
        /// Converges from `q` (in place); true when within tolerance.
        bool descend(const Eigen::Isometry3d &target, std::vector<double> &q, std::vector<double> &full,
                     const IkOptions &options) const;
        void clampOrWrap(std::vector<double> &q) const;

        RobotModel model_;
        PlanningGroup group_;
        int tip_;
        std::vector<bool> movesTip_; ///< [group joint] is an ancestor of the tip link
    };
} // namespace ompl_portfolio::robot
