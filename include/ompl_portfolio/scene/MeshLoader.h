// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include "ompl_portfolio/scene/Scene.h"
#include "ompl_portfolio/scene/TriangleMesh.h"

#include <memory>
#include <string>
#include <vector>

namespace ompl_portfolio
{
    /// Every triangle of a mesh file (any format Assimp reads: STL, OBJ, COLLADA .dae, ...) in
    /// the file's frame, each node's transform applied; polygons are triangulated, points and
    /// lines dropped. Throws Error("mesh 'PATH': ...") if the file is missing or unreadable,
    /// Assimp cannot parse it (its message is quoted) or it holds no triangle.
    TriangleMesh readTriangleMesh(const std::string &path);

    /// The whole file as one collision model, for a robot body: its frame is the file's frame.
    std::shared_ptr<const MeshBvh> loadMesh(const std::string &path);

    /// One workspace object per connected part of each mesh node of the file, so a single
    /// soup of several boxes gives one object per box. Each object is named "NODE/INDEX" (the
    /// file's stem for the root node and unnamed nodes), its pose is the centre of its axis-aligned
    /// bounding box with identity orientation (meshes have no natural frame), `extents` is that
    /// box's size, `shape` is ShapeKind::Mesh and `geometry` its BVH in the object's frame.
    /// Errors as readTriangleMesh.
    std::vector<WorkspaceObject> loadMeshObjects(const std::string &path, ObjectKind kind);
} // namespace ompl_portfolio
