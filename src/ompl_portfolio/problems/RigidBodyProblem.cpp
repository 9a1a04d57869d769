// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_portfolio/problems/RigidBodyProblem.h"

#include <cstdio>
#include <cstdlib>

namespace ompl_portfolio
{
    RigidBodyPose RigidBodyPose::planar(double x, double y, double theta)
    {
        RigidBodyPose pose;
        pose.position = Eigen::Vector3d(x, y, 0.0);
        pose.theta = theta;
        return pose;
    }

    Eigen::Quaterniond RigidBodyPose::orientation() const
    {
        return Eigen::Quaterniond(Eigen::AngleAxisd(theta, axis.normalized()));
    }

    namespace
    {
        std::string keyValue(const std::string &key, double value)
        {
            // Shortest text that reads back as the same double, so files stay readable.
            char text[64];
            for (int precision = 1; precision <= 17; ++precision)
            {
                std::snprintf(text, sizeof text, "%.*g", precision, value);
                if (std::strtod(text, nullptr) == value)
                    break;
            }
            return key + " = " + text + "\n";
        }

        std::string poseKeys(const std::string &prefix, const RigidBodyPose &pose, bool se3)
        {
            std::string text =
                keyValue(prefix + ".x", pose.position.x()) + keyValue(prefix + ".y", pose.position.y());
            if (se3)
                text += keyValue(prefix + ".z", pose.position.z());
            text += keyValue(prefix + ".theta", pose.theta);
            if (se3)
                text += keyValue(prefix + ".axis.x", pose.axis.x()) +
                        keyValue(prefix + ".axis.y", pose.axis.y()) +
                        keyValue(prefix + ".axis.z", pose.axis.z());
            return text;
        }
    } // namespace

    std::string toCfgProblemSection(const RigidBodyProblem &problem, const std::string &name)
    {
        std::string text = "[problem]\nname = " + name + "\nworld = " + problem.worldMesh +
                           "\nrobot = " + problem.robotMesh + "\n";
        text += poseKeys("start", problem.start, problem.se3) + poseKeys("goal", problem.goal, problem.se3);
        const int axes = problem.se3 ? 3 : 2;
        const char *axisNames[] = {"x", "y", "z"};
        for (int a = 0; a < axes; ++a)
            text += keyValue(std::string("volume.min.") + axisNames[a], problem.volume.min()[a]);
        for (int a = 0; a < axes; ++a)
            text += keyValue(std::string("volume.max.") + axisNames[a], problem.volume.max()[a]);
        if (problem.longestValidSegmentFraction)
            text += keyValue("longest_valid_segment_fraction", *problem.longestValidSegmentFraction);
        return text;
    }
} // namespace ompl_portfolio
