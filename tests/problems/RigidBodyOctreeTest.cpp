// SPDX-License-Identifier: BSD-3-Clause
// Planning a rigid body against an octree (RigidBodySetup.h: OctreeValidityChecker,
// makeRigidBodyOctreeContext), and from a .cfg whose scene is a .bt file.
#include "ompl_portfolio/problems/RigidBodySetup.h"

#include "ompl_portfolio/benchmark/BenchmarkConfig.h"
#include "ompl_portfolio/benchmark/BenchmarkExperiments.h"
#include "ompl_portfolio/core/Error.h"
#include "ompl_portfolio/core/SplitMix64.h"
#include "ompl_portfolio/scene/MeshWriter.h"
#include "ompl_portfolio/scene/Octree.h"
#include "ompl_portfolio/scene/SensedScene.h"
#include "support/TempDirectory.h"

#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/narrowphase/distance.h>
#include <gtest/gtest.h>
#include <octomap/OcTree.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/spaces/SE3StateSpace.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>

#include <cmath>
#include <fstream>

namespace
{
    using namespace ompl_portfolio;
    namespace ob = ompl::base;

    constexpr double kResolution = 0.02;
    constexpr double kNoise = 0.002;
    const Eigen::Vector3d kRobot(0.16, 0.06, 0.06);

    struct Box
    {
        Eigen::Vector3d centre;
        Eigen::Vector3d size;
        double yaw;
        Eigen::Isometry3d frame() const
        {
            Eigen::Isometry3d f = Eigen::Isometry3d::Identity();
            f.translate(centre);
            f.rotate(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
            return f;
        }
    };

    /// Three boxes side by side in the unit cube, none above another (every top face is seen).
    const std::vector<Box> &boxes()
    {
        static const std::vector<Box> b{{{0.3, 0.3, 0.3}, {0.2, 0.2, 0.2}, 0.0},
                                        {{0.72, 0.3, 0.35}, {0.15, 0.25, 0.3}, 0.3},
                                        {{0.5, 0.75, 0.3}, {0.3, 0.14, 0.2}, 0.0}};
        return b;
    }

    Scene trueScene()
    {
        Scene scene;
        scene.dimension = 3;
        scene.bounds = Eigen::AlignedBox3d(Eigen::Vector3d::Zero(), Eigen::Vector3d::Ones());
        for (const Box &box : boxes())
        {
            WorkspaceObject object;
            object.name = "box";
            object.pose.position = box.centre;
            object.pose.orientation =
                Eigen::Quaterniond(Eigen::AngleAxisd(box.yaw, Eigen::Vector3d::UnitZ()));
            object.extents = box.size;
            scene.objects.push_back(object);
        }
        return scene;
    }

    std::shared_ptr<octomap::OcTree> sensedOctree()
    {
        SensingParameters sensing;
        sensing.camera.width = 200;
        sensing.camera.height = 150;
        sensing.camera.depthNoise = kNoise;
        return octreeFromScans(senseScene(trueScene(), sensing), kResolution);
    }

    RigidBodyProblem unitCubeProblem()
    {
        RigidBodyProblem problem;
        problem.se3 = true;
        problem.volume = Eigen::AlignedBox3d(Eigen::Vector3d::Zero(), Eigen::Vector3d::Ones());
        problem.start.position = Eigen::Vector3d(0.08, 0.08, 0.9);
        problem.goal.position = Eigen::Vector3d(0.92, 0.92, 0.9);
        return problem;
    }

    Eigen::Quaterniond randomRotation(SplitMix64 &rng)
    {
        const double u1 = rng.unit(), u2 = rng.unit(), u3 = rng.unit();
        const double a = std::sqrt(1.0 - u1), b = std::sqrt(u1);
        return Eigen::Quaterniond(b * std::cos(2.0 * M_PI * u3), a * std::sin(2.0 * M_PI * u2),
                                  a * std::cos(2.0 * M_PI * u2), b * std::sin(2.0 * M_PI * u3));
    }

