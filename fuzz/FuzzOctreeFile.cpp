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
            // A huge pruned leaf is an Error, not a slow input: at 100 000 voxels one 137-byte
            // file took 17 s under ASan (0.25 s in Release) and tripped the 30 s timeout on a
            // loaded core; the segmentation code reached is the same at 20 000.
            parameters.maxVoxels = 20'000;
            ompl_portfolio::segmentOctree(*tree, parameters);
            const ompl_portfolio::OctreeCollisionModel model(tree);
            (void)model.resolution();
        });
    return 0;
}
