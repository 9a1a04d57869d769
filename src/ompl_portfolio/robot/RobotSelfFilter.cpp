// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_portfolio/robot/RobotSelfFilter.h"

#include "ompl_portfolio/core/Error.h"
#include "ompl_portfolio/robot/RobotCollisionChecker.h"

#include <octomap/OcTree.h>

#include <algorithm>
#include <cmath>
#include <string>

namespace ompl_portfolio::robot
{
    namespace
    {
        /// One link shape as (world -> shape frame, padded box in the shape frame, world box).
        struct ShapeFilter
        {
            Eigen::Isometry3d toShape;
            Eigen::AlignedBox3d local;
            Eigen::AlignedBox3d world;

            bool contains(const Eigen::Vector3d &p) const
            {
                return world.contains(p) && local.contains(toShape * p);
            }
        };

        std::vector<ShapeFilter> shapeFilters(const RobotModel &model, const std::vector<double> &configuration,
                                              double padding)
        {
            if (!(padding >= 0.0) || !std::isfinite(padding))
                throw Error("self filter: padding must be a non-negative number, not " +
                            std::to_string(padding));
            if (configuration.size() != model.joints().size())
                throw Error(model.source() + ": self filter: " + std::to_string(configuration.size()) +
                            " joint values, expected " + std::to_string(model.joints().size()));
            const std::vector<Eigen::Isometry3d> poses = model.forwardKinematics(configuration);
            std::vector<ShapeFilter> filters;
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
            return filters;
        }
    } // namespace

    std::size_t removeRobotPoints(std::vector<DepthScan> &scans, const RobotModel &model,
                                  const std::vector<double> &configuration, double padding)
    {
        const std::vector<ShapeFilter> filters = shapeFilters(model, configuration, padding);
        std::size_t removed = 0;
        for (DepthScan &scan : scans)
        {
            const auto onRobot = [&filters](const Eigen::Vector3d &p)
            {
                return std::any_of(filters.begin(), filters.end(),
                                   [&p](const ShapeFilter &f) { return f.contains(p); });
            };
            const auto end = std::remove_if(scan.points.begin(), scan.points.end(), onRobot);
            removed += static_cast<std::size_t>(scan.points.end() - end);
            scan.points.erase(end, scan.points.end());
        }
        return removed;
    }

    std::size_t removeRobotVoxels(octomap::OcTree &tree, const RobotModel &model,
                                  const std::vector<double> &configuration, double padding)
    {
        const std::vector<ShapeFilter> filters = shapeFilters(model, configuration, padding);
        octomap::KeySet cleared;
        const unsigned int treeDepth = tree.getTreeDepth();
        for (const ShapeFilter &filter : filters)
        {
            const Eigen::Vector3d lo = filter.world.min(), hi = filter.world.max();
            octomap::OcTreeKey first, last;
            if (!tree.coordToKeyChecked(octomap::point3d(lo.x(), lo.y(), lo.z()), first) ||
                !tree.coordToKeyChecked(octomap::point3d(hi.x(), hi.y(), hi.z()), last))
                continue; // outside the space an octree of this resolution can hold
            for (auto it = tree.begin_leafs_bbx(first, last), end = tree.end_leafs_bbx(); it != end; ++it)
            {
                if (!tree.isNodeOccupied(*it))
                    continue;
                // A pruned leaf covers 2^(treeDepth - depth) finest voxels per axis from its key
                // (its lowest corner at that depth); only those in the shape's box are tested.
                const unsigned int span = 1u << (treeDepth - it.getDepth());
                const octomap::OcTreeKey corner = it.getIndexKey();
                unsigned int from[3], to[3];
                for (int a = 0; a < 3; ++a)
                {
                    from[a] = std::max<unsigned int>(corner[a], first[a]);
                    to[a] = std::min<unsigned int>(corner[a] + span - 1u, last[a]);
                }
                for (unsigned int i = from[0]; i <= to[0]; ++i)
                    for (unsigned int j = from[1]; j <= to[1]; ++j)
                        for (unsigned int k = from[2]; k <= to[2]; ++k)
                        {
                            const octomap::OcTreeKey key(static_cast<octomap::key_type>(i),
                                                         static_cast<octomap::key_type>(j),
                                                         static_cast<octomap::key_type>(k));
                            const octomap::point3d c = tree.keyToCoord(key);
                            if (filter.contains(Eigen::Vector3d(c.x(), c.y(), c.z())))
                                cleared.insert(key);
                        }
            }
        }
        for (const octomap::OcTreeKey &key : cleared)
            tree.setNodeValue(key, tree.getClampingThresMinLog(), true);
        if (!cleared.empty())
        {
            tree.updateInnerOccupancy();
            tree.prune();
        }
        return cleared.size();
    }
} // namespace ompl_portfolio::robot
