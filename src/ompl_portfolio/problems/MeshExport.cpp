// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_portfolio/problems/MeshExport.h"

#include "ompl_portfolio/core/Error.h"
#include "ompl_portfolio/core/FileIO.h"
#include "ompl_portfolio/scene/MeshWriter.h"

#include <cmath>
#include <filesystem>

namespace ompl_portfolio
{
    namespace
    {
        /// Write world.obj, robot.obj and problem.cfg; `problem` names the meshes relative to
        /// the directory, the result has full paths.
        RigidBodyProblem writeMeshProblem(const std::string &directory, const std::string &name,
                                          const std::vector<MeshBox> &world, const MeshBox &robot,
                                          RigidBodyProblem problem)
        {
            std::error_code error;
            std::filesystem::create_directories(directory, error);
            if (error)
                throw Error("cannot create mesh directory '" + directory + "': " + error.message());
            const std::filesystem::path folder(directory);
            problem.worldMesh = "world.obj";
            problem.robotMesh = "robot.obj";
            writeObj((folder / problem.worldMesh).string(), world);
            writeObj((folder / problem.robotMesh).string(), {robot});
            writeFileAtomically((folder / "problem.cfg").string(), toCfgProblemSection(problem, name),
                                "problem section");
            problem.worldMesh = (folder / problem.worldMesh).string();
            problem.robotMesh = (folder / problem.robotMesh).string();
            return problem;
        }
    } // namespace

    RigidBodyProblem exportNav2dMeshes(const Nav2dProblem &problem, const std::string &directory)
    {
        std::vector<MeshBox> world;
        for (const PlanarBox &box : problem.obstacles)
            world.push_back(MeshBox{Eigen::Vector3d(box.pose.x, box.pose.y, 0.0),
                                    Eigen::Vector3d(box.width, box.height, kNav2dWorldThickness),
                                    box.pose.theta});
        const MeshBox robot{Eigen::Vector3d::Zero(),
                            Eigen::Vector3d(problem.robotWidth, problem.robotHeight, kNav2dRobotThickness),
                            0.0};

        RigidBodyProblem meshes;
        meshes.se3 = false;
        meshes.start = RigidBodyPose::planar(problem.start.x, problem.start.y, problem.start.theta);
        meshes.goal = RigidBodyPose::planar(problem.goal.x, problem.goal.y, problem.goal.theta);
        meshes.volume = Eigen::AlignedBox3d(Eigen::Vector3d(problem.xMin, problem.yMin, 0.0),
                                            Eigen::Vector3d(problem.xMax, problem.yMax, 0.0));
        return writeMeshProblem(directory, problem.id, world, robot, meshes);
    }

    RigidBodyProblem exportWindowRoomMeshes(const std::string &directory)
    {
        const Eigen::Vector3d room(4.0, 2.0, 2.0); // interior, from the origin
        const double wall = 0.1, window = 0.6;
        const Eigen::Vector3d centre = 0.5 * room;
        std::vector<MeshBox> world;
        // Floor, ceiling and the four outer walls, just outside the interior.
        for (int axis = 0; axis < 3; ++axis)
            for (double side : {-1.0, 1.0})
            {
                MeshBox slab;
                slab.size = room + Eigen::Vector3d::Constant(2.0 * wall);
                slab.size[axis] = wall;
                slab.center = centre;
                slab.center[axis] += side * 0.5 * (room[axis] + wall);
                world.push_back(slab);
            }
        // The dividing wall at x = 2 as four boxes around the window (below, above, left, right).
        const double low = 0.5 * (room.z() - window), high = 0.5 * (room.z() + window);
        const double left = 0.5 * (room.y() - window), right = 0.5 * (room.y() + window);
        world.push_back({{centre.x(), centre.y(), 0.5 * low}, {wall, room.y(), low}, 0.0});
        world.push_back(
            {{centre.x(), centre.y(), 0.5 * (high + room.z())}, {wall, room.y(), room.z() - high}, 0.0});
        world.push_back({{centre.x(), 0.5 * left, centre.z()}, {wall, left, window}, 0.0});
        world.push_back(
            {{centre.x(), 0.5 * (right + room.y()), centre.z()}, {wall, room.y() - right, window}, 0.0});
        const MeshBox robot{Eigen::Vector3d::Zero(), Eigen::Vector3d(0.8, 0.2, 0.2), 0.0};

        RigidBodyProblem problem;
        problem.se3 = true;
        problem.start.position = Eigen::Vector3d(1.0, 1.0, 1.0);
        problem.start.theta = 0.5 * M_PI;
        problem.goal.position = Eigen::Vector3d(3.0, 1.0, 1.0);
        problem.goal.theta = 0.5 * M_PI;
        problem.volume = Eigen::AlignedBox3d(Eigen::Vector3d::Zero(), room);
        return writeMeshProblem(directory, "window_room", world, robot, problem);
    }
} // namespace ompl_portfolio
