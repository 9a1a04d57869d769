// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <Eigen/Geometry>

#include <memory>

namespace octomap
{
    class OcTree;
}

namespace fcl
{
    template <typename S> class CollisionGeometry;
    template <typename S> class OcTree;
} // namespace fcl

namespace ompl_portfolio
{
    /// An OctoMap occupancy tree as collision geometry: the tree and FCL's view of it
    /// (fcl::OcTree), built once and shared by every checker that collides something with the
    /// map - a rigid body (problems/RigidBodySetup.h) or robot links. Immutable; collides() is
    /// thread-safe (FCL only reads the tree).
    ///
    /// Only occupied voxels collide (occupancy at or above the tree's occupancy threshold):
    /// free and unknown space are both passable, so the inside of an obstacle that no ray
    /// reached counts as free, as the inside of a closed mesh does for the mesh checker.
    class OctreeCollisionModel
    {
    public:
        /// Throws Error for a null tree.
        explicit OctreeCollisionModel(std::shared_ptr<const octomap::OcTree> octree);

        const octomap::OcTree &octree() const { return *octree_; }
        const std::shared_ptr<const octomap::OcTree> &octreePtr() const { return octree_; }
        /// FCL's geometry of the tree, in the workspace frame.
        const fcl::OcTree<double> &fclTree() const { return *fclTree_; }
        /// Edge length of the finest voxels.
        double resolution() const;
        /// The axis-aligned box around every occupied voxel (empty when none is occupied): a
        /// cheap pre-test before FCL's traversal.
        const Eigen::AlignedBox3d &occupiedBounds() const { return occupiedBounds_; }

        /// True if `body` placed at `pose` (body frame -> workspace frame) overlaps an occupied
        /// voxel. FCL stops at the first contact.
        bool collides(const fcl::CollisionGeometry<double> &body, const Eigen::Isometry3d &pose) const;

    private:
        std::shared_ptr<const octomap::OcTree> octree_;
        std::shared_ptr<const fcl::OcTree<double>> fclTree_;
        Eigen::AlignedBox3d occupiedBounds_;
    };
} // namespace ompl_portfolio
