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
    /// the frame OMPL.app plans in: read as OMPL.app's `RigidBodyGeometry` reads it (Assimp with
    /// GenNormals, Triangulate, JoinIdenticalVertices, SortByPType and OptimizeGraph, COLLADA
    /// `up_axis` and `unit` applied, so a Z_UP file is turned into Assimp's Y-up frame), each
    /// node's transform applied; points and lines dropped. Throws Error("mesh 'PATH': ...") if the
    /// file is missing or unreadable, Assimp cannot parse it (its message is quoted) or it holds
    /// no triangle.
    TriangleMesh readTriangleMesh(const std::string &path);

    /// The whole file as one collision model (readTriangleMesh's frame), for a world.
    std::shared_ptr<const MeshBvh> loadMesh(const std::string &path);

    /// A robot body in OMPL.app's robot frame.
    struct RobotMesh
    {
        /// The triangles of readTriangleMesh, shifted by -`centre`: a start or goal pose of a .cfg
        /// places this frame's origin.
        TriangleMesh mesh;
        /// OMPL.app's `RigidBodyGeometry::getRobotCenter`: the mean of the vertices of every mesh
        /// of the file after Assimp's post-processing (JoinIdenticalVertices keeps a position once
        /// per distinct generated normal, so a corner where three faces meet counts three times),
        /// node transforms applied, in readTriangleMesh's frame. For a planar (SE(2)) problem its
        /// z is 0, as upstream's 2D shift.
        Eigen::Vector3d centre{Eigen::Vector3d::Zero()};
    };

    /// The robot mesh of `path` centred as OMPL.app centres it; `planar` for an SE(2) problem.
    /// Errors as readTriangleMesh.
    RobotMesh readRobotMesh(const std::string &path, bool planar);

    /// One workspace object per connected part of each mesh node of the file, so a single
    /// soup of several boxes gives one object per box. Each object is named "NODE/INDEX" (the
    /// file's stem for the root node and unnamed nodes), its pose is the centre of its axis-aligned
    /// bounding box with identity orientation (meshes have no natural frame), `extents` is that
    /// box's size, `shape` is ShapeKind::Mesh and `geometry` its BVH in the object's frame.
    /// The triangles are readTriangleMesh's; only the node hierarchy that names the objects is
    /// read without OptimizeGraph (which merges nodes, not moving any triangle).
    /// Errors as readTriangleMesh.
    std::vector<WorkspaceObject> loadMeshObjects(const std::string &path, ObjectKind kind);
} // namespace ompl_portfolio
