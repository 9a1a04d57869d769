// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_portfolio/scene/DepthCamera.h"

#include "ompl_portfolio/core/Error.h"
#include "ompl_portfolio/scene/MeshWriter.h"
#include "ompl_portfolio/scene/TriangleMesh.h"
#include "support/Scenes.h"

#include <fcl/geometry/bvh/BVH_model.h>
#include <gtest/gtest.h>

#include <cmath>

namespace
{
    using namespace ompl_portfolio;

    WorkspaceObject box(const Eigen::Vector3d &centre, const Eigen::Vector3d &extents, double yaw = 0.0)
    {
        return test::boxObject(centre, extents, yaw);
    }

    /// The same box as a triangle mesh object (geometry in the object's frame).
    WorkspaceObject meshBox(const Eigen::Vector3d &centre, const Eigen::Vector3d &extents)
    {
        WorkspaceObject object = box(centre, extents);
        object.shape = ShapeKind::Mesh;
        object.geometry = toBvh(boxMesh(MeshBox{Eigen::Vector3d::Zero(), extents, 0.0}));
        return object;
    }

    DepthCameraParameters smallCamera(double noise)
    {
        DepthCameraParameters p;
        p.width = 64;
        p.height = 48;
        p.depthNoise = noise;
        return p;
    }

    TEST(DepthCamera, RayHitsTheNearFaceOfABoxAtItsExactDistance)
    {
        const std::vector<WorkspaceObject> objects{box({2.0, 0.0, 0.0}, {1.0, 1.0, 1.0})};
        EXPECT_DOUBLE_EQ(*DepthCamera::castRay(objects, Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX()),
                         1.5);
        EXPECT_FALSE(DepthCamera::castRay(objects, Eigen::Vector3d::Zero(), -Eigen::Vector3d::UnitX()));
        EXPECT_FALSE(DepthCamera::castRay(objects, Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitY()));
        // A box turned 45 degrees about z shows its edge at centre - half diagonal.
        const std::vector<WorkspaceObject> turned{box({3.0, 0.0, 0.0}, {1.0, 1.0, 1.0}, M_PI / 4)};
        EXPECT_NEAR(*DepthCamera::castRay(turned, Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX()),
                    3.0 - std::sqrt(0.5), 1e-12);
        // The nearer of two boxes wins; from inside a box the ray meets its far wall.
        const std::vector<WorkspaceObject> two{box({5.0, 0.0, 0.0}, {1.0, 1.0, 1.0}), objects[0]};
        EXPECT_DOUBLE_EQ(*DepthCamera::castRay(two, Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX()), 1.5);
        EXPECT_DOUBLE_EQ(
            *DepthCamera::castRay(objects, Eigen::Vector3d(2.0, 0.0, 0.0), Eigen::Vector3d::UnitX()), 0.5);
    }

    TEST(DepthCamera, MeshObjectsGiveTheDepthOfTheSameBox)
    {
        const std::vector<WorkspaceObject> mesh{meshBox({2.0, 0.1, -0.2}, {1.0, 0.8, 0.6})};
        const std::vector<WorkspaceObject> solid{box({2.0, 0.1, -0.2}, {1.0, 0.8, 0.6})};
        for (const Eigen::Vector3d &direction :
             {Eigen::Vector3d(1.0, 0.0, 0.0), Eigen::Vector3d(1.0, 0.1, -0.05).normalized(),
              Eigen::Vector3d(1.0, -0.15, 0.05).normalized()})
        {
            const auto a = DepthCamera::castRay(mesh, Eigen::Vector3d::Zero(), direction);
            const auto b = DepthCamera::castRay(solid, Eigen::Vector3d::Zero(), direction);
            ASSERT_TRUE(a && b);
            EXPECT_NEAR(*a, *b, 1e-12);
        }
        EXPECT_FALSE(DepthCamera::castRay(mesh, Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitY()));
    }

    TEST(DepthCamera, DepthOfAFacePerpendicularToTheAxisIsExactWithoutNoise)
    {
        // The face x = 1.5 fills the view: every pixel reads depth 1.5 along the optical axis.
        const DepthCamera camera(smallCamera(0.0));
        const std::vector<WorkspaceObject> objects{box({2.0, 0.0, 0.0}, {1.0, 6.0, 6.0})};
        const DepthScan scan =
            camera.scan(objects, lookAt(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX()), 1);
        ASSERT_EQ(scan.points.size(), 64u * 48u);
        EXPECT_EQ(scan.origin, Eigen::Vector3d::Zero());
        for (double depth : scan.depth)
            EXPECT_NEAR(depth, 1.5, 1e-12);
        for (const Eigen::Vector3d &p : scan.points)
            EXPECT_NEAR(p.x(), 1.5, 1e-12);
    }

    TEST(DepthCamera, OpticalFrameLooksAlongZWithImageYDown)
    {
        const Eigen::Isometry3d pose = lookAt(Eigen::Vector3d(0.0, -2.0, 0.0), Eigen::Vector3d::Zero());
        EXPECT_TRUE(pose.linear().col(2).isApprox(Eigen::Vector3d::UnitY()));
        EXPECT_TRUE(pose.linear().col(0).isApprox(Eigen::Vector3d::UnitX()));
        EXPECT_TRUE(pose.linear().col(1).isApprox(-Eigen::Vector3d::UnitZ()));
        EXPECT_THROW(lookAt(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()), Error);
        EXPECT_THROW(lookAt(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ()), Error);
    }

