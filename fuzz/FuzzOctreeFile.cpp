// SPDX-License-Identifier: BSD-3-Clause
// OctoMap .bt and .ot files (the `octomap =` key of a .cfg, the octomap scene provider): the
// validating reader, then segmentation of what it accepted and FCL's view of the tree.
#include "FuzzTarget.h"

#include "ompl_portfolio/geometry/OctreeCollisionModel.h"
#include "ompl_portfolio/scene/Octree.h"
#include "ompl_portfolio/scene/OctreeSegmentation.h"

#include <octomap/OcTree.h>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    const std::string bytes(reinterpret_cast<const char *>(data), size);
    std::shared_ptr<const octomap::OcTree> tree;
    ompl_portfolio::fuzz::expectCleanRejection([&] { tree = ompl_portfolio::parseOctree(bytes, "fuzz.bt"); },
                                               "fuzz.bt");
    if (!tree)
        return 0;
    // What the reader accepted: segmentation's own limits may reject it (they name no file).
    ompl_portfolio::fuzz::expectCleanRejection(
        [&]
        {
            ompl_portfolio::SegmentationParameters parameters;
            parameters.maxVoxels = 100'000; // a huge pruned leaf is an Error, not a slow input
            ompl_portfolio::segmentOctree(*tree, parameters);
            const ompl_portfolio::OctreeCollisionModel model(tree);
            (void)model.resolution();
        });
    return 0;
}
