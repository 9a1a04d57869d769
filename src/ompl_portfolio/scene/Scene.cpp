// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_portfolio/scene/Scene.h"

#include "ompl_portfolio/core/Error.h"
#include "ompl_portfolio/core/Hash.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string_view>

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

    std::string sceneKind(const Scene &scene)
    {
        if (scene.robot)
            return "arm:" + scene.robot->robot;
        return scene.dimension == 2 ? "planar" : "spatial";
    }

    std::uint64_t sceneFingerprint(const Scene &scene)
    {
        std::uint64_t h = fnv1a64("ompl_portfolio.scene");
        auto add = [&h](double value)
        {
            if (value == 0.0)
                value = 0.0; // -0.0 and 0.0 are the same scene
            char bytes[sizeof value];
            std::memcpy(bytes, &value, sizeof value);
            h = fnv1a64(std::string_view(bytes, sizeof value), h);
        };
        add(scene.dimension);
        for (int i = 0; i < 3; ++i)
        {
            add(scene.bounds.min()[i]);
            add(scene.bounds.max()[i]);
        }
        for (const WorkspaceObject &o : scene.objects)
        {
            add(static_cast<double>(o.kind));
            add(static_cast<double>(o.shape));
            for (int i = 0; i < 3; ++i)
            {
                add(o.pose.position[i]);
                add(o.extents[i]);
            }
            for (double q : {o.pose.orientation.w(), o.pose.orientation.x(), o.pose.orientation.y(),
                             o.pose.orientation.z()})
                add(q);
        }
        if (scene.robot)
        {
            // Arm problems in one scene differ by their goal, which no object shows.
            const RobotQuery &r = *scene.robot;
            h = fnv1a64(r.robot + '\n' + r.group + '\n', h);
            add(static_cast<double>(r.start.size()));
            for (double v : r.start)
                add(v);
            add(static_cast<double>(r.goal.size()));
            for (double v : r.goal)
                add(v);
            for (int i = 0; i < 3; ++i)
            {
                add(r.startTip[i]);
                add(r.goalTip[i]);
            }
        }
        return h;
    }
} // namespace ompl_portfolio
