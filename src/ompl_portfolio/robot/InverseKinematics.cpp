// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_portfolio/robot/InverseKinematics.h"

#include "ompl_portfolio/core/Error.h"

#include <Eigen/Dense>

#include <cmath>

namespace ompl_portfolio::robot
{
    namespace
    {
        double wrapAngle(double a)
        {
            a = std::fmod(a + M_PI, 2.0 * M_PI);
            if (a < 0.0)
                a += 2.0 * M_PI;
            return a - M_PI;
        }

        /// Position error (3) and rotation error as an angle-axis vector (3), root frame.
        Eigen::Matrix<double, 6, 1> poseError(const Eigen::Isometry3d &target,
                                              const Eigen::Isometry3d &current)
        {
            Eigen::Matrix<double, 6, 1> e;
            e.head<3>() = target.translation() - current.translation();
            const Eigen::AngleAxisd r(target.linear() * current.linear().transpose());
            e.tail<3>() = r.angle() * r.axis();
            return e;
        }
    } // namespace

    InverseKinematics::InverseKinematics(const RobotModel &model, PlanningGroup group, int tipLink)
        : model_(model), group_(std::move(group)), tip_(tipLink)
    {
        if (tip_ < 0 || tip_ >= static_cast<int>(model_.links().size()))
            throw Error(model_.source() + ": inverse kinematics: tip link index out of range");
        std::vector<bool> ancestor(model_.joints().size(), false);
        for (int link = tip_; model_.links()[link].parentJoint >= 0;)
        {
            const int joint = model_.links()[link].parentJoint;
            ancestor[joint] = true;
            link = model_.joints()[joint].parentLink;
        }
        bool any = false;
        for (int j : group_.jointIndices())
        {
            movesTip_.push_back(ancestor[j]);
            any = any || ancestor[j];
        }
        if (!any)
            throw Error(model_.source() + ": inverse kinematics: no joint of group '" + group_.name() +
                        "' moves link '" + model_.links()[tip_].name + "'");
    }

    std::vector<double> InverseKinematics::randomGroupValues(SplitMix64 &rng) const
    {
        std::vector<double> q;
        for (int j : group_.jointIndices())
        {
            const Joint &joint = model_.joints()[j];
            q.push_back(joint.type == Joint::Type::Continuous ? rng.uniform(-M_PI, M_PI)
                                                              : rng.uniform(joint.lower, joint.upper));
        }
        return q;
    }

    Eigen::Isometry3d InverseKinematics::tipPose(const std::vector<double> &groupValues,
                                                 std::vector<double> full) const
    {
        if (groupValues.size() != group_.size() || full.size() != model_.joints().size())
            throw Error(model_.source() + ": inverse kinematics: wrong number of joint values");
        group_.scatter(groupValues.data(), full.data());
        return model_.forwardKinematics(full)[tip_];
    }

    void InverseKinematics::clampOrWrap(std::vector<double> &q) const
    {
        for (std::size_t i = 0; i < q.size(); ++i)
        {
            const Joint &joint = model_.joints()[group_.jointIndices()[i]];
            q[i] = joint.type == Joint::Type::Continuous ? wrapAngle(q[i])
                                                         : std::min(std::max(q[i], joint.lower), joint.upper);
        }
    }

    bool InverseKinematics::descend(const Eigen::Isometry3d &target, std::vector<double> &q,
                                    std::vector<double> &full, const IkOptions &options) const
    {
        const std::size_t n = q.size();
        const int rows = options.orientation ? 6 : 3;
        std::vector<Eigen::Isometry3d> poses(model_.links().size());
        Eigen::MatrixXd jacobian(rows, static_cast<Eigen::Index>(n));
        for (int iteration = 0; iteration <= options.iterations; ++iteration)
        {
            group_.scatter(q.data(), full.data());
            model_.forwardKinematics(full.data(), poses.data());
            const Eigen::Isometry3d &tip = poses[tip_];
            const Eigen::Matrix<double, 6, 1> e = poseError(target, tip);
            if (e.head<3>().norm() <= options.positionTolerance &&
                (!options.orientation || e.tail<3>().norm() <= options.orientationTolerance))
                return true;
            if (iteration == options.iterations)
                break;
            for (std::size_t i = 0; i < n; ++i)
            {
                const auto c = static_cast<Eigen::Index>(i);
                if (!movesTip_[i])
                {
                    jacobian.col(c).setZero();
                    continue;
                }
                const Joint &joint = model_.joints()[group_.jointIndices()[i]];
                const Eigen::Isometry3d &frame = poses[joint.childLink];
                const Eigen::Vector3d axis = frame.linear() * joint.axis;
                if (joint.type == Joint::Type::Prismatic)
                {
                    jacobian.block<3, 1>(0, c) = axis;
                    if (rows == 6)
                        jacobian.block<3, 1>(3, c).setZero();
                }
                else
                {
                    jacobian.block<3, 1>(0, c) = axis.cross(tip.translation() - frame.translation());
                    if (rows == 6)
                        jacobian.block<3, 1>(3, c) = axis;
                }
            }
            const Eigen::VectorXd err = e.head(rows);
            const double lambda2 = options.damping * options.damping;
            const Eigen::MatrixXd jjt =
                jacobian * jacobian.transpose() + lambda2 * Eigen::MatrixXd::Identity(rows, rows);
            Eigen::VectorXd dq = jacobian.transpose() * jjt.ldlt().solve(err);
            const double largest = dq.cwiseAbs().maxCoeff();
            if (largest > options.maxStep)
                dq *= options.maxStep / largest;
            for (std::size_t i = 0; i < n; ++i)
                q[i] += dq[static_cast<Eigen::Index>(i)];
            clampOrWrap(q);
        }
        return false;
    }

    std::optional<std::vector<double>>
    InverseKinematics::solve(const Eigen::Isometry3d &target, const std::vector<double> &full,
                             SplitMix64 &rng, const IkOptions &options, const std::vector<double> *seed,
                             const std::function<bool(const std::vector<double> &)> &accept) const
    {
        if (full.size() != model_.joints().size())
            throw Error(model_.source() + ": inverse kinematics: " + std::to_string(full.size()) +
                        " joint values, expected " + std::to_string(model_.joints().size()));
        if (seed && seed->size() != group_.size())
            throw Error(model_.source() + ": inverse kinematics: seed has " + std::to_string(seed->size()) +
                        " values, group '" + group_.name() + "' has " + std::to_string(group_.size()));
        std::vector<double> work = full;
        for (int attempt = seed ? -1 : 0; attempt < options.restarts; ++attempt)
        {
            std::vector<double> q = attempt < 0 ? *seed : randomGroupValues(rng);
            clampOrWrap(q);
            if (descend(target, q, work, options) && (!accept || accept(q)))
                return q;
        }
        return std::nullopt;
    }
} // namespace ompl_portfolio::robot
