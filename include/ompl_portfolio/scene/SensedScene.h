// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include "ompl_portfolio/scene/DepthCamera.h"
#include "ompl_portfolio/scene/OctreeSegmentation.h"

#include <functional>
#include <memory>
#include <optional>
#include <vector>

namespace octomap
{
    class OcTree;
}

namespace ompl_portfolio
{
    /// A scene as a depth sensor sees it: the scans, the octree built from them and the
    /// obstacles segmented from the octree, with the time of each step.
    struct SensedScene
    {
        std::vector<DepthScan> scans;
        std::shared_ptr<octomap::OcTree> octree;
        std::vector<WorkspaceObject> obstacles;
        double resolution{0.0};
        double senseSeconds{0.0};   ///< ray casting (senseScene)
        double octreeSeconds{0.0};  ///< octreeFromScans
        double segmentSeconds{0.0}; ///< segmentOctree
    };

    /// What is done to the scans before they reach the octree (a robot's self filter).
    using ScanFilter = std::function<void(std::vector<DepthScan> &)>;

    /// senseScene -> `filter` (if given) -> octreeFromScans -> segmentOctree (in the scene's
    /// dimension). Without a resolution, defaultOctreeResolution of the scene's bounds (a planar
    /// scene's with the prism height). Errors as those.
    SensedScene senseAndSegment(const Scene &scene, const SensingParameters &sensing,
                                std::optional<double> resolution = std::nullopt,
                                const SegmentationParameters &segmentation = {},
                                const ScanFilter &filter = {});
} // namespace ompl_portfolio
