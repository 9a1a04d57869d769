// SPDX-License-Identifier: BSD-3-Clause
// URDF robot descriptions (RobotModel::fromUrdfString, urdfdom + our checks), then what a planner
// does with a model it accepts: a collision checker and one check of the default configuration.
#include "FuzzTarget.h"

#include "ompl_portfolio/robot/RobotCollisionChecker.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    const std::string xml(reinterpret_cast<const char *>(data), size);
    ompl_portfolio::fuzz::expectCleanRejection(
        [&]
        {
            using namespace ompl_portfolio::robot;
            // Relative mesh paths resolve beside this (nonexistent) file.
            RobotModel model = RobotModel::fromUrdfString(xml, "/tmp/ompl_portfolio_fuzz/fuzz.urdf");
            const std::vector<double> q = model.defaultConfiguration();
            const RobotCollisionChecker checker(std::move(model), {}, {});
            checker.inCollision(q);
        },
        "fuzz.urdf");
    return 0;
}
