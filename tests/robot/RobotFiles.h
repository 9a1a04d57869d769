// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include "ompl_portfolio/robot/RobotModel.h"
#include "ompl_portfolio/robot/SemanticDescription.h"

#include <string>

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
} // namespace ompl_portfolio::test
