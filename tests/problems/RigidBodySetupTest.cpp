// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_portfolio/problems/RigidBodySetup.h"

#include "ompl_portfolio/core/Error.h"
#include "ompl_portfolio/core/SplitMix64.h"
#include "ompl_portfolio/geometry/OrientedBox2D.h"
#include "ompl_portfolio/problems/MeshExport.h"
#include "ompl_portfolio/problems/Nav2dGenerator.h"
#include "ompl_portfolio/scene/MeshWriter.h"
#include "support/ConcurrentChecks.h"
#include "support/Problems.h"
#include "support/TempDirectory.h"

#include <fcl/geometry/bvh/BVH_model.h>
#include <gtest/gtest.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/goals/GoalSpace.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/base/spaces/SE3StateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>

#include <algorithm>
#include <cmath>
#include <thread>

namespace
{
    using namespace ompl_portfolio;
    using ompl_portfolio::test::TempDirectory;
    namespace ob = ompl::base;

    /// A wall at x = 0.5 across the whole unit square and a 0.1 x 0.03 block robot.
    RigidBodyProblem wallProblem(const TempDirectory &dir)
    {
        writeObj(dir.file("wall.obj"),
                 {{Eigen::Vector3d(0.5, 0.5, 0.0), Eigen::Vector3d(0.04, 1.2, 0.1), 0.0}});
        writeObj(dir.file("block.obj"), {{Eigen::Vector3d::Zero(), Eigen::Vector3d(0.1, 0.03, 0.2), 0.0}});
        RigidBodyProblem problem;
        problem.worldMesh = dir.file("wall.obj");
        problem.robotMesh = dir.file("block.obj");
        problem.start = RigidBodyPose::planar(0.2, 0.5, 0.0);
        problem.goal = RigidBodyPose::planar(0.2, 0.8, 1.0);
        problem.volume = Eigen::AlignedBox3d(Eigen::Vector3d(0.0, 0.0, 0.0), Eigen::Vector3d(1.0, 1.0, 0.0));
        return problem;
    }

    bool se2Valid(const RigidBodyPlanningContext &context, double x, double y, double yaw)
    {
        ob::ScopedState<ob::SE2StateSpace> state(context.si);
        state->setXY(x, y);
        state->setYaw(yaw);
        return context.checker->isValid(state.get());
    }

    bool se3Valid(const RigidBodyPlanningContext &context, const Eigen::Vector3d &p,
                  const Eigen::Quaterniond &q)
    {
        ob::ScopedState<ob::SE3StateSpace> state(context.si);
        state->setXYZ(p.x(), p.y(), p.z());
        state->rotation().w = q.w();
        state->rotation().x = q.x();
        state->rotation().y = q.y();
        state->rotation().z = q.z();
        return context.checker->isValid(state.get());
    }

    TEST(MeshValidityChecker, RobotInTheWallIsInvalidAndFarAwayValid)
    {
        TempDirectory dir;
        const RigidBodyPlanningContext context = makeRigidBodyContext(wallProblem(dir));
        EXPECT_FALSE(se2Valid(context, 0.5, 0.5, 0.0));      // across the wall
        EXPECT_FALSE(se2Valid(context, 0.5, 0.5, M_PI / 2)); // footprint inside the wall's
        EXPECT_FALSE(se2Valid(context, 0.44, 0.3, 0.0));     // tip 0.01 into the wall
        EXPECT_TRUE(se2Valid(context, 0.42, 0.3, 0.0));      // tip 0.01 before it
        EXPECT_TRUE(se2Valid(context, 0.1, 0.1, 0.7));
        EXPECT_FALSE(se2Valid(context, 1.2, 0.5, 0.0)); // outside the volume
        EXPECT_EQ(context.checker->checks(), 6U);
        context.checker->resetChecks();
        EXPECT_EQ(context.checker->checks(), 0U);
    }

