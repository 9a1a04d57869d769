// SPDX-License-Identifier: BSD-3-Clause
// MoveIt YAML (robot/MoveItYaml): every input is read both as a PlanningScene and as a
// MotionPlanRequest; an accepted scene's shapes then go into a collision checker.
#include "FuzzTarget.h"

#include "ompl_portfolio/robot/MoveItYaml.h"
#include "ompl_portfolio/robot/RobotCollisionChecker.h"

namespace
{
    const ompl_portfolio::robot::RobotModel &panda()
    {
        static const auto model = ompl_portfolio::robot::RobotModel::fromUrdfFile(
            std::string(OMPL_PORTFOLIO_SOURCE_DIR) + "/data/robots/panda/panda_arm.urdf");
        return model;
    }
} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    using namespace ompl_portfolio::robot;
    const std::string text(reinterpret_cast<const char *>(data), size);
    ompl_portfolio::fuzz::expectCleanRejection(
        [&]
        {
            const MoveItPlanningScene scene = planningSceneFromYaml(text, "fuzz_scene.yaml");
            std::vector<CollisionShape> obstacles;
            for (const auto &object : scene.objects)
                obstacles.insert(obstacles.end(), object.shapes.begin(), object.shapes.end());
            const RobotCollisionChecker checker(panda(), {}, obstacles);
            checker.inCollision(panda().defaultConfiguration());
        },
        "fuzz_scene.yaml");
    ompl_portfolio::fuzz::expectCleanRejection([&] { motionPlanRequestFromYaml(text, "fuzz_request.yaml"); },
                                               "fuzz_request.yaml");
    return 0;
}
