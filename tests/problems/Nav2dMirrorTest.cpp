// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_portfolio/problems/Nav2dMirror.h"

#include "ompl_portfolio/core/Error.h"
#include "ompl_portfolio/core/SplitMix64.h"
#include "ompl_portfolio/problems/Nav2dGenerator.h"
#include "ompl_portfolio/problems/Nav2dSetup.h"
#include "support/Problems.h"

#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

using namespace ompl_portfolio;

namespace
{
    std::vector<Nav2dProblem> generatedProblems()
    {
        std::vector<Nav2dProblem> problems;
        for (std::uint64_t i = 0; i < 6; ++i)
            problems.push_back(Nav2dGenerator().generate(2026, i));
        // Off-centre bounds, so the centre is not the origin and not 0.45.
        Nav2dProblem shifted = problems.front();
        shifted.id = "shifted";
        shifted.xMin = -0.3;
        shifted.xMax = 1.1;
        shifted.yMin = 0.2;
        shifted.yMax = 0.95;
        problems.push_back(shifted);
        return problems;
    }

    void expectSamePose(const PlanarPose &a, const PlanarPose &b)
    {
        EXPECT_NEAR(a.x, b.x, 1e-12);
        EXPECT_NEAR(a.y, b.y, 1e-12);
        // The same heading, whichever representative of the angle each holds.
        EXPECT_NEAR(std::remainder(a.theta - b.theta, 2.0 * M_PI), 0.0, 1e-12);
    }
} // namespace

TEST(Nav2dMirror, HeadingsFollowTheReflectedDirectionAndStayInMinusPiToPi)
{
    for (double theta : {-M_PI + 1e-9, -2.0, -0.5, 0.0, 0.3, 1.0, M_PI / 2, 2.5, M_PI})
        for (Mirror mirror : kMirrors)
        {
            const double image = mirroredHeading(theta, mirror);
            EXPECT_GT(image, -M_PI) << toString(mirror) << " " << theta;
            EXPECT_LE(image, M_PI) << toString(mirror) << " " << theta;
            // The heading's direction vector, reflected.
            const double sx = mirror == Mirror::Y ? 1.0 : -1.0, sy = mirror == Mirror::X ? 1.0 : -1.0;
            EXPECT_NEAR(std::cos(image), sx * std::cos(theta), 1e-12) << toString(mirror) << " " << theta;
            EXPECT_NEAR(std::sin(image), sy * std::sin(theta), 1e-12) << toString(mirror) << " " << theta;
        }
    EXPECT_DOUBLE_EQ(mirroredHeading(0.0, Mirror::X), M_PI);
    EXPECT_DOUBLE_EQ(mirroredHeading(0.0, Mirror::XY), M_PI);
    EXPECT_DOUBLE_EQ(mirroredHeading(M_PI, Mirror::Y), M_PI); // -pi is outside (-pi, pi]
    EXPECT_DOUBLE_EQ(mirroredHeading(0.25, Mirror::Y), -0.25);
}

TEST(Nav2dMirror, PosesMirrorAboutTheWorkspaceCentre)
{
    Nav2dProblem problem;
    problem.xMin = 0.0;
    problem.xMax = 1.0;
    problem.yMin = 2.0;
    problem.yMax = 4.0;
    const PlanarPose pose{0.2, 2.5, 0.0};
    const PlanarPose x = mirroredPose(problem, pose, Mirror::X);
    EXPECT_DOUBLE_EQ(x.x, 0.8);
    EXPECT_DOUBLE_EQ(x.y, 2.5);
    const PlanarPose y = mirroredPose(problem, pose, Mirror::Y);
    EXPECT_DOUBLE_EQ(y.x, 0.2);
    EXPECT_DOUBLE_EQ(y.y, 3.5);
    const PlanarPose xy = mirroredPose(problem, pose, Mirror::XY);
    EXPECT_DOUBLE_EQ(xy.x, 0.8);
    EXPECT_DOUBLE_EQ(xy.y, 3.5);
}

TEST(Nav2dMirror, MirroringTwiceGivesTheProblemBack)
{
    for (const Nav2dProblem &problem : generatedProblems())
        for (Mirror mirror : kMirrors)
        {
            const Nav2dProblem image = mirrored(problem, mirror);
            EXPECT_NE(image.id, problem.id);
            const Nav2dProblem back = mirrored(image, mirror);
            EXPECT_EQ(back.id, problem.id) << toString(mirror);
            EXPECT_EQ(back.generatorJson, problem.generatorJson);
            expectSamePose(back.start, problem.start);
            expectSamePose(back.goal, problem.goal);
            ASSERT_EQ(back.obstacles.size(), problem.obstacles.size());
            for (std::size_t i = 0; i < problem.obstacles.size(); ++i)
            {
                expectSamePose(back.obstacles[i].pose, problem.obstacles[i].pose);
                EXPECT_EQ(back.obstacles[i].width, problem.obstacles[i].width);
                EXPECT_EQ(back.obstacles[i].height, problem.obstacles[i].height);
            }
        }
}

TEST(Nav2dMirror, IdsNameTheImageAndComposeAsTheMirrorsDo)
{
    Nav2dProblem problem;
    problem.id = "p7";
    EXPECT_EQ(mirrored(problem, Mirror::X).id, "p7~mirror-x");
    EXPECT_EQ(mirrored(problem, Mirror::Y).id, "p7~mirror-y");
    EXPECT_EQ(mirrored(problem, Mirror::XY).id, "p7~mirror-xy");
    // x then y is the half turn; the half turn then x is y.
    EXPECT_EQ(mirrored(mirrored(problem, Mirror::X), Mirror::Y).id, "p7~mirror-xy");
    EXPECT_EQ(mirrored(mirrored(problem, Mirror::XY), Mirror::X).id, "p7~mirror-y");
    // All four images of a problem have distinct ids.
    const std::vector<std::string> ids{problem.id, mirrored(problem, Mirror::X).id,
                                       mirrored(problem, Mirror::Y).id, mirrored(problem, Mirror::XY).id};
    for (std::size_t a = 0; a < ids.size(); ++a)
        for (std::size_t b = a + 1; b < ids.size(); ++b)
            EXPECT_NE(ids[a], ids[b]);
}