    /// RRTConnect's outcome within 5 s, and that its path is valid.
    ob::PlannerStatus solveWithRrtConnect(const RigidBodyPlanningContext &context)
    {
        ompl::geometric::RRTConnect planner(context.si);
        planner.setProblemDefinition(context.pdef);
        planner.setup();
        const ob::PlannerStatus status = planner.ob::Planner::solve(5.0);
        if (status == ob::PlannerStatus::EXACT_SOLUTION)
        {
            const auto *path = context.pdef->getSolutionPath()->as<ompl::geometric::PathGeometric>();
            EXPECT_TRUE(path->check());
        }
        return status;
    }

    TEST(RigidBodySetup, RrtConnectSolvesAnSe2MeshProblem)
    {
        TempDirectory dir;
        const RigidBodyProblem problem = exportNav2dMeshes(test::easyProblem("easy"), dir.path());
        const RigidBodyPlanningContext context = makeRigidBodyContext(problem);
        EXPECT_EQ(solveWithRrtConnect(context), ob::PlannerStatus::EXACT_SOLUTION);
        EXPECT_GT(context.checker->checks(), 0U);
    }

    TEST(RigidBodySetup, RrtConnectSolvesTheSe3WindowRoom)
    {
        TempDirectory dir;
        const RigidBodyPlanningContext context = makeRigidBodyContext(exportWindowRoomMeshes(dir.path()));
        const Eigen::Quaterniond alongY(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()));
        const Eigen::Vector3d window(2.0, 1.0, 1.0);
        EXPECT_FALSE(se3Valid(context, window, alongY)); // 0.8 long, the window is 0.6
        EXPECT_TRUE(se3Valid(context, window, Eigen::Quaterniond::Identity()));
        EXPECT_FALSE(
            se3Valid(context, window + Eigen::Vector3d(0.0, 0.3, 0.0), Eigen::Quaterniond::Identity()));
        EXPECT_EQ(solveWithRrtConnect(context), ob::PlannerStatus::EXACT_SOLUTION);
    }

    TEST(RigidBodySetup, MotionResolutionIsTheProblemsFraction)
    {
        TempDirectory dir;
        RigidBodyProblem problem = wallProblem(dir);
        problem.longestValidSegmentFraction = 0.002;
        EXPECT_DOUBLE_EQ(makeRigidBodyContext(problem).si->getStateValidityCheckingResolution(), 0.002);
    }

    TEST(RigidBodySetup, InconsistentProblemsAreErrors)
    {
        TempDirectory dir;
        const RigidBodyProblem good = wallProblem(dir);
        RigidBodyProblem flat = good;
        flat.volume.max().x() = 0.0;
        EXPECT_THROW(makeRigidBodyContext(flat), Error);
        RigidBodyProblem noAxis = good;
        noAxis.se3 = true;
        noAxis.volume.max().z() = 1.0;
        noAxis.goal.axis = Eigen::Vector3d::Zero();
        EXPECT_THROW(makeRigidBodyContext(noAxis), Error);
        RigidBodyProblem badFraction = good;
        badFraction.longestValidSegmentFraction = 0.0;
        EXPECT_THROW(makeRigidBodyContext(badFraction), Error);
        RigidBodyProblem missingMesh = good;
        missingMesh.worldMesh = dir.file("absent.obj");
        EXPECT_THROW(makeRigidBodyContext(missingMesh), Error);
        auto vectorSpace =
            std::make_shared<ob::SpaceInformation>(std::make_shared<ob::RealVectorStateSpace>(2));
        const auto mesh = toBvh(boxMesh({}));
        EXPECT_THROW(MeshValidityChecker(vectorSpace, mesh, mesh), Error);
    }

    /// OBJ coordinates are single precision.
    void expectNear(const Eigen::Vector3d &actual, const Eigen::Vector3d &expected)
    {
        EXPECT_NEAR((actual - expected).norm(), 0.0, 1e-6)
            << actual.transpose() << " vs " << expected.transpose();
    }

    TEST(MeshScene, Se3SceneHasTheWorldPartsAndTheRobotAtStartAndGoal)
    {
        TempDirectory dir;
        const RigidBodyProblem problem = exportWindowRoomMeshes(dir.path());
        const RigidBodyPlanningContext context = makeRigidBodyContext(problem);
        const Scene scene = makeMeshSceneProvider(problem)->sceneFor(*context.pdef);
        EXPECT_EQ(scene.dimension, 3);
        EXPECT_EQ(scene.objects.size(), 12U);
        EXPECT_EQ(scene.count(ObjectKind::Obstacle), 10U); // 6 room walls + 4 around the window
        ASSERT_EQ(scene.objects.front().kind, ObjectKind::StartPose);
        ASSERT_EQ(scene.objects.back().kind, ObjectKind::GoalPose);
        const WorkspaceObject &start = scene.objects.front();
        expectNear(start.pose.position, Eigen::Vector3d(1.0, 1.0, 1.0));
        EXPECT_NEAR(start.pose.orientation.angularDistance(problem.start.orientation()), 0.0, 1e-9);
        expectNear(start.extents, Eigen::Vector3d(0.8, 0.2, 0.2));
        EXPECT_EQ(start.shape, ShapeKind::Mesh);
        EXPECT_NE(start.geometry, nullptr);
        expectNear(scene.objects.back().pose.position, Eigen::Vector3d(3.0, 1.0, 1.0));
        // The wall below the window: x = 2, full width, 0.7 high.
        const WorkspaceObject &below = scene.objects[7];
        expectNear(below.pose.position, Eigen::Vector3d(2.0, 1.0, 0.35));
        expectNear(below.extents, Eigen::Vector3d(0.1, 2.0, 0.7));
        EXPECT_TRUE(scene.bounds.isApprox(problem.volume));
    }

    TEST(MeshScene, Se2SceneIsPlanarLikeTheNav2dScene)
    {
        TempDirectory dir;
        Nav2dProblem nav2d = test::easyProblem("easy");
        nav2d.start.theta = 0.4;
        const RigidBodyProblem problem = exportNav2dMeshes(nav2d, dir.path());
        const Scene expected = nav2d.scene();
        const Scene scene = makeMeshSceneProvider(problem)->sceneFor(*makeRigidBodyContext(problem).pdef);
        EXPECT_EQ(scene.dimension, 2);
        ASSERT_EQ(scene.objects.size(), expected.objects.size());
        EXPECT_TRUE(scene.bounds.isApprox(expected.bounds));
        for (std::size_t i = 0; i < scene.objects.size(); ++i)
        {
            const WorkspaceObject &a = scene.objects[i], &b = expected.objects[i];
            EXPECT_EQ(a.kind, b.kind) << i;
            EXPECT_NEAR((a.pose.position - b.pose.position).norm(), 0.0, 1e-6) << i;
            EXPECT_NEAR(a.pose.yaw(), b.pose.yaw(), 1e-9) << i;
            EXPECT_NEAR((a.extents - b.extents).norm(), 0.0, 1e-6) << i;
        }
    }

    TEST(MeshValidityChecker, AnOffCentreRobotIsPlacedByItsVertexCentreAsInOmplApp)
    {
        // A wall 0.2 thick across y = 0, and a 0.5 cube robot written at [10, 10.5] x [0, 0.5] x [0, 0.5]
        // (vertex centre (10.25, 0.25, 0.25)). A pose places the centre, so at the origin the cube
        // spans y in [-0.25, 0.25] and crosses the wall; placed "as written" it would be 10 away.
        TempDirectory dir;
        writeObj(dir.file("wall.obj"), {{Eigen::Vector3d::Zero(), Eigen::Vector3d(2.0, 0.2, 2.0), 0.0}});
        writeObj(dir.file("cube.obj"),
                 {{Eigen::Vector3d(10.25, 0.25, 0.25), Eigen::Vector3d(0.5, 0.5, 0.5), 0.0}});
        RigidBodyProblem problem;
        problem.worldMesh = dir.file("wall.obj");
        problem.robotMesh = dir.file("cube.obj");
        problem.se3 = true;
        problem.start.position = Eigen::Vector3d(0, 2, 0);
        problem.goal.position = Eigen::Vector3d(0, -2, 0);
        problem.volume = Eigen::AlignedBox3d(Eigen::Vector3d(-20, -5, -5), Eigen::Vector3d(20, 5, 5));
        const RigidBodyPlanningContext context = makeRigidBodyContext(problem);
        const Eigen::Quaterniond identity = Eigen::Quaterniond::Identity();
        EXPECT_FALSE(se3Valid(context, Eigen::Vector3d(0, 0, 0), identity));
        EXPECT_FALSE(se3Valid(context, Eigen::Vector3d(0, 0.3, 0), identity));   // 0.05 into the wall
        EXPECT_TRUE(se3Valid(context, Eigen::Vector3d(0, 0.4, 0), identity));    // 0.05 before it
        EXPECT_TRUE(se3Valid(context, Eigen::Vector3d(-10.25, 0, 0), identity)); // as written: in the wall
        // Turning about the centre: 90 degrees about x keeps the cube where it is.
        EXPECT_TRUE(se3Valid(context, Eigen::Vector3d(0, 0.4, 0),
                             Eigen::Quaterniond(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX()))));

        // The scene the portfolio sees has the robot's box centred on the pose too.
        const Scene scene = makeMeshSceneProvider(problem)->sceneFor(*context.pdef);
        ASSERT_FALSE(scene.objects.empty());
        expectNear(scene.objects.front().pose.position, Eigen::Vector3d(0, 2, 0));
        expectNear(scene.objects.front().extents, Eigen::Vector3d(0.5, 0.5, 0.5));
    }

    TEST(MeshScene, RobotObjectIsItsBoundingBoxPlacedByTheState)
    {
        TempDirectory dir;
        RigidBodyProblem problem = wallProblem(dir);
        // A robot mesh written 0.1 ahead of its file's origin: as in OMPL.app the robot frame is
        // its vertex centre, so the box sits on the pose.
        writeObj(dir.file("offset.obj"),
                 {{Eigen::Vector3d(0.1, 0.0, 0.0), Eigen::Vector3d(0.1, 0.03, 0.2), 0.0}});
        problem.robotMesh = dir.file("offset.obj");
        problem.start = RigidBodyPose::planar(0.2, 0.3, M_PI / 2);
        const Scene scene = makeMeshSceneProvider(problem)->sceneFor(*makeRigidBodyContext(problem).pdef);
        ASSERT_EQ(scene.objects.size(), 3U);
        const WorkspaceObject &start = scene.objects.front();
        expectNear(start.pose.position, Eigen::Vector3d(0.2, 0.3, 0.0));
        EXPECT_NEAR(start.pose.yaw(), M_PI / 2, 1e-12);
        expectNear(start.extents, Eigen::Vector3d(0.1, 0.03, 0.0));
        EXPECT_EQ(scene.objects[1].name, "box0/0");
        expectNear(scene.objects[1].extents, Eigen::Vector3d(0.04, 1.2, 0.0)); // planar: no thickness
        const auto *geometry = dynamic_cast<const MeshBvh *>(start.geometry.get());
        ASSERT_NE(geometry, nullptr);
        expectNear(geometry->aabb_local.center(), Eigen::Vector3d::Zero());
    }

    TEST(MeshScene, WrongSpaceOrGoalTypeIsAnError)
    {
        TempDirectory dir;
        const RigidBodyProblem se3Problem = exportWindowRoomMeshes(dir.file("room"));
        const RigidBodyProblem se2Problem = exportNav2dMeshes(test::easyProblem("easy"), dir.file("nav2d"));
        const auto se2Context = makeRigidBodyContext(se2Problem);
        EXPECT_THROW(makeMeshSceneProvider(se3Problem)->sceneFor(*se2Context.pdef), Error);

        ob::ProblemDefinition spaceGoal(se2Context.si);
        ob::ScopedState<> start(se2Context.si);
        start = se2Context.pdef->getStartState(0);
        spaceGoal.addStartState(start);
        spaceGoal.setGoal(std::make_shared<ob::GoalSpace>(se2Context.si));
        const auto providerPtr = makeMeshSceneProvider(se2Problem);
        const SceneProvider &provider = *providerPtr;
        EXPECT_THROW(provider.sceneFor(spaceGoal), Error);

        ob::ProblemDefinition noStart(se2Context.si);
        noStart.setGoalState(start);
        EXPECT_THROW(provider.sceneFor(noStart), Error);

        auto vectorSpace =
            std::make_shared<ob::SpaceInformation>(std::make_shared<ob::RealVectorStateSpace>(2));
        EXPECT_THROW(provider.sceneFor(ob::ProblemDefinition(vectorSpace)), Error);
    }

    TEST(MeshValidityChecker, ConcurrentChecksGiveTheSerialAnswers)
    {
        TempDirectory dir;
        const RigidBodyPlanningContext context = makeRigidBodyContext(exportWindowRoomMeshes(dir.path()));
        const int perThread = 1500;
        test::expectConcurrentChecksGiveTheSerialAnswers(context.si, *context.checker, perThread, [] {});
        EXPECT_EQ(context.checker->checks(), 4U * perThread);
    }

    bool satCollisionFree(const Nav2dProblem &problem, const PlanarPose &pose, double grow)
    {
        const OrientedBox2D block({pose.x, pose.y}, pose.theta,
                                  {0.5 * problem.robotWidth + grow, 0.5 * problem.robotHeight + grow});
        for (const PlanarBox &obstacle : problem.obstacles)
            if (block.intersects(obstacle.toOrientedBox()))
                return false;
        return true;
    }

    TEST(MeshValidityChecker, AgreesWithTheExactPlanarCheckerOnAnExportedNav2dProblem)
    {
        TempDirectory dir;
        const Nav2dProblem nav2d = Nav2dGenerator().generate(2026, 3);
        ASSERT_GE(nav2d.obstacles.size(), 4U);
        const RigidBodyPlanningContext context = makeRigidBodyContext(exportNav2dMeshes(nav2d, dir.path()));
        // Poses within this distance of touching may go either way: OBJ coordinates are single
        // precision and FCL's triangle tests have their own tolerances.
        const double band = 1e-4;
        SplitMix64 rng(7);
        int valid = 0, invalid = 0, nearContact = 0, disagreements = 0;
        for (int i = 0; i < 4000; ++i)
        {
            const PlanarPose pose{rng.uniform(nav2d.xMin, nav2d.xMax), rng.uniform(nav2d.yMin, nav2d.yMax),
                                  rng.uniform(-M_PI, M_PI)};
            const bool free = satCollisionFree(nav2d, pose, 0.0);
            if (satCollisionFree(nav2d, pose, -band) != satCollisionFree(nav2d, pose, band))
            {
                ++nearContact;
                continue;
            }
            (free ? valid : invalid)++;
            if (se2Valid(context, pose.x, pose.y, pose.theta) != free)
            {
                ++disagreements;
                ADD_FAILURE() << "pose (" << pose.x << ", " << pose.y << ", " << pose.theta << "): SAT says "
                              << (free ? "free" : "colliding");
            }
        }
        EXPECT_EQ(disagreements, 0);
        EXPECT_GT(valid, 1000);
        EXPECT_GT(invalid, 300);
        EXPECT_LT(nearContact, 40);
    }
} // namespace
