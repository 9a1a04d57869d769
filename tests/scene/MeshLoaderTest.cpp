// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_portfolio/scene/MeshLoader.h"

#include "ompl_portfolio/core/Error.h"
#include "ompl_portfolio/scene/MeshWriter.h"
#include "support/TempDirectory.h"

#include <fcl/geometry/bvh/BVH_model.h>
#include <gtest/gtest.h>

#include <cstdio>
#include <regex>

namespace
{
    using namespace ompl_portfolio;
    using ompl_portfolio::test::TempDirectory;
    using ompl_portfolio::test::writeBytes;

    bool contains(const std::string &text, const std::string &part)
    {
        return text.find(part) != std::string::npos;
    }

    const MeshBox kUnitBox{Eigen::Vector3d(1.0, 2.0, 3.0), Eigen::Vector3d(0.5, 0.25, 1.0), 0.0};
    const MeshBox kFarBox{Eigen::Vector3d(-4.0, 0.0, 0.5), Eigen::Vector3d(1.0, 1.0, 1.0), 0.0};

    /// ASCII STL of the meshes: every facet repeats its vertices, as STL always does.
    std::string asciiStl(const std::vector<TriangleMesh> &meshes)
    {
        std::string text = "solid test\n";
        char line[160];
        for (const TriangleMesh &mesh : meshes)
            for (const auto &t : mesh.triangles)
            {
                text += " facet normal 0 0 0\n  outer loop\n";
                for (int index : t)
                {
                    const Eigen::Vector3d &v = mesh.vertices[static_cast<std::size_t>(index)];
                    std::snprintf(line, sizeof line, "   vertex %.9g %.9g %.9g\n", v.x(), v.y(), v.z());
                    text += line;
                }
                text += "  endloop\n endfacet\n";
            }
        return text + "endsolid test\n";
    }

    /// The OBJ text without its "o" lines: one soup of all the boxes.
    std::string objSoup(const std::vector<MeshBox> &boxes)
    {
        return std::regex_replace(toObj(boxes), std::regex("^o [^\n]*\n", std::regex::multiline), "");
    }

    void expectVectorNear(const Eigen::Vector3d &actual, const Eigen::Vector3d &expected,
                          double tolerance = 1e-6)
    {
        EXPECT_NEAR((actual - expected).norm(), 0.0, tolerance)
            << "actual " << actual.transpose() << ", expected " << expected.transpose();
    }

    void expectObjectIsBox(const WorkspaceObject &object, const MeshBox &box, ObjectKind kind)
    {
        EXPECT_EQ(object.kind, kind);
        EXPECT_EQ(object.shape, ShapeKind::Mesh);
        expectVectorNear(object.pose.position, box.center);
        EXPECT_TRUE(object.pose.orientation.isApprox(Eigen::Quaterniond::Identity()));
        expectVectorNear(object.extents, box.size);
        ASSERT_NE(object.geometry, nullptr);
        // The geometry is in the object's frame: centred on the origin.
        const auto *bvh = dynamic_cast<const MeshBvh *>(object.geometry.get());
        ASSERT_NE(bvh, nullptr);
        EXPECT_EQ(bvh->num_tris, 12);
        expectVectorNear(bvh->aabb_local.center(), Eigen::Vector3d::Zero());
    }

    TEST(MeshLoader, ObjWithOneObjectPerBoxGivesOneWorkspaceObjectEach)
    {
        TempDirectory dir;
        writeObj(dir.file("world.obj"), {kUnitBox, kFarBox});
        const auto objects = loadMeshObjects(dir.file("world.obj"), ObjectKind::Obstacle);
        ASSERT_EQ(objects.size(), 2U);
        expectObjectIsBox(objects[0], kUnitBox, ObjectKind::Obstacle);
        expectObjectIsBox(objects[1], kFarBox, ObjectKind::Obstacle);
        EXPECT_EQ(objects[0].name, "box0/0");
        EXPECT_EQ(objects[1].name, "box1/0");
    }

    TEST(MeshLoader, ObjSoupIsSplitIntoConnectedComponents)
    {
        TempDirectory dir;
        writeBytes(dir.file("soup.obj"), objSoup({kUnitBox, kFarBox}));
        const auto objects = loadMeshObjects(dir.file("soup.obj"), ObjectKind::Obstacle);
        ASSERT_EQ(objects.size(), 2U);
        expectObjectIsBox(objects[0], kUnitBox, ObjectKind::Obstacle);
        expectObjectIsBox(objects[1], kFarBox, ObjectKind::Obstacle);
    }

    TEST(MeshLoader, AsciiStlWithRepeatedVerticesIsWeldedAndSplit)
    {
        TempDirectory dir;
        writeBytes(dir.file("two.stl"), asciiStl({boxMesh(kUnitBox), boxMesh(kFarBox)}));
        const auto objects = loadMeshObjects(dir.file("two.stl"), ObjectKind::StartPose);
        ASSERT_EQ(objects.size(), 2U);
        expectObjectIsBox(objects[0], kUnitBox, ObjectKind::StartPose);
        expectObjectIsBox(objects[1], kFarBox, ObjectKind::StartPose);
        EXPECT_EQ(objects[0].name, "test/0"); // the node is named after the STL solid
    }

