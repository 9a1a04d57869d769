// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_portfolio/geometry/OctreeCollisionModel.h"

#include "ompl_portfolio/core/Error.h"

#include <fcl/config.h>
#include <fcl/geometry/octree/octree.h>
#include <fcl/narrowphase/collision.h>
#include <octomap/OcTree.h>

#if !FCL_HAVE_OCTOMAP
#error "OctreeCollisionModel needs FCL built with OctoMap (FCL_HAVE_OCTOMAP in fcl/config.h)"
#endif

namespace ompl_portfolio
{
    OctreeCollisionModel::OctreeCollisionModel(std::shared_ptr<const octomap::OcTree> octree)
        : octree_(std::move(octree))
    {
        if (!octree_)
            throw Error("octree collision model: no octree");
        fclTree_ = std::make_shared<const fcl::OcTree<double>>(octree_);
    }

    double OctreeCollisionModel::resolution() const
    {
        return octree_->getResolution();
    }

    bool OctreeCollisionModel::collides(const fcl::CollisionGeometry<double> &body,
                                        const Eigen::Isometry3d &pose) const
    {
        const fcl::CollisionRequestd request; // first contact only, no contact details
        fcl::CollisionResultd result;
        fcl::collide(&body, pose, fclTree_.get(), fcl::Transform3d::Identity(), request, result);
        return result.isCollision();
    }
} // namespace ompl_portfolio
