// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_portfolio/scene/OctomapSceneProvider.h"

#include "ompl_portfolio/core/Error.h"
#include "ompl_portfolio/planning/PortfolioPlanner.h"
#include "ompl_portfolio/scene/Octree.h"
#include "ompl_portfolio/scene/RigidBodySceneProvider.h"
#include "ompl_portfolio/scene/SensedScene.h"
#include "support/TempDirectory.h"

#include <gtest/gtest.h>
#include <octomap/OcTree.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/SE3StateSpace.h>

namespace
{
    using namespace ompl_portfolio;
    namespace ob = ompl::base;

    /// Removes the registered provider again, so tests do not see each other's.
    struct RegisteredOctomap
    {
        explicit RegisteredOctomap(std::shared_ptr<const OctomapSceneProvider> provider)
        {
            registerOctomapSceneProvider(std::move(provider));
        }
        ~RegisteredOctomap() { sceneProviders().remove(kOctomapSceneProviderName); }
    };

    TEST(OctomapSceneProvider, TheRegisteredProviderGivesTheBodyAndTheSegmentedObstacles)
    {
        const test::TempDirectory dir;
        Scene truth;
        truth.dimension = 3;
        truth.bounds = Eigen::AlignedBox3d(Eigen::Vector3d::Zero(), Eigen::Vector3d::Ones());
        for (double x : {0.3, 0.7})
        {
            WorkspaceObject box;
            box.name = "box";
            box.pose.position = Eigen::Vector3d(x, 0.5, 0.5);
            box.extents = Eigen::Vector3d(0.2, 0.2, 0.2);
            truth.objects.push_back(box);
        }
        SensingParameters sensing;
        sensing.camera.width = 120;
        sensing.camera.height = 90;
        writeOctree(*senseAndSegment(truth, sensing, 0.025).octree, dir.file("two.bt"));

        const auto world = loadOctreeWorld(dir.file("two.bt"));
        ASSERT_EQ(world->obstacles.size(), 2u);
        EXPECT_EQ(world->source, dir.file("two.bt"));
        EXPECT_TRUE(world->knownBounds.contains(Eigen::Vector3d(0.3, 0.5, 0.5)));
        WorkspaceObject body;
        body.extents = Eigen::Vector3d(0.1, 0.05, 0.05);
        auto robot = std::make_shared<RigidBodySceneProvider>(true, truth.bounds,
                                                              std::vector<WorkspaceObject>{}, body);
        const RegisteredOctomap registered(std::make_shared<OctomapSceneProvider>(world, robot));

        auto space = std::make_shared<ob::SE3StateSpace>();
        ob::RealVectorBounds bounds(3);
        bounds.setLow(0.0);
        bounds.setHigh(1.0);
        space->setBounds(bounds);
        auto si = std::make_shared<ob::SpaceInformation>(space);
        si->setStateValidityChecker([](const ob::State *) { return true; });
        si->setup();
        ob::ScopedState<ob::SE3StateSpace> start(space), goal(space);
        start->setXYZ(0.1, 0.1, 0.1);
        start->rotation().setIdentity();
        goal->setXYZ(0.9, 0.9, 0.9);
        goal->rotation().setIdentity();
        ob::ProblemDefinition pdef(si);
        pdef.setStartAndGoalStates(start, goal);

        const Scene scene = sceneProviders().get(kOctomapSceneProviderName)->sceneFor(pdef);
        ASSERT_EQ(scene.objects.size(), 4u);
        EXPECT_EQ(scene.objects.front().kind, ObjectKind::StartPose);
        EXPECT_EQ(scene.objects[1].kind, ObjectKind::Obstacle);
        EXPECT_EQ(scene.objects[2].kind, ObjectKind::Obstacle);
        EXPECT_EQ(scene.objects.back().kind, ObjectKind::GoalPose);
        EXPECT_EQ(scene.dimension, 3);

        // The portfolio finds it by name.
        PortfolioPlanner portfolio(si);
        EXPECT_NO_THROW(portfolio.setSceneProviderName(kOctomapSceneProviderName));

        EXPECT_THROW(OctomapSceneProvider(nullptr, robot), Error);
        EXPECT_THROW(OctomapSceneProvider(world, nullptr), Error);
        EXPECT_THROW(loadOctreeWorld(dir.file("missing.bt")), Error);
    }
} // namespace
