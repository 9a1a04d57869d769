// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_portfolio/scene/Scene.h"

#include "ompl_portfolio/core/Error.h"

#include <algorithm>
#include <cmath>

namespace ompl_portfolio
{
    const char *toString(ObjectKind kind)
    {
        switch (kind)
        {
        case ObjectKind::Obstacle:
            return "obstacle";
        case ObjectKind::StartPose:
            return "start";
        case ObjectKind::GoalPose:
            return "goal";
        case ObjectKind::ActiveLink:
            return "active_link";
        case ObjectKind::InactiveLink:
            return "inactive_link";
        }
        return "unknown";
    }

    ObjectKind objectKindFromString(const std::string &name)
    {
        for (auto kind : {ObjectKind::Obstacle, ObjectKind::StartPose, ObjectKind::GoalPose,
                          ObjectKind::ActiveLink, ObjectKind::InactiveLink})
            if (name == toString(kind))
                return kind;
        throw Error("unknown object kind '" + name +
                    "' (known: obstacle, start, goal, active_link, inactive_link)");
    }

    Pose Pose::planar(double x, double y, double theta)
    {
        Pose pose;
        pose.position = Eigen::Vector3d(x, y, 0.0);
        pose.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(theta, Eigen::Vector3d::UnitZ()));
        return pose;
    }

    double Pose::yaw() const
    {
        const Eigen::Quaterniond &q = orientation;
        return std::atan2(2.0 * (q.w() * q.z() + q.x() * q.y()), 1.0 - 2.0 * (q.y() * q.y() + q.z() * q.z()));
    }

    Eigen::Isometry3d Pose::isometry() const
    {
        Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
        t.linear() = orientation.toRotationMatrix();
        t.translation() = position;
        return t;
    }

    std::size_t Scene::count(ObjectKind kind) const
    {
        return static_cast<std::size_t>(std::count_if(
            objects.begin(), objects.end(), [kind](const WorkspaceObject &o) { return o.kind == kind; }));
    }
} // namespace ompl_portfolio