    TEST(DepthCamera, NoiseIsGaussianWithTheGivenDeviationAndTheSameForASeed)
    {
        const double sigma = 0.01;
        const DepthCamera camera(smallCamera(sigma));
        const std::vector<WorkspaceObject> objects{box({2.0, 0.0, 0.0}, {1.0, 6.0, 6.0})};
        const Eigen::Isometry3d pose = lookAt(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX());
        const DepthScan a = camera.scan(objects, pose, 7), b = camera.scan(objects, pose, 7),
                        c = camera.scan(objects, pose, 8);
        ASSERT_EQ(a.points.size(), b.points.size());
        for (std::size_t i = 0; i < a.points.size(); ++i)
            EXPECT_EQ(a.points[i], b.points[i]);
        EXPECT_NE(a.points.front(), c.points.front());
        double sum = 0.0, squares = 0.0;
        for (double depth : a.depth)
        {
            sum += depth - 1.5;
            squares += (depth - 1.5) * (depth - 1.5);
        }
        const double n = static_cast<double>(a.depth.size());
        EXPECT_NEAR(sum / n, 0.0, 4.0 * sigma / std::sqrt(n));
        EXPECT_NEAR(std::sqrt(squares / n), sigma, 0.1 * sigma);
    }

    TEST(DepthCamera, ReadingsOutsideTheRangeLimitsAreDropped)
    {
        DepthCameraParameters p = smallCamera(0.0);
        p.maxRange = 1.4;
        const std::vector<WorkspaceObject> objects{box({2.0, 0.0, 0.0}, {1.0, 6.0, 6.0})};
        const Eigen::Isometry3d pose = lookAt(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX());
        const DepthScan far = DepthCamera(p).scan(objects, pose, 1);
        EXPECT_TRUE(far.points.empty());
        EXPECT_TRUE(std::isnan(far.depth.front()));
        p.maxRange = 5.0;
        p.minRange = 1.6;
        EXPECT_TRUE(DepthCamera(p).scan(objects, pose, 1).points.empty());
    }

    TEST(DepthCamera, BadParametersAndUnsensableShapesAreErrors)
    {
        DepthCameraParameters p;
        p.width = 0;
        EXPECT_THROW(DepthCamera{p}, Error);
        p = DepthCameraParameters();
        p.horizontalFov = M_PI;
        EXPECT_THROW(DepthCamera{p}, Error);
        p = DepthCameraParameters();
        p.minRange = 2.0;
        p.maxRange = 1.0;
        EXPECT_THROW(DepthCamera{p}, Error);
        p = DepthCameraParameters();
        p.depthNoise = -1.0;
        EXPECT_THROW(DepthCamera{p}, Error);

        WorkspaceObject other = box({2.0, 0.0, 0.0}, {1.0, 1.0, 1.0});
        other.shape = ShapeKind::Other;
        EXPECT_THROW(DepthCamera::castRay({other}, Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX()), Error);
        WorkspaceObject hollow = box({2.0, 0.0, 0.0}, {1.0, 1.0, 1.0});
        hollow.shape = ShapeKind::Mesh; // without geometry
        EXPECT_THROW(DepthCamera::castRay({hollow}, Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX()),
                     Error);
        EXPECT_THROW(viewpointsAround(Eigen::AlignedBox3d(Eigen::Vector3d::Zero(), Eigen::Vector3d::Ones()),
                                      0, 0.5, DepthCamera()),
                     Error);
    }

    TEST(DepthCamera, ScenesAreSensedWithoutTheMovingBodyAndPlanarBoxesAsPrisms)
    {
        Scene scene;
        scene.dimension = 2;
        scene.bounds = Eigen::AlignedBox3d(Eigen::Vector3d::Zero(), Eigen::Vector3d(1.0, 1.0, 0.0));
        WorkspaceObject obstacle = box({0.5, 0.5, 0.0}, {0.2, 0.1, 0.0});
        WorkspaceObject start = box({0.1, 0.1, 0.0}, {0.1, 0.03, 0.0});
        start.kind = ObjectKind::StartPose;
        scene.objects = {start, obstacle};
        const std::vector<WorkspaceObject> sensed = sensedObstacles(scene, 0.1);
        ASSERT_EQ(sensed.size(), 1u);
        EXPECT_DOUBLE_EQ(sensed[0].extents.z(), 0.1);
        EXPECT_DOUBLE_EQ(sensed[0].pose.position.z(), 0.05);

        SensingParameters parameters;
        parameters.camera = smallCamera(0.0);
        parameters.viewpoints = 2;
        const std::vector<DepthScan> scans = senseScene(scene, parameters);
        ASSERT_EQ(scans.size(), 2u);
        for (const DepthScan &scan : scans)
        {
            EXPECT_FALSE(scan.points.empty());
            for (const Eigen::Vector3d &p : scan.points) // on the prism, never on the start pose
            {
                EXPECT_NEAR(p.x(), 0.5, 0.1 + 1e-9);
                EXPECT_NEAR(p.y(), 0.5, 0.05 + 1e-9);
                EXPECT_NEAR(p.z(), 0.05, 0.05 + 1e-9);
            }
        }
    }
} // namespace
