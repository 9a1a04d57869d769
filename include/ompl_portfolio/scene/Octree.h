// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include "ompl_portfolio/scene/DepthCamera.h"

#include <memory>
#include <string>
#include <vector>

namespace octomap
{
    class OcTree;
}

namespace ompl_portfolio
{
    /// The voxel size for sensing a region: its longest side / 64, clamped to [1 cm, 5 cm].
    /// Arm-scale and unit-cube scenes get 1-2 cm; larger (planar) maps get coarser voxels, so
    /// the tree stays around 64 voxels across.
    double defaultOctreeResolution(const Eigen::AlignedBox3d &region);

    /// An occupancy octree of the scans: each scan's points inserted with
    /// octomap::OcTree::insertPointCloud from its sensor origin, so the voxels along every ray
    /// are carved free and the end voxels marked occupied (one update per voxel per scan:
    /// end points are discretised to voxels first). `maxRange` < 0 keeps every point. The tree
    /// is pruned. Throws Error for a resolution that is not positive and finite.
    std::shared_ptr<octomap::OcTree> octreeFromScans(const std::vector<DepthScan> &scans, double resolution,
                                                     double maxRange = -1.0);

    /// Reads OctoMap's own files: `.bt` (binary, "# Octomap OcTree binary file": occupied/free
    /// per leaf) and `.ot` (full, "# Octomap OcTree file": log-odds per node), recognised by
    /// their first line, not their name. The header and the whole node stream are validated
    /// here before OctoMap parses them (OctoMap's readers do not check for truncation or depth
    /// and misbehave on garbage): the tree id must be OcTree (not ColorOcTree etc.), `res` a
    /// positive number, nesting at most 16 levels, `.ot` values finite, the node count equal to
    /// the header's `size`, and no bytes may follow the tree. Any failure is one
    /// Error("octree 'PATH': ...").
    std::shared_ptr<octomap::OcTree> readOctree(const std::string &path);

    /// The same from the bytes of a file; `origin` names it in messages.
    std::shared_ptr<octomap::OcTree> parseOctree(const std::string &bytes, const std::string &origin);

    /// Writes `.bt` (maximum-likelihood occupied/free, what octovis and ROS load) or `.ot`
    /// (full log-odds) by the path's extension, atomically. Throws Error for another extension
    /// or a failed write.
    void writeOctree(const octomap::OcTree &tree, const std::string &path);
} // namespace ompl_portfolio
