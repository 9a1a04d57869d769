// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <Eigen/Geometry>

#include <optional>
#include <string>

namespace ompl_portfolio
{
    /// A pose as OMPL.app's .cfg files give it: position plus a rotation of `theta` radians about
    /// `axis` (keys start.x/.y/.z/.theta/.axis.x/.axis.y/.axis.z). SE(2) uses x, y and theta
    /// about z only.
    struct RigidBodyPose
    {
        Eigen::Vector3d position{Eigen::Vector3d::Zero()};
        double theta{0.0};
        Eigen::Vector3d axis{Eigen::Vector3d::UnitZ()};

        static RigidBodyPose planar(double x, double y, double theta);
        /// Rotation of the pose (SE(3) reading: theta about the normalised axis).
        Eigen::Quaterniond orientation() const;
    };

    /// A rigid robot mesh moving among world meshes in SE(2) or SE(3): the `[problem]` section of
    /// an OMPL.app .cfg file (world, robot, start.*, goal.*, volume.*, and the context parameter
    /// longest_valid_segment_fraction).
    struct RigidBodyProblem
    {
        std::string worldMesh;
        std::string robotMesh;
        bool se3{false};
        RigidBodyPose start;
        RigidBodyPose goal;
        /// Bounds of the robot frame's origin; SE(2) uses only x and y.
        Eigen::AlignedBox3d volume;
        /// Longest motion between validity checks as a fraction of the space's extent
        /// (OMPL's default, 0.01, if unset).
        std::optional<double> longestValidSegmentFraction;
    };

    /// The `[problem]` section of an OMPL.app .cfg file for this problem, named `name`; mesh
    /// paths are written as given (OMPL.app resolves relative ones against the .cfg's folder).
    std::string toCfgProblemSection(const RigidBodyProblem &problem, const std::string &name);
} // namespace ompl_portfolio