    bool valid(const ob::StateValidityChecker &checker, const ob::SpaceInformationPtr &si,
               const Eigen::Vector3d &p, const Eigen::Quaterniond &q)
    {
        ob::ScopedState<ob::SE3StateSpace> state(si);
        state->setXYZ(p.x(), p.y(), p.z());
        state->rotation().w = q.w();
        state->rotation().x = q.x();
        state->rotation().y = q.y();
        state->rotation().z = q.z();
        return checker.isValid(state.get());
    }

    TEST(RigidBodyOctree, OctreeCheckerAgreesWithTheBoxWorldAwayFromSurfaces)
    {
        const RigidBodyProblem problem = unitCubeProblem();
        TriangleMesh world;
        for (const Box &box : boxes())
            world.append(boxMesh(MeshBox{Eigen::Vector3d::Zero(), box.size, 0.0}),
                         Eigen::Affine3d(box.frame().matrix()));
        const RigidBodyPlanningContext truth = makeRigidBodyContext(
            problem, toBvh(boxMesh(MeshBox{Eigen::Vector3d::Zero(), kRobot, 0.0})), toBvh(world));
        const auto octree = std::make_shared<OctreeCollisionModel>(sensedOctree());
        const RigidBodyOctreeContext sensedBox =
            makeRigidBodyOctreeContext(problem, std::make_shared<fcl::Boxd>(kRobot), octree);
        const RigidBodyOctreeContext sensedMesh = makeRigidBodyOctreeContext(
            problem, toBvh(boxMesh(MeshBox{Eigen::Vector3d::Zero(), kRobot, 0.0})), octree);

        // Away from surfaces: further than a voxel diagonal plus 4 noise deviations from every
        // box, or with the robot's centre on a (seen) top face at least that far from its edges.
        const double margin = std::sqrt(3.0) * kResolution + 4.0 * kNoise;
        SplitMix64 rng(11);
        int clear = 0;
        for (int i = 0; i < 400; ++i)
        {
            const Eigen::Vector3d p(rng.uniform(0.05, 0.95), rng.uniform(0.05, 0.95),
                                    rng.uniform(0.05, 0.95));
            const Eigen::Quaterniond q = randomRotation(rng);
            Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
            pose.translate(p);
            pose.rotate(q);
            double distance = std::numeric_limits<double>::infinity();
            for (const Box &box : boxes())
            {
                fcl::DistanceResultd result;
                fcl::distance(std::make_shared<fcl::Boxd>(kRobot).get(), pose,
                              std::make_shared<fcl::Boxd>(box.size).get(), box.frame(),
                              fcl::DistanceRequestd(), result);
                distance = std::min(distance, result.min_distance);
            }
            if (distance <= margin)
                continue;
            ++clear;
            EXPECT_TRUE(valid(*truth.checker, truth.si, p, q));
            EXPECT_TRUE(valid(*sensedBox.checker, sensedBox.si, p, q)) << p.transpose();
            EXPECT_TRUE(valid(*sensedMesh.checker, sensedMesh.si, p, q)) << p.transpose();
        }
        EXPECT_GT(clear, 100);
        for (int i = 0; i < 150; ++i)
        {
            const Box &box = boxes()[i % boxes().size()];
            const Eigen::Vector3d onTop =
                box.frame() * Eigen::Vector3d(rng.uniform(-0.5, 0.5) * (box.size.x() - 2.0 * margin),
                                              rng.uniform(-0.5, 0.5) * (box.size.y() - 2.0 * margin),
                                              0.5 * box.size.z());
            const Eigen::Quaterniond q = randomRotation(rng);
            EXPECT_FALSE(valid(*truth.checker, truth.si, onTop, q));
            EXPECT_FALSE(valid(*sensedBox.checker, sensedBox.si, onTop, q)) << onTop.transpose();
            EXPECT_FALSE(valid(*sensedMesh.checker, sensedMesh.si, onTop, q)) << onTop.transpose();
        }
        EXPECT_EQ(sensedBox.checker->checks(), sensedMesh.checker->checks());
        EXPECT_THROW(OctreeValidityChecker(truth.si, nullptr, octree), Error);
        EXPECT_THROW(OctreeCollisionModel(nullptr), Error);
    }

