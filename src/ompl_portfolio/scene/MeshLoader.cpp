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

        /// OMPL.app's post-processing (`RigidBodyGeometry::addRobotMesh` / `setEnvironmentMesh`):
        /// the vertices of the processed meshes decide the robot's centre, so the steps must be
        /// the same. ValidateDataStructure changes nothing; it turns a malformed file into an error.
        constexpr unsigned kOmplAppSteps = aiProcess_GenNormals | aiProcess_Triangulate |
                                           aiProcess_JoinIdenticalVertices | aiProcess_SortByPType |
                                           aiProcess_OptimizeGraph | aiProcess_ValidateDataStructure;

        /// A file as Assimp reads it with OMPL.app's settings (COLLADA up axis applied), or
        /// without OptimizeGraph to keep the nodes that name workspace objects.
        struct ImportedMesh
        {
            std::vector<NodeMesh> nodes;                        ///< every node that references triangles
            Eigen::Vector3d vertexSum{Eigen::Vector3d::Zero()}; ///< over every mesh's vertices
            std::size_t vertexCount = 0;
        };

        ImportedMesh importMesh(const std::string &path, bool keepNodes)
        {
            // Read the bytes ourselves so a missing or unreadable file gets the project's message.
            const std::string bytes = readFile(path, "mesh");
            Assimp::Importer importer;
            const unsigned steps =
                keepNodes ? kOmplAppSteps & ~unsigned(aiProcess_OptimizeGraph) : kOmplAppSteps;
            const aiScene *scene =
                importer.ReadFileFromMemory(bytes.data(), bytes.size(), steps, extensionOf(path).c_str());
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

            ImportedMesh imported;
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
                    {
                        const aiMesh &mesh = *scene->mMeshes[node.mMeshes[i]];
                        entry.mesh.append(trianglesOf(mesh), transform);
                        // As upstream's sceneCenter: every vertex of every mesh, whatever its primitives.
                        for (unsigned v = 0; v < mesh.mNumVertices; ++v)
                            imported.vertexSum +=
                                transform * Eigen::Vector3d(mesh.mVertices[v].x, mesh.mVertices[v].y,
                                                            mesh.mVertices[v].z);
                        imported.vertexCount += mesh.mNumVertices;
                    }
                    if (!entry.mesh.empty())
                        imported.nodes.push_back(std::move(entry));
                }
                for (unsigned i = 0; i < node.mNumChildren; ++i)
                    visit(*node.mChildren[i], transform);
            };
            visit(*scene->mRootNode, Eigen::Affine3d::Identity());
            if (imported.nodes.empty())
                throw Error("mesh '" + path + "': no triangles");
            return imported;
        }
    } // namespace

    TriangleMesh readTriangleMesh(const std::string &path)
    {
        TriangleMesh all;
        for (const NodeMesh &node : importMesh(path, false).nodes)
            all.append(node.mesh);
        return all;
    }

    RobotMesh readRobotMesh(const std::string &path, bool planar)
    {
        const ImportedMesh imported = importMesh(path, false);
        RobotMesh robot;
        robot.centre = imported.vertexSum / static_cast<double>(imported.vertexCount);
        if (planar)
            robot.centre.z() = 0.0;
        TriangleMesh all;
        for (const NodeMesh &node : imported.nodes)
            all.append(node.mesh);
        robot.mesh = all.transformed(Eigen::Affine3d(Eigen::Translation3d(-robot.centre)));
        return robot;
    }

    std::shared_ptr<const MeshBvh> loadMesh(const std::string &path)
    {
        return toBvh(readTriangleMesh(path));
    }

    std::vector<WorkspaceObject> loadMeshObjects(const std::string &path, ObjectKind kind)
    {
        std::vector<WorkspaceObject> objects;
        for (const NodeMesh &node : importMesh(path, true).nodes)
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
