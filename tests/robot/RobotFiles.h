// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include "ompl_portfolio/core/SplitMix64.h"
#include "ompl_portfolio/robot/RobotModel.h"
#include "ompl_portfolio/robot/SemanticDescription.h"

#include <cmath>
#include <string>
#include <vector>

namespace ompl_portfolio::test
{
    /// A shipped robot description: data/robots/<name>/<name>_arm.{urdf,srdf}.
    struct ShippedRobot
    {
        robot::RobotModel model;
        robot::SemanticDescription srdf;
    };

    inline std::string robotFile(const std::string &robot, const std::string &extension)
    {
        return std::string(OMPL_PORTFOLIO_SOURCE_DIR) + "/data/robots/" + robot + "/" + robot + "_arm." +
               extension;
    }

    inline ShippedRobot loadShippedRobot(const std::string &robot)
    {
        robot::RobotModel model = robot::RobotModel::fromUrdfFile(robotFile(robot, "urdf"));
        robot::SemanticDescription srdf =
            robot::SemanticDescription::fromFile(robotFile(robot, "srdf"), model);
        return {std::move(model), std::move(srdf)};
    }

    /// Uniform joint values within limits ([-pi, pi) for continuous joints, 0 for fixed ones).
    inline std::vector<double> randomConfiguration(const robot::RobotModel &model, SplitMix64 &rng)
    {
        std::vector<double> q(model.joints().size(), 0.0);
        for (std::size_t j = 0; j < q.size(); ++j)
        {
            const robot::Joint &joint = model.joints()[j];
            if (!joint.movable())
                continue;
            const double lo = joint.type == robot::Joint::Type::Continuous ? -M_PI : joint.lower;
            const double hi = joint.type == robot::Joint::Type::Continuous ? M_PI : joint.upper;
            q[j] = lo + (hi - lo) * rng.unit();
        }
        return q;
    }
} // namespace ompl_portfolio::test