    TEST(RigidBodyOctree, ACfgWithAnOctomapIsPlannedFromTheOctreeAlone)
    {
        const test::TempDirectory dir;
        writeOctree(*sensedOctree(), dir.file("map.bt"));
        writeObj(dir.file("robot.obj"), {MeshBox{Eigen::Vector3d::Zero(), kRobot, 0.0}});
        std::ofstream(dir.file("sensed.cfg"))
            << "[problem]\nname = sensed\nrobot = robot.obj\noctomap = map.bt\n"
               "start.x = 0.08\nstart.y = 0.08\nstart.z = 0.9\nstart.theta = 0\n"
               "start.axis.x = 0\nstart.axis.y = 0\nstart.axis.z = 1\n"
               "goal.x = 0.92\ngoal.y = 0.92\ngoal.z = 0.1\ngoal.theta = 0\n"
               "goal.axis.x = 0\ngoal.axis.y = 0\ngoal.axis.z = 1\n"
               "volume.min.x = 0\nvolume.min.y = 0\nvolume.min.z = 0\n"
               "volume.max.x = 1\nvolume.max.y = 1\nvolume.max.z = 1\n"
               "[planner]\nrrtconnect =\n";
        std::vector<BenchmarkExperiment> experiments =
            experimentsOf(loadBenchmarkConfig(dir.file("sensed.cfg")));
        ASSERT_EQ(experiments.size(), 1u);
        BenchmarkExperiment &experiment = experiments[0];
        EXPECT_EQ(experiment.properties.at("octomap"), "map.bt");
        const Scene scene = experiment.scene->sceneFor(*experiment.setup->getProblemDefinition());
        EXPECT_EQ(scene.count(ObjectKind::Obstacle), 3u);
        EXPECT_EQ(scene.count(ObjectKind::StartPose), 1u);
        EXPECT_EQ(sceneProviders().get(kOctomapSceneProviderName), experiment.scene);

        experiment.setup->setPlanner(
            std::make_shared<ompl::geometric::RRTConnect>(experiment.setup->getSpaceInformation()));
        EXPECT_EQ(experiment.setup->solve(10.0), ob::PlannerStatus::EXACT_SOLUTION);
        EXPECT_GT(experiment.takeValidityChecks(), 0u);
        sceneProviders().remove(kOctomapSceneProviderName);

        // A goal inside an occupied voxel is named as such.
        ob::ScopedState<ob::SE3StateSpace> onTop(experiment.setup->getSpaceInformation());
        onTop->setXYZ(0.3, 0.3, 0.4);
        onTop->rotation().setIdentity();
        EXPECT_EQ(experiment.collidesWith(onTop.get()), "occupied voxels of map.bt");

        std::ofstream(dir.file("broken.bt")) << "# Octomap OcTree binary file\nid OcTree\n";
        std::ofstream(dir.file("broken.cfg"))
            << "[problem]\nname = b\nrobot = robot.obj\noctomap = broken.bt\n"
               "start.x = 0.1\nstart.y = 0.1\nstart.theta = 0\n"
               "goal.x = 0.9\ngoal.y = 0.9\ngoal.theta = 0\n[planner]\nrrt=\n";
        try
        {
            experimentsOf(loadBenchmarkConfig(dir.file("broken.cfg")));
            ADD_FAILURE() << "no error for a broken octree";
        }
        catch (const Error &e)
        {
            EXPECT_NE(std::string(e.what()).find("broken.bt"), std::string::npos) << e.what();
        }
    }
} // namespace
