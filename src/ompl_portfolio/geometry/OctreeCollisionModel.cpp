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
        occupiedBounds_.setEmpty();
        for (auto leaf = octree_->begin_leafs(), end = octree_->end_leafs(); leaf != end; ++leaf)
            if (octree_->isNodeOccupied(*leaf))
            {
                const octomap::point3d c = leaf.getCoordinate();
                const Eigen::Vector3d centre(c.x(), c.y(), c.z());
                const Eigen::Vector3d half = Eigen::Vector3d::Constant(0.5 * leaf.getSize());
                occupiedBounds_.extend(Eigen::AlignedBox3d(centre - half, centre + half));
            }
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
