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
        // Z_UP turned into Assimp's Y up, as OMPL.app reads it: (x, y, z) -> (x, z, -y).
        expectVectorNear(objects[0].pose.position, Eigen::Vector3d(5.5, 0.5, -0.5));
        expectVectorNear(objects[1].pose.position, Eigen::Vector3d(0.5, 0.5, -7.5));
        expectVectorNear(objects[0].extents, Eigen::Vector3d(1.0, 1.0, 1.0));
        EXPECT_EQ(loadMesh(dir.file("tets.dae"))->num_tris, 8);
    }

    /// A COLLADA file with one triangle (1, 2, 3), (4, 2, 3), (1, 5, 3) under `upAxis` and `unit`
    /// metres per file unit.
    std::string oneTriangleDae(const std::string &upAxis, const std::string &unit = "1")
    {
        return R"(<?xml version="1.0" encoding="utf-8"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
  <asset><unit name="u" meter=")" +
               unit + R"("/><up_axis>)" + upAxis + R"(</up_axis></asset>
  <library_geometries>
    <geometry id="tri" name="tri">
      <mesh>
        <source id="tri-positions">
          <float_array id="tri-positions-array" count="9">1 2 3 4 2 3 1 5 3</float_array>
          <technique_common>
            <accessor source="#tri-positions-array" count="3" stride="3">
              <param name="X" type="float"/><param name="Y" type="float"/><param name="Z" type="float"/>
            </accessor>
          </technique_common>
        </source>
        <vertices id="tri-vertices"><input semantic="POSITION" source="#tri-positions"/></vertices>
        <triangles count="1"><input semantic="VERTEX" source="#tri-vertices" offset="0"/><p>0 1 2</p></triangles>
      </mesh>
    </geometry>
  </library_geometries>
  <library_visual_scenes>
    <visual_scene id="scene" name="scene"><node id="n" name="n"><instance_geometry url="#tri"/></node></visual_scene>
  </library_visual_scenes>
  <scene><instance_visual_scene url="#scene"/></scene>
</COLLADA>
)";
    }

    /// The mesh's vertices in triangle order.
    std::vector<Eigen::Vector3d> cornersOf(const TriangleMesh &mesh)
    {
        std::vector<Eigen::Vector3d> corners;
        for (const auto &t : mesh.triangles)
            for (int i : t)
                corners.push_back(mesh.vertices[static_cast<std::size_t>(i)]);
        return corners;
    }

    TEST(MeshLoader, ColladaUpAxisIsAppliedAsAssimpAppliesIt)
    {
        TempDirectory dir;
        writeBytes(dir.file("z.dae"), oneTriangleDae("Z_UP"));
        writeBytes(dir.file("y.dae"), oneTriangleDae("Y_UP"));
        writeBytes(dir.file("cm.dae"), oneTriangleDae("Y_UP", "0.01"));
        // Y_UP is Assimp's own frame: as written.
        const auto y = cornersOf(readTriangleMesh(dir.file("y.dae")));
        ASSERT_EQ(y.size(), 3u);
        expectVectorNear(y[0], Eigen::Vector3d(1, 2, 3));
        expectVectorNear(y[1], Eigen::Vector3d(4, 2, 3));
        expectVectorNear(y[2], Eigen::Vector3d(1, 5, 3));
        // Z_UP: the file's z becomes y, its y becomes -z (a rotation of -90 degrees about x).
        const auto z = cornersOf(readTriangleMesh(dir.file("z.dae")));
        ASSERT_EQ(z.size(), 3u);
        expectVectorNear(z[0], Eigen::Vector3d(1, 3, -2));
        expectVectorNear(z[1], Eigen::Vector3d(4, 3, -2));
        expectVectorNear(z[2], Eigen::Vector3d(1, 3, -5));
        // The unit scales to metres.
        const auto cm = cornersOf(readTriangleMesh(dir.file("cm.dae")));
        ASSERT_EQ(cm.size(), 3u);
        expectVectorNear(cm[1], Eigen::Vector3d(0.04, 0.02, 0.03), 1e-8);
        // Workspace objects are in the same frame.
        const auto objects = loadMeshObjects(dir.file("z.dae"), ObjectKind::Obstacle);
        ASSERT_EQ(objects.size(), 1u);
        expectVectorNear(objects[0].pose.position, Eigen::Vector3d(2.5, 3.0, -3.5));
    }

    /// A square pyramid: base [0, 2] x [0, 2] at z = 0 (two triangles), apex (1, 1, 4), shifted by
    /// `offset`. Written as OBJ with 5 shared vertices and no normals.
    std::string pyramidObj(const Eigen::Vector3d &offset)
    {
        const double corners[5][3] = {{0, 0, 0}, {2, 0, 0}, {2, 2, 0}, {0, 2, 0}, {1, 1, 4}};
        std::string text;
        char line[128];
        for (const auto &c : corners)
        {
            std::snprintf(line, sizeof line, "v %g %g %g\n", c[0] + offset.x(), c[1] + offset.y(),
                          c[2] + offset.z());
            text += line;
        }
        return text + "f 1 3 2\nf 1 4 3\nf 1 2 5\nf 2 3 5\nf 3 4 5\nf 4 1 5\n";
    }

    TEST(MeshLoader, RobotCentreIsTheMeanOfTheJoinedVerticesAsOmplAppComputesIt)
    {
        TempDirectory dir;
        writeBytes(dir.file("pyramid.obj"), pyramidObj(Eigen::Vector3d(10, -3, 0.5)));
        // By hand: faces get their own normals and vertices are joined only where position and
        // normal agree. A base corner lies on the base and on two sides (3 vertices), the apex on
        // four sides (4): 16 vertices, the apex 4 times. Mean of z: (4 x 4) / 16 = 1 above the
        // base; of x and y the base's middle (1, 1). Not the bounding box centre (z = 2) and not
        // the mean of the 5 distinct corners (z = 0.8).
        const RobotMesh robot = readRobotMesh(dir.file("pyramid.obj"), false);
        expectVectorNear(robot.centre, Eigen::Vector3d(11, -2, 1.5));
        const Eigen::AlignedBox3d box = robot.mesh.bounds();
        expectVectorNear(box.min(), Eigen::Vector3d(-1, -1, -1));
        expectVectorNear(box.max(), Eigen::Vector3d(1, 1, 3));
        EXPECT_EQ(robot.mesh.triangles.size(), 6u);
        // Planar problems shift in x and y only.
        const RobotMesh planar = readRobotMesh(dir.file("pyramid.obj"), true);
        expectVectorNear(planar.centre, Eigen::Vector3d(11, -2, 0));
        expectVectorNear(planar.mesh.bounds().min(), Eigen::Vector3d(-1, -1, 0.5));
    }

    TEST(MeshLoader, RobotCentreOfAZUpColladaFileIsInTheTurnedFrame)
    {
        TempDirectory dir;
        writeBytes(dir.file("z.dae"), oneTriangleDae("Z_UP"));
        // Vertices (1, 3, -2), (4, 3, -2), (1, 3, -5): one face, one normal, 3 vertices.
        const RobotMesh robot = readRobotMesh(dir.file("z.dae"), false);
        expectVectorNear(robot.centre, Eigen::Vector3d(2, 3, -3));
        const auto corners = cornersOf(robot.mesh);
        ASSERT_EQ(corners.size(), 3u);
        expectVectorNear(corners[0], Eigen::Vector3d(-1, 0, 1));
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
