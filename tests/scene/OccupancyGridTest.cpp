// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_portfolio/core/Error.h"
#include "ompl_portfolio/problems/Nav2dGenerator.h"
#include "ompl_portfolio/scene/OccupancyGrid.h"

#include "support/Problems.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace ompl_portfolio;

TEST(OccupancyGrid, MarksCellsWhoseCentreLiesInAnObstacle)
{
    // Workspace [0, 0.9]^2 at 3 x 3: cell centres at 0.15, 0.45, 0.75 on each axis.
    Nav2dProblem problem = test::openProblem("grid");
    // Covers x in [0.4, 0.5], y in [0, 0.5]: centres (0.45, 0.15) and (0.45, 0.45).
    problem.obstacles.push_back(PlanarBox{PlanarPose{0.45, 0.25, 0.0}, 0.1, 0.5});
    // Rotated by 90 degrees: covers x in [0.6, 0.9], y in [0.7, 0.8]: centre (0.75, 0.75).
    problem.obstacles.push_back(PlanarBox{PlanarPose{0.75, 0.75, M_PI / 2}, 0.1, 0.3});
    const std::vector<float> grid = occupancyGrid(problem.scene(), GridOptions{3, 1});
    // Index j * 3 + i, i along x, j along y.
    const std::vector<float> expected{0, 1, 0, //
                                      0, 1, 0, //
                                      0, 0, 1};
    EXPECT_EQ(grid, expected);
    // The moving body's start and goal are not obstacles: an open scene is empty.
    const std::vector<float> open = occupancyGrid(test::openProblem("open").scene(), GridOptions{4, 3});
    EXPECT_EQ(open, std::vector<float>(16, 0.0f));
}

TEST(OccupancyGrid, CellsHoldTheFractionOfTheirSamplesInsideObstacles)
{
    // One cell over [0, 0.9]^2 with 3 x 3 samples at 0.15, 0.45, 0.75 per axis.
    Nav2dProblem problem = test::openProblem("samples");
    problem.obstacles.push_back(PlanarBox{PlanarPose{0.45, 0.45, 0.0}, 0.1, 2.0}); // column x = 0.45
    EXPECT_EQ(occupancyGrid(problem.scene(), GridOptions{1, 3}), std::vector<float>{3.0f / 9.0f});
    problem.obstacles.push_back(PlanarBox{PlanarPose{0.75, 0.75, 0.0}, 0.1, 0.1}); // + point (0.75, 0.75)
    EXPECT_EQ(occupancyGrid(problem.scene(), GridOptions{1, 3}), std::vector<float>{4.0f / 9.0f});
}

TEST(OccupancyGrid, EveryGeneratedBarrierShowsWithTheDefaultSampling)
{
    // 32 cells over 0.9 are 0.028 wide, but barriers can be 0.02 thick: with one sample per
    // cell some vanish (seed 12 has one of 0.0274), with the default 4 x 4 none does.
    int missedByCentres = 0;
    for (std::uint64_t seed = 0; seed < 20; ++seed)
    {
        const Nav2dProblem problem = Nav2dGenerator().generate(5, seed);
        const std::vector<float> sampled = occupancyGrid(problem.scene(), GridOptions{});
        const std::vector<float> centres = occupancyGrid(problem.scene(), GridOptions{32, 1});
        for (const PlanarBox &box : problem.obstacles)
        {
            const int i = static_cast<int>(box.pose.x / 0.9 * 32);
            const int j = std::min(31, static_cast<int>(box.pose.y / 0.9 * 32));
            const std::size_t cell = static_cast<std::size_t>(j * 32 + i);
            EXPECT_GT(sampled[cell], 0.0f)
                << "seed " << seed << ": an obstacle at x " << box.pose.x << " is missing";
            bool centreHit = false;
            for (int di = -1; di <= 1; ++di)
                centreHit = centreHit || (i + di >= 0 && i + di < 32 && centres[cell + di] > 0.0f);
            missedByCentres += centreHit ? 0 : 1;
        }
    }
    EXPECT_GT(missedByCentres, 0);
}

TEST(OccupancyGrid, StartAndGoalAreNormalised)
{
    Nav2dProblem problem = test::openProblem("poses");
    problem.start = PlanarPose{0.0, 0.0, M_PI / 2};
    problem.goal = PlanarPose{0.45, 0.9, -M_PI / 4};
    const auto inputs = normalisedStartGoal(problem.scene());
    const float expected[6] = {-1.0f, -1.0f, 0.5f, 0.0f, 1.0f, -0.25f};
    for (int k = 0; k < 6; ++k)
        EXPECT_NEAR(inputs[static_cast<std::size_t>(k)], expected[k], 1e-6f) << k;
}

TEST(OccupancyGrid, RejectsScenesItCannotRasterise)
{
    Scene scene = test::openProblem("bad").scene();
    EXPECT_THROW(occupancyGrid(scene, GridOptions{0, 1}), Error);
    EXPECT_THROW(occupancyGrid(scene, GridOptions{8, 0}), Error);
    scene.dimension = 3;
    EXPECT_THROW(occupancyGrid(scene, GridOptions{}), Error);
    Scene noGoal = test::openProblem("bad").scene();
    noGoal.objects.pop_back();
    EXPECT_THROW(normalisedStartGoal(noGoal), Error);
}

TEST(SceneFingerprint, EqualScenesAgreeAndAnyChangeDiffers)
{
    const Nav2dProblem problem = Nav2dGenerator().generate(5, 3);
    const std::uint64_t h = sceneFingerprint(problem.scene());
    EXPECT_EQ(sceneFingerprint(problem.scene()), h);
    Nav2dProblem moved = problem;
    moved.obstacles[0].pose.y += 1e-12;
    EXPECT_NE(sceneFingerprint(moved.scene()), h);
    Nav2dProblem turned = problem;
    turned.goal.theta += 1e-9;
    EXPECT_NE(sceneFingerprint(turned.scene()), h);
    Nav2dProblem renamed = problem;
    renamed.id = "another-name";
    EXPECT_EQ(sceneFingerprint(renamed.scene()), h);
}
