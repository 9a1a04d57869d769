// SPDX-License-Identifier: BSD-3-Clause
// A problem as a depth sensor shows it (problems/SensedProblem.h): the predictor's scene from the
// sensor, everything else the problem's own.
#include "ompl_portfolio/problems/SensedProblem.h"

#include "ompl_portfolio/core/Error.h"
#include "ompl_portfolio/problems/ArmGenerator.h"
#include "ompl_portfolio/problems/Nav2dFamily.h"

#include "support/Problems.h"

#include <gtest/gtest.h>

using namespace ompl_portfolio;

namespace
{
    std::size_t indexOfFirst(const Scene &scene, ObjectKind kind)
    {
        for (std::size_t i = 0; i < scene.objects.size(); ++i)
            if (scene.objects[i].kind == kind)
                return i;
        return scene.objects.size();
    }
} // namespace

TEST(SensedProblem, APlanarProblemKeepsItsPlanningAndShowsTheSegmentedBoxes)
{
    const ProblemPtr truth = makeNav2dFamilyProblem(test::easyProblem("two-walls"));
    const SensedScene sensed = senseProblem(*truth, SensingParameters());
    ASSERT_EQ(sensed.obstacles.size(), 2U); // the two wall segments, a wide gap apart
    const ProblemPtr seen = withSensedObstacles(truth, sensed.obstacles);
    EXPECT_EQ(seen->id(), truth->id());
    EXPECT_EQ(seen->family(), truth->family());
    EXPECT_EQ(seen->toJsonLine(), truth->toJsonLine());

    const Scene scene = seen->scene(), original = truth->scene();
    EXPECT_EQ(scene.dimension, 2);
    EXPECT_EQ(scene.count(ObjectKind::Obstacle), 2U);
    EXPECT_EQ(scene.count(ObjectKind::StartPose), original.count(ObjectKind::StartPose));
    EXPECT_EQ(scene.count(ObjectKind::GoalPose), original.count(ObjectKind::GoalPose));
    EXPECT_LT(indexOfFirst(scene, ObjectKind::Obstacle), indexOfFirst(scene, ObjectKind::GoalPose));
    for (const WorkspaceObject &object : scene.objects)
        if (object.kind == ObjectKind::Obstacle) // the walls stand at x = 0.45
        {
            EXPECT_NEAR(object.pose.position.x(), 0.45, 0.03) << object.name;
        }
    EXPECT_NE(sceneFingerprint(scene), sceneFingerprint(original));

    // Planning is the true problem's: the same start, checked against the true walls.
    const PlanningContext context = seen->planningContext();
    EXPECT_TRUE(context.si->isValid(context.pdef->getStartState(0)));
    EXPECT_THROW(withSensedObstacles(nullptr, {}), Error);
}

TEST(SensedProblem, AnArmProblemStaysAnArmSceneWithItsJointVectors)
{
    ArmGeneratorParameters parameters;
    parameters.robots = {"panda"};
    parameters.scenes = {"table_pick"};
    const ProblemPtr truth = std::make_shared<ArmFamilyProblem>(ArmGenerator(parameters).generate(5, 0));
    const SensedScene sensed = senseProblem(*truth, SensingParameters(), 0.02);
    ASSERT_FALSE(sensed.obstacles.empty());
    const Scene scene = withSensedObstacles(truth, sensed.obstacles)->scene(), original = truth->scene();
    EXPECT_EQ(sceneKind(scene), sceneKind(original)); // an arm model still fits it
    ASSERT_TRUE(scene.robot.has_value());
    EXPECT_EQ(scene.robot->start, original.robot->start);
    EXPECT_EQ(scene.count(ObjectKind::ActiveLink), original.count(ObjectKind::ActiveLink));
}
