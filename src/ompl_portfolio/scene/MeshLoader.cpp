// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_portfolio/scene/MeshLoader.h"

#include "ompl_portfolio/core/Error.h"
#include "ompl_portfolio/core/FileIO.h"

#include <assimp/Importer.hpp>
#include <assimp/MemoryIOWrapper.h>
#include <assimp/config.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <fcl/geometry/bvh/BVH_model.h>

#include <algorithm>
#include <filesystem>
#include <functional>

namespace ompl_portfolio
{
    namespace
    {
        /// One node's triangles in the file frame.
        struct NodeMesh
        {
            std::string name;
            TriangleMesh mesh;
        };

        /// Node transforms are affine: COLLADA files often scale (e.g. centimetres to metres).
        Eigen::Affine3d toAffine(const aiMatrix4x4 &m)
        {
            Eigen::Affine3d t;
            for (unsigned r = 0; r < 4; ++r)
                for (unsigned c = 0; c < 4; ++c)
                    t.matrix()(r, c) = static_cast<double>(m[r][c]);
            return t;
        }

        TriangleMesh trianglesOf(const aiMesh &mesh)
        {
            TriangleMesh result;
            result.vertices.reserve(mesh.mNumVertices);
            for (unsigned i = 0; i < mesh.mNumVertices; ++i)
                result.vertices.emplace_back(mesh.mVertices[i].x, mesh.mVertices[i].y, mesh.mVertices[i].z);
            for (unsigned f = 0; f < mesh.mNumFaces; ++f)
            {
                const aiFace &face = mesh.mFaces[f];
                if (face.mNumIndices != 3) // points and lines have no surface to collide with
                    continue;
                result.triangles.push_back({static_cast<int>(face.mIndices[0]),
                                            static_cast<int>(face.mIndices[1]),
                                            static_cast<int>(face.mIndices[2])});
            }
            return result;
        }

        std::string extensionOf(const std::string &path)
        {
            std::string extension = std::filesystem::path(path).extension().string();
            return extension.empty() ? extension : extension.substr(1);
        }

        /// Every node that references meshes, with its meshes in the file frame.
        std::vector<NodeMesh> readNodeMeshes(const std::string &path)
        {
            // Read the bytes ourselves so a missing or unreadable file gets the project's message.
            const std::string bytes = readFile(path, "mesh");
            Assimp::Importer importer;
            // Coordinates as written: Assimp would otherwise turn Z_UP COLLADA files to Y up.
            importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION, true);
            const aiScene *scene = importer.ReadFileFromMemory(
                bytes.data(), bytes.size(), aiProcess_Triangulate | aiProcess_ValidateDataStructure,
                extensionOf(path).c_str());
            if (scene == nullptr)
            {
                std::string reason = importer.GetErrorString();
                std::replace(reason.begin(), reason.end(), '\n', ' '); // keep the one-line rule
                // Assimp names the in-memory file by a placeholder; say which file it was.
                const std::string placeholder =
                    std::string(AI_MEMORYIO_MAGIC_FILENAME) + "." + extensionOf(path);
                const std::string fileName = std::filesystem::path(path).filename().string();
                for (auto at = reason.find(placeholder); at != std::string::npos;
                     at = reason.find(placeholder, at + fileName.size()))
                    reason.replace(at, placeholder.size(), fileName);
                throw Error("mesh '" + path + "': " + reason);
            }
            if (scene->mRootNode == nullptr)
                throw Error("mesh '" + path + "': no scene graph");

            std::vector<NodeMesh> nodes;
            const std::string stem = std::filesystem::path(path).stem().string();
            std::function<void(const aiNode &, const Eigen::Affine3d &)> visit =
                [&](const aiNode &node, const Eigen::Affine3d &parent)
            {
                const Eigen::Affine3d transform = parent * toAffine(node.mTransformation);
                if (node.mNumMeshes > 0)
                {
                    NodeMesh entry;
                    entry.name =
                        node.mName.length > 0 && &node != scene->mRootNode ? node.mName.C_Str() : stem;
                    for (unsigned i = 0; i < node.mNumMeshes; ++i)
                        entry.mesh.append(trianglesOf(*scene->mMeshes[node.mMeshes[i]]), transform);
                    if (!entry.mesh.empty())
                        nodes.push_back(std::move(entry));
                }
                for (unsigned i = 0; i < node.mNumChildren; ++i)
                    visit(*node.mChildren[i], transform);
            };
            visit(*scene->mRootNode, Eigen::Affine3d::Identity());
            if (nodes.empty())
                throw Error("mesh '" + path + "': no triangles");
            return nodes;
        }
    } // namespace

    TriangleMesh readTriangleMesh(const std::string &path)
    {
        TriangleMesh all;
        for (const NodeMesh &node : readNodeMeshes(path))
            all.append(node.mesh);
        return all;
    }

    std::shared_ptr<const MeshBvh> loadMesh(const std::string &path)
    {
        return toBvh(readTriangleMesh(path));
    }

    std::vector<WorkspaceObject> loadMeshObjects(const std::string &path, ObjectKind kind)
    {
        std::vector<WorkspaceObject> objects;
        for (const NodeMesh &node : readNodeMeshes(path))
        {
            const std::vector<TriangleMesh> parts = node.mesh.connectedComponents();
            for (std::size_t i = 0; i < parts.size(); ++i)
            {
                const Eigen::AlignedBox3d box = parts[i].bounds();
                WorkspaceObject object;
                object.name = node.name + "/" + std::to_string(i);
                object.kind = kind;
                object.pose.position = box.center();
                object.extents = box.sizes();
                object.shape = ShapeKind::Mesh;
                object.geometry =
                    toBvh(parts[i].transformed(Eigen::Affine3d(Eigen::Translation3d(-box.center()))));
                objects.push_back(std::move(object));
            }
        }
        return objects;
    }
} // namespace ompl_portfolio
