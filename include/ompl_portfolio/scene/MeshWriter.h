// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include "ompl_portfolio/scene/TriangleMesh.h"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace ompl_portfolio
{
    /// A box for generated mesh scenes: centre, full side lengths and a rotation about z.
    struct MeshBox
    {
        Eigen::Vector3d center{Eigen::Vector3d::Zero()};
        Eigen::Vector3d size{Eigen::Vector3d::Ones()};
        double yaw{0.0};
    };

    /// The box's surface: 8 vertices, 12 triangles wound counter-clockwise seen from outside.
    TriangleMesh boxMesh(const MeshBox &box);

    /// Wavefront OBJ text with one object ("o box<I>") per box. Coordinates are written with 9
    /// significant digits (exact for Assimp's single-precision reader), so the same boxes
    /// always give the same bytes.
    std::string toObj(const std::vector<MeshBox> &boxes);

    /// Write toObj(boxes) to `path` atomically; throws Error("cannot write mesh 'PATH': ...").
    void writeObj(const std::string &path, const std::vector<MeshBox> &boxes);
} // namespace ompl_portfolio