    TEST(MeshLoader, LoadMeshKeepsTheFileFrameAndAllTriangles)
    {
        TempDirectory dir;
        writeObj(dir.file("robot.obj"), {kUnitBox, kFarBox});
        const auto bvh = loadMesh(dir.file("robot.obj"));
        EXPECT_EQ(bvh->num_tris, 24);
        expectVectorNear(bvh->aabb_local.min_, Eigen::Vector3d(-4.5, -0.5, 0.0));
        expectVectorNear(bvh->aabb_local.max_, Eigen::Vector3d(1.25, 2.125, 3.5));
    }

    /// Two nodes instancing one tetrahedron, translated: node transforms must be applied.
    const char *kTwoTetrahedraDae = R"(<?xml version="1.0" encoding="utf-8"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
  <asset><unit name="meter" meter="1"/><up_axis>Z_UP</up_axis></asset>
  <library_geometries>
    <geometry id="tet" name="tet">
      <mesh>
        <source id="tet-positions">
          <float_array id="tet-positions-array" count="12">0 0 0 1 0 0 0 1 0 0 0 1</float_array>
          <technique_common>
            <accessor source="#tet-positions-array" count="4" stride="3">
              <param name="X" type="float"/><param name="Y" type="float"/><param name="Z" type="float"/>
            </accessor>
          </technique_common>
        </source>
        <vertices id="tet-vertices"><input semantic="POSITION" source="#tet-positions"/></vertices>
        <triangles count="4">
          <input semantic="VERTEX" source="#tet-vertices" offset="0"/>
          <p>0 2 1 0 1 3 0 3 2 1 2 3</p>
        </triangles>
      </mesh>
    </geometry>
  </library_geometries>
  <library_visual_scenes>
    <visual_scene id="scene" name="scene">
      <node id="left" name="left"><translate>5 0 0</translate><instance_geometry url="#tet"/></node>
      <node id="right" name="right"><translate>0 7 0</translate><instance_geometry url="#tet"/></node>
    </visual_scene>
  </library_visual_scenes>
  <scene><instance_visual_scene url="#scene"/></scene>
</COLLADA>
)";

    TEST(MeshLoader, ColladaNodesAreObjectsWithTheirTransforms)
    {
        TempDirectory dir;
        writeBytes(dir.file("tets.dae"), kTwoTetrahedraDae);
        const auto objects = loadMeshObjects(dir.file("tets.dae"), ObjectKind::Obstacle);
        ASSERT_EQ(objects.size(), 2U);
        EXPECT_EQ(objects[0].name, "left/0");
        EXPECT_EQ(objects[1].name, "right/0");
        // Z_UP is kept as written, not turned to Assimp's Y up.
        expectVectorNear(objects[0].pose.position, Eigen::Vector3d(5.5, 0.5, 0.5));
        expectVectorNear(objects[1].pose.position, Eigen::Vector3d(0.5, 7.5, 0.5));
        expectVectorNear(objects[0].extents, Eigen::Vector3d(1.0, 1.0, 1.0));
        EXPECT_EQ(loadMesh(dir.file("tets.dae"))->num_tris, 8);
    }

    /// The Error's message for loading `path`, or "" if it loads.
    std::string loadError(const std::string &path)
    {
        try
        {
            loadMeshObjects(path, ObjectKind::Obstacle);
        }
        catch (const Error &e)
        {
            EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << e.what();
            return e.what();
        }
        return "";
    }

    TEST(MeshLoader, MissingFileIsAnErrorNamingIt)
    {
        TempDirectory dir;
        const std::string message = loadError(dir.file("absent.obj"));
        EXPECT_TRUE(contains(message, dir.file("absent.obj"))) << message;
        EXPECT_TRUE(contains(message, "No such file")) << message;
        EXPECT_THROW(loadMesh(dir.file("absent.obj")), Error);
    }

    TEST(MeshLoader, MalformedFilesAreErrorsWithAssimpsReason)
    {
        TempDirectory dir;
        writeBytes(dir.file("truncated.dae"), std::string(kTwoTetrahedraDae).substr(0, 300));
        writeBytes(dir.file("short.stl"), std::string("\x01\x02\x03\x04 not an stl", 16));
        writeBytes(dir.file("scene.xyz123"), "this is no mesh format\n");
        for (const char *name : {"truncated.dae", "short.stl", "scene.xyz123"})
        {
            const std::string message = loadError(dir.file(name));
            EXPECT_TRUE(contains(message, "mesh '" + dir.file(name) + "': ")) << message;
            EXPECT_GT(message.size(), dir.file(name).size() + 12) << "no reason given: " << message;
            EXPECT_FALSE(contains(message, "magic")) << "Assimp's placeholder name leaked: " << message;
        }
    }

    TEST(MeshLoader, FileWithoutTrianglesIsAnError)
    {
        TempDirectory dir;
        writeBytes(dir.file("lines.obj"), "v 0 0 0\nv 1 0 0\nv 1 1 0\nl 1 2\nl 2 3\n");
        const std::string message = loadError(dir.file("lines.obj"));
        EXPECT_TRUE(contains(message, "mesh '" + dir.file("lines.obj") + "': ")) << message;
        EXPECT_TRUE(contains(message, "no triangles")) << message;
        EXPECT_THROW(loadMesh(dir.file("lines.obj")), Error);
    }
} // namespace
