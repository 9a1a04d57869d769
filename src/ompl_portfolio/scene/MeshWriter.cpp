// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_portfolio/scene/MeshWriter.h"

#include "ompl_portfolio/core/FileIO.h"

#include <Eigen/Geometry>

#include <cstdio>

namespace ompl_portfolio
{
    TriangleMesh boxMesh(const MeshBox &box)
    {
        TriangleMesh mesh;
        // Corner i has coordinate sign (-1)^(bit k of i + 1) along axis k.
        for (int i = 0; i < 8; ++i)
            mesh.vertices.emplace_back((i & 1 ? 0.5 : -0.5) * box.size.x(),
                                       (i & 2 ? 0.5 : -0.5) * box.size.y(),
                                       (i & 4 ? 0.5 : -0.5) * box.size.z());
        // Two triangles per face, counter-clockwise seen from outside (outward normals).
        mesh.triangles = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6},  // -z, +z
                          {0, 1, 4}, {1, 5, 4}, {2, 6, 3}, {3, 6, 7},  // -y, +y
                          {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}}; // -x, +x
        const Eigen::Affine3d pose =
            Eigen::Translation3d(box.center) * Eigen::AngleAxisd(box.yaw, Eigen::Vector3d::UnitZ());
        return mesh.transformed(pose);
    }

    std::string toObj(const std::vector<MeshBox> &boxes)
    {
        std::string text = "# ompl_portfolio generated mesh: " + std::to_string(boxes.size()) + " boxes\n";
        char line[128];
        int firstVertex = 1; // OBJ indices are 1-based and global over the file
        for (std::size_t b = 0; b < boxes.size(); ++b)
        {
            const TriangleMesh mesh = boxMesh(boxes[b]);
            text += "o box" + std::to_string(b) + "\n";
            for (const Eigen::Vector3d &v : mesh.vertices)
            {
                // +0.0 turns a negative zero into "0", so rounding noise never changes the bytes.
                std::snprintf(line, sizeof line, "v %.9g %.9g %.9g\n", v.x() + 0.0, v.y() + 0.0, v.z() + 0.0);
                text += line;
            }
            for (const auto &t : mesh.triangles)
            {
                std::snprintf(line, sizeof line, "f %d %d %d\n", t[0] + firstVertex, t[1] + firstVertex,
                              t[2] + firstVertex);
                text += line;
            }
            firstVertex += static_cast<int>(mesh.vertices.size());
        }
        return text;
    }

    void writeObj(const std::string &path, const std::vector<MeshBox> &boxes)
    {
        writeFileAtomically(path, toObj(boxes), "mesh");
    }
} // namespace ompl_portfolio
