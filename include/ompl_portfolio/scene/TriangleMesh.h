// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <Eigen/Geometry>

#include <array>
#include <memory>
#include <vector>

namespace fcl
{
    template <typename S> class OBBRSS;
    template <typename BV> class BVHModel;
} // namespace fcl

namespace ompl_portfolio
{
    /// FCL's bounding volume hierarchy over a triangle mesh, the collision geometry of meshes
    /// (as in OMPL.app: oriented boxes + rectangle swept spheres).
    using MeshBvh = fcl::BVHModel<fcl::OBBRSS<double>>;

    /// An indexed triangle mesh: the exchange type between mesh files, generated geometry and
    /// FCL. Triangles index `vertices`; their winding is kept as read.
    struct TriangleMesh
    {
        std::vector<Eigen::Vector3d> vertices;
        std::vector<std::array<int, 3>> triangles;

        bool empty() const { return triangles.empty(); }
        /// Bounding box of the vertices that triangles use (empty box for an empty mesh).
        Eigen::AlignedBox3d bounds() const;
        /// Append another mesh, its vertices mapped by `transform` (may scale, as mesh node transforms can).
        void append(const TriangleMesh &other,
                    const Eigen::Affine3d &transform = Eigen::Affine3d::Identity());
        /// The same triangles with every vertex mapped by `transform`.
        TriangleMesh transformed(const Eigen::Affine3d &transform) const;
        /// Vertices at exactly the same position merged into one (files often repeat a vertex
        /// per face, e.g. STL always does), unused vertices dropped.
        TriangleMesh welded() const;
        /// The mesh split into parts that share no vertex position, in order of each part's
        /// first triangle. A soup of several closed boxes gives one part per box.
        std::vector<TriangleMesh> connectedComponents() const;
    };

    /// The mesh as an FCL BVH in the mesh's own frame. Throws Error for an empty mesh.
    std::shared_ptr<const MeshBvh> toBvh(const TriangleMesh &mesh);
} // namespace ompl_portfolio
