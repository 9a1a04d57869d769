// SPDX-License-Identifier: BSD-3-Clause
// A plain OMPL program that plans with the PortfolioPlanner exactly as with any OMPL planner:
// SimpleSetup, setPlanner, solve. The program owns its problem: an SE(2) space, a block among
// rectangular obstacles and its own validity checker. It registers a scene provider that tells the
// planner where the obstacles are; the runtime model is the one compiled into the library. It
// links only the runtime library, ompl_portfolio::ompl_portfolio. Built against the installed
// package by `scripts/test` (ctest PackageConsumer).
#include <ompl_portfolio/geometry/OrientedBox2D.h>
#include <ompl_portfolio/planning/PortfolioPlanner.h>
#include <ompl_portfolio/scene/RigidBodySceneProvider.h>

#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/geometric/SimpleSetup.h>

#include <cstdio>
#include <vector>

namespace
{
    /// A rectangle: centre, rotation and full side lengths.
    struct Box
    {
        double x, y, theta, width, height;
    };

    /// The block (0.1 x 0.03) must get from the lower left to the upper right through two walls
    /// with one gap each (reaching past the workspace, so the block cannot slip around an end).
    /// A problem like those the compiled-in model was trained on (the nav2d family): one unlike
    /// them is outside the model's applicability record and gets the fallback planner instead.
    const std::vector<Box> kObstacles = {
        {0.30, 0.065, 0.0, 0.04, 0.27}, // first wall, below its gap (y 0.2 .. 0.3)
        {0.30, 0.635, 0.0, 0.04, 0.67}, // first wall, above its gap
        {0.60, 0.24, 0.0, 0.03, 0.62},  // second wall, below its gap (y 0.55 .. 0.65)
        {0.60, 0.81, 0.0, 0.03, 0.32},  // second wall, above its gap
    };
    constexpr double kBlockWidth = 0.1, kBlockHeight = 0.03;

    ompl_portfolio::OrientedBox2D orientedBox(const Box &b)
    {
        return ompl_portfolio::OrientedBox2D({b.x, b.y}, b.theta, {0.5 * b.width, 0.5 * b.height});
    }
} // namespace

int main()
{
    auto space = std::make_shared<ompl::base::SE2StateSpace>();
    ompl::base::RealVectorBounds bounds(2);
    bounds.setLow(0.0);
    bounds.setHigh(0.9);
    space->setBounds(bounds);

    ompl::geometric::SimpleSetup setup(space);
    std::vector<ompl_portfolio::OrientedBox2D> obstacles;
    for (const Box &b : kObstacles)
        obstacles.push_back(orientedBox(b));
    setup.setStateValidityChecker(
        [&obstacles, &space](const ompl::base::State *state)
        {
            const auto *s = state->as<ompl::base::SE2StateSpace::StateType>();
            if (!space->satisfiesBounds(state))
                return false;
            const ompl_portfolio::OrientedBox2D block({s->getX(), s->getY()}, s->getYaw(),
                                                      {0.5 * kBlockWidth, 0.5 * kBlockHeight});
            for (const auto &obstacle : obstacles)
                if (obstacle.intersects(block))
                    return false;
            return true;
        });
    setup.getSpaceInformation()->setStateValidityCheckingResolution(0.01 / space->getMaximumExtent());

    ompl::base::ScopedState<ompl::base::SE2StateSpace> start(space), goal(space);
    start->setXY(0.1, 0.05);
    start->setYaw(0.3);
    goal->setXY(0.8, 0.85);
    goal->setYaw(1.2);
    setup.setStartAndGoalStates(start, goal);

    // What the predictor sees: the obstacles, and the block at the start and at the goal.
    std::vector<ompl_portfolio::WorkspaceObject> world;
    for (std::size_t i = 0; i < kObstacles.size(); ++i)
    {
        ompl_portfolio::WorkspaceObject object;
        object.name = "obstacle" + std::to_string(i);
        object.pose = ompl_portfolio::Pose::planar(kObstacles[i].x, kObstacles[i].y, kObstacles[i].theta);
        object.extents = Eigen::Vector3d(kObstacles[i].width, kObstacles[i].height, 0.0);
        world.push_back(object);
    }
    ompl_portfolio::WorkspaceObject block;
    block.extents = Eigen::Vector3d(kBlockWidth, kBlockHeight, 0.0);
    const Eigen::AlignedBox3d workspace(Eigen::Vector3d(0.0, 0.0, 0.0), Eigen::Vector3d(0.9, 0.9, 0.0));
    ompl_portfolio::sceneProviders().add(
        "workspace",
        std::make_shared<ompl_portfolio::RigidBodySceneProvider>(false, workspace, world, block));

    setup.setPlanner(std::make_shared<ompl_portfolio::PortfolioPlanner>(setup.getSpaceInformation()));
    const ompl::base::PlannerStatus status = setup.solve(5.0);
    const auto &portfolio = *setup.getPlanner()->as<ompl_portfolio::PortfolioPlanner>();
    const auto &selection = portfolio.lastSelection();
    std::printf("drop-in %s by %s%s\n", status.asString().c_str(), selection.ranking.front().c_str(),
                selection.fallbackReason.empty() ? " (predicted)" : " (fallback)");
    return status == ompl::base::PlannerStatus::EXACT_SOLUTION && selection.fallbackReason.empty() ? 0 : 1;
}
