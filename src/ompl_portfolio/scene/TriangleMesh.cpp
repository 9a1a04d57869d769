// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_portfolio/scene/TriangleMesh.h"

#include "ompl_portfolio/core/Error.h"

#include <fcl/geometry/bvh/BVH_model.h>

#include <map>
#include <numeric>
#include <tuple>

namespace ompl_portfolio
{
    Eigen::AlignedBox3d TriangleMesh::bounds() const
    {
        Eigen::AlignedBox3d box;
        for (const auto &triangle : triangles)
            for (int index : triangle)
                box.extend(vertices[static_cast<std::size_t>(index)]);
        return box;
    }

    void TriangleMesh::append(const TriangleMesh &other, const Eigen::Affine3d &transform)
    {
        const int offset = static_cast<int>(vertices.size());
        for (const Eigen::Vector3d &v : other.vertices)
            vertices.push_back(transform * v);
        for (const auto &t : other.triangles)
            triangles.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
    }

    TriangleMesh TriangleMesh::transformed(const Eigen::Affine3d &transform) const
    {
        TriangleMesh result;
        result.append(*this, transform);
        return result;
    }

    TriangleMesh TriangleMesh::welded() const
    {
        TriangleMesh result;
        std::map<std::tuple<double, double, double>, int> indexOfPosition;
        std::vector<int> newIndex(vertices.size(), -1);
        for (const auto &triangle : triangles)
        {
            std::array<int, 3> mapped{};
            for (std::size_t corner = 0; corner < 3; ++corner)
            {
                const auto old = static_cast<std::size_t>(triangle[corner]);
                if (newIndex[old] < 0)
                {
                    const Eigen::Vector3d &v = vertices[old];
                    const auto [it, inserted] = indexOfPosition.emplace(
                        std::make_tuple(v.x(), v.y(), v.z()), static_cast<int>(result.vertices.size()));
                    if (inserted)
                        result.vertices.push_back(v);
                    newIndex[old] = it->second;
                }
                mapped[corner] = newIndex[old];
            }
            result.triangles.push_back(mapped);
        }
        return result;
    }

    namespace
    {
        int findRoot(std::vector<int> &parent, int i)
        {
            while (parent[static_cast<std::size_t>(i)] != i)
            {
                // Path halving keeps the trees flat.
                parent[static_cast<std::size_t>(i)] =
                    parent[static_cast<std::size_t>(parent[static_cast<std::size_t>(i)])];
                i = parent[static_cast<std::size_t>(i)];
            }
            return i;
        }
    } // namespace

    std::vector<TriangleMesh> TriangleMesh::connectedComponents() const
    {
        const TriangleMesh mesh = welded();
        std::vector<int> parent(mesh.vertices.size());
        std::iota(parent.begin(), parent.end(), 0);
        for (const auto &t : mesh.triangles)
            for (std::size_t corner = 1; corner < 3; ++corner)
            {
                const int a = findRoot(parent, t[0]), b = findRoot(parent, t[corner]);
                if (a != b)
                    parent[static_cast<std::size_t>(std::max(a, b))] = std::min(a, b);
            }

        std::vector<TriangleMesh> components;
        std::map<int, std::size_t> componentOfRoot;
        // Per component: welded vertex index -> index in that component.
        std::vector<int> localIndex(mesh.vertices.size(), -1);
        for (const auto &t : mesh.triangles)
        {
            const int root = findRoot(parent, t[0]);
            const auto [it, inserted] = componentOfRoot.emplace(root, components.size());
            if (inserted)
                components.emplace_back();
            TriangleMesh &component = components[it->second];
            std::array<int, 3> mapped{};
            for (std::size_t corner = 0; corner < 3; ++corner)
            {
                const auto v = static_cast<std::size_t>(t[corner]);
                if (localIndex[v] < 0)
                {
                    localIndex[v] = static_cast<int>(component.vertices.size());
                    component.vertices.push_back(mesh.vertices[v]);
                }
                mapped[corner] = localIndex[v];
            }
            component.triangles.push_back(mapped);
        }
        return components;
    }

    std::shared_ptr<const MeshBvh> toBvh(const TriangleMesh &mesh)
    {
        if (mesh.empty())
            throw Error("cannot build a collision model from a mesh without triangles");
        std::vector<fcl::Vector3d> points(mesh.vertices.begin(), mesh.vertices.end());
        std::vector<fcl::Triangle> triangles;
        triangles.reserve(mesh.triangles.size());
        for (const auto &t : mesh.triangles)
            triangles.emplace_back(static_cast<std::size_t>(t[0]), static_cast<std::size_t>(t[1]),
                                   static_cast<std::size_t>(t[2]));
        auto bvh = std::make_shared<MeshBvh>();
        if (bvh->beginModel(static_cast<int>(triangles.size()), static_cast<int>(points.size())) !=
                fcl::BVH_OK ||
            bvh->addSubModel(points, triangles) != fcl::BVH_OK || bvh->endModel() != fcl::BVH_OK)
            throw Error("FCL could not build a collision model from the mesh");
        bvh->computeLocalAABB();
        return bvh;
    }
} // namespace ompl_portfolio
