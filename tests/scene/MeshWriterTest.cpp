// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_portfolio/scene/MeshWriter.h"

#include "ompl_portfolio/core/Error.h"
#include "ompl_portfolio/scene/TriangleMesh.h"
#include "support/TempDirectory.h"

#include <fcl/geometry/bvh/BVH_model.h>
#include <gtest/gtest.h>

#include <cmath>

namespace
{
    using namespace ompl_portfolio;

    /// Signed volume by the divergence theorem: the box's volume only if the surface is closed
    /// and every triangle is wound counter-clockwise seen from outside.
    double signedVolume(const TriangleMesh &mesh)
    {
        double volume = 0.0;
        for (const auto &t : mesh.triangles)
        {
            const Eigen::Vector3d &a = mesh.vertices[static_cast<std::size_t>(t[0])];
            const Eigen::Vector3d &b = mesh.vertices[static_cast<std::size_t>(t[1])];
            const Eigen::Vector3d &c = mesh.vertices[static_cast<std::size_t>(t[2])];
            volume += a.dot(b.cross(c)) / 6.0;
        }
        return volume;
    }

    TEST(BoxMesh, IsAClosedOutwardWoundSurfaceOfTheBox)
    {
        const MeshBox box{Eigen::Vector3d(1.0, -2.0, 0.5), Eigen::Vector3d(0.4, 0.2, 0.1), 0.0};
        const TriangleMesh mesh = boxMesh(box);
        ASSERT_EQ(mesh.vertices.size(), 8U);
        ASSERT_EQ(mesh.triangles.size(), 12U);
        EXPECT_NEAR(signedVolume(mesh), 0.4 * 0.2 * 0.1, 1e-12);
        for (const auto &t : mesh.triangles)
        {
            const Eigen::Vector3d &a = mesh.vertices[static_cast<std::size_t>(t[0])];
            const Eigen::Vector3d normal = (mesh.vertices[static_cast<std::size_t>(t[1])] - a)
                                               .cross(mesh.vertices[static_cast<std::size_t>(t[2])] - a);
            const Eigen::Vector3d centroid = (a + mesh.vertices[static_cast<std::size_t>(t[1])] +
                                              mesh.vertices[static_cast<std::size_t>(t[2])]) /
                                             3.0;
            EXPECT_GT(normal.dot(centroid - box.center), 0.0);
        }
        EXPECT_TRUE(mesh.bounds().isApprox(
            Eigen::AlignedBox3d(Eigen::Vector3d(0.8, -2.1, 0.45), Eigen::Vector3d(1.2, -1.9, 0.55))));
    }

    TEST(BoxMesh, YawTurnsTheBoxAboutItsCentre)
    {
        const TriangleMesh mesh =
            boxMesh({Eigen::Vector3d(1.0, 1.0, 0.0), Eigen::Vector3d(2.0, 1.0, 1.0), M_PI / 2});
        const Eigen::AlignedBox3d bounds = mesh.bounds();
        EXPECT_TRUE(bounds.min().isApprox(Eigen::Vector3d(0.5, 0.0, -0.5), 1e-12));
        EXPECT_TRUE(bounds.max().isApprox(Eigen::Vector3d(1.5, 2.0, 0.5), 1e-12));
        EXPECT_NEAR(signedVolume(mesh), 2.0, 1e-12);
    }

    TEST(TriangleMesh, WeldingMergesEqualPositionsAndDropsUnusedVertices)
    {
        TriangleMesh mesh;
        mesh.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}, {9, 9, 9}};
        mesh.triangles = {{0, 1, 2}, {3, 5, 4}};
        const TriangleMesh welded = mesh.welded();
        EXPECT_EQ(welded.vertices.size(), 4U);
        ASSERT_EQ(welded.triangles.size(), 2U);
        EXPECT_EQ(welded.triangles[1], (std::array<int, 3>{1, 3, 2}));
        EXPECT_EQ(mesh.connectedComponents().size(), 1U);
    }

    TEST(TriangleMesh, ComponentsAreJoinedOnlyBySharedPositions)
    {
        const MeshBox a{Eigen::Vector3d::Zero(), Eigen::Vector3d::Ones(), 0.0};
        const MeshBox touching{Eigen::Vector3d(1.0, 1.0, 1.0), Eigen::Vector3d::Ones(),
                               0.0}; // shares a corner
        const MeshBox apart{Eigen::Vector3d(5.0, 0.0, 0.0), Eigen::Vector3d::Ones(), 0.0};
        TriangleMesh soup;
        for (const MeshBox &box : {a, apart, touching})
            soup.append(boxMesh(box));
        const auto parts = soup.connectedComponents();
        ASSERT_EQ(parts.size(), 2U);
        EXPECT_EQ(parts[0].triangles.size(), 24U); // a and touching, in order of first triangle
        EXPECT_EQ(parts[0].vertices.size(), 15U);
        EXPECT_EQ(parts[1].triangles.size(), 12U);
        EXPECT_TRUE(parts[1].bounds().center().isApprox(apart.center));
    }

    TEST(TriangleMesh, ToBvhKeepsTheMeshAndRejectsAnEmptyOne)
    {
        const auto bvh = toBvh(boxMesh({Eigen::Vector3d(1.0, 0.0, 0.0), Eigen::Vector3d::Ones(), 0.0}));
        EXPECT_EQ(bvh->num_tris, 12);
        EXPECT_EQ(bvh->num_vertices, 8);
        EXPECT_TRUE(bvh->aabb_local.center().isApprox(Eigen::Vector3d(1.0, 0.0, 0.0)));
        EXPECT_THROW(toBvh(TriangleMesh{}), Error);
    }

    TEST(MeshWriter, ObjTextIsOneObjectPerBoxWithGlobalOneBasedIndices)
    {
        const std::string text =
            toObj({{Eigen::Vector3d::Zero(), Eigen::Vector3d::Ones(), 0.0},
                   {Eigen::Vector3d(2.0, 0.0, 0.0), Eigen::Vector3d(0.1, 0.2, 0.3), 0.0}});
        EXPECT_EQ(text.rfind("# ompl_portfolio generated mesh: 2 boxes\no box0\nv -0.5 -0.5 -0.5\n", 0), 0U)
            << text;
        EXPECT_NE(text.find("\no box1\nv 1.95 -0.1 -0.15\n"), std::string::npos) << text;
        EXPECT_NE(text.find("\nf 9 11 10\n"), std::string::npos) << text; // box1's first face
        EXPECT_EQ(text.find("-0 "), std::string::npos) << "negative zero written";
    }

    TEST(MeshWriter, WriteObjWritesTheTextAndNamesTheFileOnFailure)
    {
        test::TempDirectory dir;
        const std::vector<MeshBox> boxes{
            {Eigen::Vector3d(0.25, 0.5, 0.0), Eigen::Vector3d(0.5, 0.1, 0.2), 0.3}};
        writeObj(dir.file("a.obj"), boxes);
        EXPECT_EQ(test::readBytes(dir.file("a.obj")), toObj(boxes));
        try
        {
            writeObj(dir.file("missing/a.obj"), boxes);
            FAIL() << "writing into a missing folder succeeded";
        }
        catch (const Error &e)
        {
            EXPECT_NE(std::string(e.what()).find("cannot write mesh '" + dir.file("missing/a.obj") + "'"),
                      std::string::npos)
                << e.what();
        }
    }
} // namespace