// The mirrored problem's free space is the mirror image of the original's, pose for pose.
TEST(Nav2dMirror, CollisionFreePosesAreExactlyTheMirrorsOfTheOriginals)
{
    SplitMix64 rng(17);
    for (const Nav2dProblem &problem : generatedProblems())
        for (Mirror mirror : kMirrors)
        {
            const Nav2dProblem image = mirrored(problem, mirror);
            int free = 0, blocked = 0;
            for (int s = 0; s < 3000; ++s)
            {
                const PlanarPose pose{rng.uniform(problem.xMin, problem.xMax),
                                      rng.uniform(problem.yMin, problem.yMax), rng.uniform(-M_PI, M_PI)};
                const bool original = problem.collisionFree(pose);
                ASSERT_EQ(image.collisionFree(mirroredPose(problem, pose, mirror)), original)
                    << problem.id << " " << toString(mirror) << " at (" << pose.x << ", " << pose.y << ", "
                    << pose.theta << ")";
                (original ? free : blocked) += 1;
            }
            // Both answers occur, so the comparison says something.
            if (!problem.obstacles.empty())
            {
                EXPECT_GT(free, 0);
                EXPECT_GT(blocked, 0) << problem.id;
            }
        }
}

TEST(Nav2dMirror, MirroredProblemsStayValidOmplProblems)
{
    for (const Nav2dProblem &problem : generatedProblems())
    {
        const Nav2dPlanningContext original = makePlanningContext(problem);
        for (Mirror mirror : kMirrors)
        {
            const Nav2dProblem image = mirrored(problem, mirror);
            const Nav2dPlanningContext context = makePlanningContext(image);
            ASSERT_EQ(context.pdef->getStartStateCount(), 1U);
            const ompl::base::State *start = context.pdef->getStartState(0);
            const auto *se2 = start->as<ompl::base::SE2StateSpace::StateType>();
            EXPECT_DOUBLE_EQ(se2->getX(), image.start.x);
            EXPECT_DOUBLE_EQ(se2->getY(), image.start.y);
            // The same heading (a heading of pi is OMPL's -pi).
            EXPECT_NEAR(std::remainder(se2->getYaw() - image.start.theta, 2.0 * M_PI), 0.0, 1e-12);
            // Start and goal are valid (in bounds, collision-free) exactly when the original's are.
            EXPECT_EQ(context.si->isValid(start), original.si->isValid(original.pdef->getStartState(0)))
                << image.id;
            EXPECT_EQ(context.si->satisfiesBounds(start),
                      original.si->satisfiesBounds(original.pdef->getStartState(0)));
            EXPECT_EQ(image.collisionFree(image.goal), problem.collisionFree(problem.goal)) << image.id;
        }
    }
}

TEST(Nav2dMirror, TheMirrorsOfASolvableProblemSolve)
{
    const Nav2dProblem problem = test::easyProblem("easy");
    for (Mirror mirror : kMirrors)
    {
        const Nav2dProblem image = mirrored(problem, mirror);
        const Nav2dPlanningContext context = makePlanningContext(image);
        ASSERT_TRUE(context.si->isValid(context.pdef->getStartState(0))) << image.id;
        ompl::geometric::RRTConnect planner(context.si);
        planner.setProblemDefinition(context.pdef);
        const ompl::base::PlannerStatus status =
            planner.solve(ompl::base::timedPlannerTerminationCondition(10.0));
        EXPECT_EQ(status, ompl::base::PlannerStatus::EXACT_SOLUTION) << image.id;
        // The path runs from the mirrored start to the mirrored goal.
        ASSERT_TRUE(context.pdef->getSolutionPath());
        EXPECT_TRUE(context.pdef->getSolutionPath()->check());
    }
}

TEST(Nav2dMirror, AMirroredSceneIsTheSceneOfTheMirroredProblem)
{
    for (const Nav2dProblem &problem : generatedProblems())
        for (Mirror mirror : kMirrors)
        {
            const Scene expected = mirrored(problem, mirror).scene();
            const Scene image = mirroredScene(problem.scene(), mirror);
            ASSERT_EQ(image.objects.size(), expected.objects.size());
            EXPECT_EQ(image.bounds.min(), expected.bounds.min());
            EXPECT_EQ(image.bounds.max(), expected.bounds.max());
            for (std::size_t i = 0; i < image.objects.size(); ++i)
            {
                const WorkspaceObject &a = image.objects[i], &b = expected.objects[i];
                EXPECT_EQ(a.kind, b.kind);
                EXPECT_EQ(a.extents, b.extents);
                EXPECT_NEAR(a.pose.position.x(), b.pose.position.x(), 1e-12);
                EXPECT_NEAR(a.pose.position.y(), b.pose.position.y(), 1e-12);
                EXPECT_NEAR(std::remainder(a.pose.yaw() - b.pose.yaw(), 2.0 * M_PI), 0.0, 1e-12);
            }
        }
    Scene spatial = generatedProblems().front().scene();
    spatial.dimension = 3;
    EXPECT_THROW(mirroredScene(spatial, Mirror::X), Error);
}
