// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_portfolio/robot/RobotSelfFilter.h"

#include "ompl_portfolio/core/Error.h"
#include "ompl_portfolio/robot/RobotCollisionChecker.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace ompl_portfolio::robot
{
    std::size_t removeRobotPoints(std::vector<DepthScan> &scans, const RobotModel &model,
                                  const std::vector<double> &configuration, double padding)
    {
        if (!(padding >= 0.0) || !std::isfinite(padding))
            throw Error("self filter: padding must be a non-negative number, not " + std::to_string(padding));
        if (configuration.size() != model.joints().size())
            throw Error(model.source() + ": self filter: " + std::to_string(configuration.size()) +
                        " joint values, expected " + std::to_string(model.joints().size()));
        // Every shape as (world -> shape frame, padded box in the shape frame, world box).
        struct Filter
        {
            Eigen::Isometry3d toShape;
            Eigen::AlignedBox3d local;
            Eigen::AlignedBox3d world;
        };
        const std::vector<Eigen::Isometry3d> poses = model.forwardKinematics(configuration);
        std::vector<Filter> filters;
        const Eigen::Vector3d pad = Eigen::Vector3d::Constant(padding);
        for (std::size_t l = 0; l < model.links().size(); ++l)
            for (const CollisionShape &shape : model.links()[l].shapes)
            {
                const Eigen::AlignedBox3d bounds = RobotCollisionChecker::localBounds(shape);
                const Eigen::AlignedBox3d local(bounds.min() - pad, bounds.max() + pad);
                const Eigen::Isometry3d pose = poses[l] * shape.origin;
                const Eigen::Vector3d centre = pose * local.center();
                const Eigen::Vector3d extent = pose.linear().cwiseAbs() * (0.5 * local.sizes());
                filters.push_back(
                    {pose.inverse(), local, Eigen::AlignedBox3d(centre - extent, centre + extent)});
            }
        std::size_t removed = 0;
        for (DepthScan &scan : scans)
        {
            const auto onRobot = [&filters](const Eigen::Vector3d &p)
            {
                return std::any_of(filters.begin(), filters.end(),
                                   [&p](const Filter &f)
                                   { return f.world.contains(p) && f.local.contains(f.toShape * p); });
            };
            const auto end = std::remove_if(scan.points.begin(), scan.points.end(), onRobot);
            removed += static_cast<std::size_t>(scan.points.end() - end);
            scan.points.erase(end, scan.points.end());
        }
        return removed;
    }
} // namespace ompl_portfolio::robot
