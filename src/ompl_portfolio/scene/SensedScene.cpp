// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_portfolio/scene/SensedScene.h"

#include "ompl_portfolio/scene/Octree.h"

#include <octomap/OcTree.h>

#include <chrono>

namespace ompl_portfolio
{
    SensedScene senseAndSegment(const Scene &scene, const SensingParameters &sensing,
                                std::optional<double> resolution, const SegmentationParameters &segmentation,
                                const ScanFilter &filter)
    {
        using Clock = std::chrono::steady_clock;
        auto seconds = [](Clock::time_point since)
        { return std::chrono::duration<double>(Clock::now() - since).count(); };
        SensedScene sensed;
        if (resolution)
            sensed.resolution = *resolution;
        else
        {
            Eigen::AlignedBox3d region = scene.bounds;
            if (scene.dimension == 2 && !region.isEmpty())
                region.max().z() = std::max(region.max().z(), sensing.planarHeight);
            sensed.resolution = defaultOctreeResolution(region);
        }
        Clock::time_point start = Clock::now();
        sensed.scans = senseScene(scene, sensing);
        if (filter)
            filter(sensed.scans);
        sensed.senseSeconds = seconds(start);
        start = Clock::now();
        sensed.octree = octreeFromScans(sensed.scans, sensed.resolution);
        sensed.octreeSeconds = seconds(start);
        start = Clock::now();
        sensed.obstacles = segmentOctree(*sensed.octree, segmentation, scene.dimension);
        sensed.segmentSeconds = seconds(start);
        return sensed;
    }
} // namespace ompl_portfolio
