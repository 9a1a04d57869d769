// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_portfolio/problems/Nav2dFamily.h"
#include "ompl_portfolio/problems/MeshExport.h"

#include "ompl_portfolio/core/Error.h"
#include "ompl_portfolio/problems/ProblemFile.h"
#include "ompl_portfolio/scene/MeshLoader.h"
#include "support/Problems.h"
#include "support/TempDirectory.h"

#include <fcl/geometry/bvh/BVH_model.h>
#include <gtest/gtest.h>

#include <cmath>

namespace
{
    using namespace ompl_portfolio;
    using ompl_portfolio::test::readBytes;
    using ompl_portfolio::test::TempDirectory;

    TEST(RigidBodyProblem, CfgSectionHasOmplAppKeys)
    {
        RigidBodyProblem problem;
        problem.worldMesh = "world.obj";
        problem.robotMesh = "robot.obj";
        problem.se3 = true;
        problem.start.position = Eigen::Vector3d(1.0, 2.0, 3.0);
        problem.start.theta = 0.5;
        problem.goal.position = Eigen::Vector3d(4.0, 5.0, 6.0);
        problem.goal.axis = Eigen::Vector3d(1.0, 0.0, 0.0);
        problem.volume =
            Eigen::AlignedBox3d(Eigen::Vector3d(-1.0, -2.0, -3.0), Eigen::Vector3d(7.0, 8.0, 9.0));
        problem.longestValidSegmentFraction = 0.01;
        EXPECT_EQ(toCfgProblemSection(problem, "demo"),
                  "[problem]\nname = demo\nworld = world.obj\nrobot = robot.obj\n"
                  "start.x = 1\nstart.y = 2\nstart.z = 3\nstart.theta = 0.5\n"
                  "start.axis.x = 0\nstart.axis.y = 0\nstart.axis.z = 1\n"
                  "goal.x = 4\ngoal.y = 5\ngoal.z = 6\ngoal.theta = 0\n"
                  "goal.axis.x = 1\ngoal.axis.y = 0\ngoal.axis.z = 0\n"
                  "volume.min.x = -1\nvolume.min.y = -2\nvolume.min.z = -3\n"
                  "volume.max.x = 7\nvolume.max.y = 8\nvolume.max.z = 9\n"
                  "longest_valid_segment_fraction = 0.01\n");
        problem.se3 = false;
        problem.longestValidSegmentFraction.reset();
        EXPECT_EQ(toCfgProblemSection(problem, "flat"),
                  "[problem]\nname = flat\nworld = world.obj\nrobot = robot.obj\n"
                  "start.x = 1\nstart.y = 2\nstart.theta = 0.5\ngoal.x = 4\ngoal.y = 5\ngoal.theta = 0\n"
                  "volume.min.x = -1\nvolume.min.y = -2\nvolume.max.x = 7\nvolume.max.y = 8\n");
    }

    TEST(MeshExport, Nav2dProblemBecomesExtrudedBoxesAndItsProblemSection)
    {
        TempDirectory dir;
        const Nav2dProblem nav2d = test::easyProblem("easy");
        const RigidBodyProblem problem = exportNav2dMeshes(nav2d, dir.file("out/easy"));
        EXPECT_EQ(problem.worldMesh, dir.file("out/easy/world.obj"));
        EXPECT_EQ(problem.robotMesh, dir.file("out/easy/robot.obj"));
        EXPECT_FALSE(problem.se3);
        EXPECT_DOUBLE_EQ(problem.start.position.x(), nav2d.start.x);
        EXPECT_DOUBLE_EQ(problem.goal.theta, nav2d.goal.theta);

        const auto obstacles = loadMeshObjects(problem.worldMesh, ObjectKind::Obstacle);
        ASSERT_EQ(obstacles.size(), nav2d.obstacles.size());
        for (std::size_t i = 0; i < obstacles.size(); ++i)
        {
            const PlanarBox &box = nav2d.obstacles[i];
            EXPECT_NEAR((obstacles[i].pose.position - Eigen::Vector3d(box.pose.x, box.pose.y, 0.0)).norm(),
                        0.0, 1e-6);
            EXPECT_NEAR(
                (obstacles[i].extents - Eigen::Vector3d(box.width, box.height, kNav2dWorldThickness)).norm(),
                0.0, 1e-6);
        }
        const auto robot = loadMesh(problem.robotMesh);
        EXPECT_NEAR((robot->aabb_local.max_ - Eigen::Vector3d(0.05, 0.015, 0.1)).norm(), 0.0, 1e-6);
        EXPECT_EQ(readBytes(dir.file("out/easy/problem.cfg")),
                  "[problem]\nname = easy\nworld = world.obj\nrobot = robot.obj\n"
                  "start.x = 0.2\nstart.y = 0\nstart.theta = 0\ngoal.x = 0.7\ngoal.y = 0.9\ngoal.theta = 0\n"
                  "volume.min.x = 0\nvolume.min.y = 0\nvolume.max.x = 0.9\nvolume.max.y = 0.9\n");
    }

    TEST(MeshExport, ExportIsByteForByteReproducible)
    {
        TempDirectory dir;
        exportWindowRoomMeshes(dir.file("a"));
        exportWindowRoomMeshes(dir.file("b"));
        for (const char *file : {"world.obj", "robot.obj", "problem.cfg"})
            EXPECT_EQ(readBytes(dir.file(std::string("a/") + file)),
                      readBytes(dir.file(std::string("b/") + file)));
    }

    TEST(MeshExport, CommittedMeshesAreWhatTheExportWrites)
    {
        // The command in benchmark_configs/README.md regenerates these files.
        TempDirectory dir;
        const std::string shipped = std::string(OMPL_PORTFOLIO_SOURCE_DIR) + "/benchmark_configs/meshes/";
        exportWindowRoomMeshes(dir.file("window_room"));
        const std::string nav2dId = "nav2d-s2026-000000";
        for (const ProblemRecord &record :
             readProblemFile(std::string(OMPL_PORTFOLIO_SOURCE_DIR) + "/data/nav2d/problems.jsonl"))
            if (record.problem->id() == nav2dId)
                exportNav2dMeshes(*asNav2d(*record.problem), dir.file(nav2dId));
        for (const std::string &folder : {std::string("window_room"), nav2dId})
            for (const char *file : {"world.obj", "robot.obj", "problem.cfg"})
                EXPECT_EQ(readBytes(dir.file(folder + "/" + file)), readBytes(shipped + folder + "/" + file))
                    << folder << "/" << file << " differs from the committed file";
    }

    TEST(MeshExport, UnwritableDirectoryIsAnError)
    {
        TempDirectory dir;
        test::writeBytes(dir.file("file"), "not a folder");
        EXPECT_THROW(exportWindowRoomMeshes(dir.file("file/room")), Error);
    }
} // namespace
