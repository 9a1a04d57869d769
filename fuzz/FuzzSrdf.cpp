// SPDX-License-Identifier: BSD-3-Clause
// SRDF files (SemanticDescription::fromString) against the shipped Fetch and Panda models, then
// what a planner does with one it accepts: every group, every named state, the disabled pairs.
#include "FuzzTarget.h"

#include "ompl_portfolio/robot/RobotCollisionChecker.h"
#include "ompl_portfolio/robot/SemanticDescription.h"

namespace
{
    const std::vector<ompl_portfolio::robot::RobotModel> &models()
    {
        static const std::vector<ompl_portfolio::robot::RobotModel> loaded = []
        {
            std::vector<ompl_portfolio::robot::RobotModel> m;
            for (const char *robot : {"fetch", "panda"})
                m.push_back(ompl_portfolio::robot::RobotModel::fromUrdfFile(
                    std::string(OMPL_PORTFOLIO_SOURCE_DIR) + "/data/robots/" + robot + "/" + robot + "_arm.urdf"));
            return m;
        }();
        return loaded;
    }
} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    const std::string xml(reinterpret_cast<const char *>(data), size);
    for (const auto &model : models())
        ompl_portfolio::fuzz::expectCleanRejection(
            [&]
            {
                using namespace ompl_portfolio::robot;
                const SemanticDescription srdf = SemanticDescription::fromString(xml, "fuzz.srdf", model);
                for (const auto &group : srdf.groups)
                    srdf.planningGroup(model, group.name);
                for (const auto &state : srdf.states)
                    srdf.configuration(model, state.name, model.defaultConfiguration());
                const RobotCollisionChecker checker(model, srdf.disabledCollisions, {});
                checker.inCollision(model.defaultConfiguration());
            },
            "fuzz.srdf");
    return 0;
}
