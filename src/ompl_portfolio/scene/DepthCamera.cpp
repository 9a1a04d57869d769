// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_portfolio/scene/DepthCamera.h"

#include "ompl_portfolio/core/Error.h"
#include "ompl_portfolio/core/SplitMix64.h"
#include "ompl_portfolio/scene/TriangleMesh.h"

#include <fcl/geometry/bvh/BVH_model.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace ompl_portfolio
{
    namespace
    {
        constexpr double kInfinity = std::numeric_limits<double>::infinity();

        /// Entry and exit distances of a ray through the box [-half, half] (slab test), or
        /// nothing if it misses. Zero direction components are handled by the infinities of
        /// 1 / 0 (a ray parallel to a slab is inside it or misses it).
        std::optional<std::pair<double, double>>
        slabs(const Eigen::Vector3d &origin, const Eigen::Vector3d &direction, const Eigen::Vector3d &half)
        {
            double enter = -kInfinity, exit = kInfinity;
            for (int a = 0; a < 3; ++a)
            {
                if (direction[a] == 0.0)
                {
                    if (std::abs(origin[a]) > half[a])
                        return std::nullopt;
                    continue;
                }
                const double inverse = 1.0 / direction[a];
                double t0 = (-half[a] - origin[a]) * inverse, t1 = (half[a] - origin[a]) * inverse;
                if (t0 > t1)
                    std::swap(t0, t1);
                enter = std::max(enter, t0);
                exit = std::min(exit, t1);
                if (enter > exit)
                    return std::nullopt;
            }
            if (exit < 0.0)
                return std::nullopt;
            return std::make_pair(enter, exit);
        }

        /// Möller-Trumbore: distance along the ray to the triangle, or nothing.
        std::optional<double> rayTriangle(const Eigen::Vector3d &origin, const Eigen::Vector3d &direction,
                                          const Eigen::Vector3d &a, const Eigen::Vector3d &b,
                                          const Eigen::Vector3d &c)
        {
            const Eigen::Vector3d e1 = b - a, e2 = c - a;
            const Eigen::Vector3d p = direction.cross(e2);
            const double det = e1.dot(p);
            if (std::abs(det) < 1e-15)
                return std::nullopt; // parallel to the triangle's plane
            const double inverse = 1.0 / det;
            const Eigen::Vector3d s = origin - a;
            const double u = s.dot(p) * inverse;
            if (u < 0.0 || u > 1.0)
                return std::nullopt;
            const Eigen::Vector3d q = s.cross(e1);
            const double v = direction.dot(q) * inverse;
            if (v < 0.0 || u + v > 1.0)
                return std::nullopt;
            const double t = e2.dot(q) * inverse;
            if (t < 0.0)
                return std::nullopt;
            return t;
        }

        /// The first hit of a ray, given in the object's frame, with one object.
        std::optional<double> castRayLocal(const WorkspaceObject &object, const Eigen::Vector3d &origin,
                                           const Eigen::Vector3d &direction)
        {
            const Eigen::Vector3d half = 0.5 * object.extents;
            if (object.shape == ShapeKind::Box)
            {
                const auto hit = slabs(origin, direction, half);
                if (!hit)
                    return std::nullopt;
                // From inside a box the first surface is where the ray leaves it.
                return hit->first >= 0.0 ? hit->first : hit->second;
            }
            if (object.shape != ShapeKind::Mesh)
                throw Error("depth camera: object '" + object.name + "' is neither a box nor a mesh");
            const auto *mesh = dynamic_cast<const MeshBvh *>(object.geometry.get());
            if (mesh == nullptr)
                throw Error("depth camera: mesh object '" + object.name + "' has no triangle mesh geometry");
            // The extents bound the triangles; a little slack for rounding in the bounds.
            if (!slabs(origin, direction, half.array() + 1e-9))
                return std::nullopt;
            std::optional<double> nearest;
            for (int i = 0; i < mesh->num_tris; ++i)
            {
                const fcl::Triangle &t = mesh->tri_indices[i];
                const auto hit = rayTriangle(origin, direction, mesh->vertices[t[0]], mesh->vertices[t[1]],
                                             mesh->vertices[t[2]]);
                if (hit && (!nearest || *hit < *nearest))
                    nearest = hit;
            }
            return nearest;
        }

        /// The axis-aligned bounds of an object's oriented box in the workspace frame.
        Eigen::AlignedBox3d worldBounds(const WorkspaceObject &object)
        {
            Eigen::AlignedBox3d box;
            const Eigen::Isometry3d frame = object.pose.isometry();
            for (int corner = 0; corner < 8; ++corner)
            {
                const Eigen::Vector3d sign((corner & 1) ? 0.5 : -0.5, (corner & 2) ? 0.5 : -0.5,
                                           (corner & 4) ? 0.5 : -0.5);
                box.extend(frame * sign.cwiseProduct(object.extents));
            }
            return box;
        }
    } // namespace

    Eigen::Isometry3d lookAt(const Eigen::Vector3d &eye, const Eigen::Vector3d &target,
                             const Eigen::Vector3d &up)
    {
        const Eigen::Vector3d view = target - eye;
        if (!(view.norm() > 0.0))
            throw Error("lookAt: the eye is at the target");
        const Eigen::Vector3d z = view.normalized();
        const Eigen::Vector3d right = z.cross(up);
        if (!(right.norm() > 1e-9 * up.norm()))
            throw Error("lookAt: the view direction is parallel to the up direction");
        const Eigen::Vector3d x = right.normalized();
        Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
        pose.linear().col(0) = x;
        pose.linear().col(1) = z.cross(x); // image y points down
        pose.linear().col(2) = z;
        pose.translation() = eye;
        return pose;
    }

    DepthCamera::DepthCamera(DepthCameraParameters parameters) : parameters_(parameters)
    {
        const DepthCameraParameters &p = parameters_;
        if (p.width < 1 || p.height < 1)
            throw Error("depth camera: image size must be positive");
        if (!(p.horizontalFov > 0.0 && p.horizontalFov < M_PI))
            throw Error("depth camera: horizontal field of view must be in (0, pi) radians");
        if (!(p.minRange >= 0.0 && p.minRange < p.maxRange) || !std::isfinite(p.maxRange))
            throw Error("depth camera: ranges must satisfy 0 <= min < max < infinity");
        if (!(p.depthNoise >= 0.0) || !std::isfinite(p.depthNoise))
            throw Error("depth camera: depth noise must be a finite non-negative standard deviation");
    }

    double DepthCamera::verticalFov() const
    {
        const double focal = 0.5 * parameters_.width / std::tan(0.5 * parameters_.horizontalFov);
        return 2.0 * std::atan(0.5 * parameters_.height / focal);
    }

    std::optional<double> DepthCamera::castRay(const std::vector<WorkspaceObject> &objects,
                                               const Eigen::Vector3d &origin,
                                               const Eigen::Vector3d &direction)
    {
        std::optional<double> nearest;
        for (const WorkspaceObject &object : objects)
        {
            const Eigen::Isometry3d toObject = object.pose.isometry().inverse();
            const auto hit = castRayLocal(object, toObject * origin, toObject.linear() * direction);
            if (hit && (!nearest || *hit < *nearest))
                nearest = hit;
        }
        return nearest;
    }

    DepthScan DepthCamera::scan(const std::vector<WorkspaceObject> &objects, const Eigen::Isometry3d &pose,
                                std::uint64_t seed) const
    {
        const DepthCameraParameters &p = parameters_;
        const double focal = 0.5 * p.width / std::tan(0.5 * p.horizontalFov);
        SplitMix64 rng(seed);
        DepthScan scan;
        scan.origin = pose.translation();
        scan.depth.assign(static_cast<std::size_t>(p.width) * static_cast<std::size_t>(p.height),
                          std::numeric_limits<double>::quiet_NaN());
        for (int v = 0; v < p.height; ++v)
            for (int u = 0; u < p.width; ++u)
            {
                // Through the pixel's centre; z = 1, so a point is ray * depth.
                const Eigen::Vector3d ray((u + 0.5 - 0.5 * p.width) / focal,
                                          (v + 0.5 - 0.5 * p.height) / focal, 1.0);
                const Eigen::Vector3d direction = pose.linear() * ray.normalized();
                const auto hit = castRay(objects, scan.origin, direction);
                if (!hit)
                    continue;
                double depth = *hit / ray.norm();
                if (p.depthNoise > 0.0)
                    depth += p.depthNoise * rng.normal();
                if (depth < p.minRange || depth > p.maxRange)
                    continue;
                scan.depth[static_cast<std::size_t>(v) * static_cast<std::size_t>(p.width) +
                           static_cast<std::size_t>(u)] = depth;
                scan.points.push_back(pose * (ray * depth));
            }
        return scan;
    }

    std::vector<WorkspaceObject> sensedObstacles(const Scene &scene, double planarHeight)
    {
        if (scene.dimension == 2 && !(planarHeight > 0.0))
            throw Error("sensing: a planar scene needs a positive prism height");
        std::vector<WorkspaceObject> obstacles;
        for (const WorkspaceObject &object : scene.objects)
        {
            if (object.kind != ObjectKind::Obstacle)
                continue;
            WorkspaceObject solid = object;
            if (scene.dimension == 2)
            {
                solid.pose.position.z() = 0.5 * planarHeight;
                solid.extents.z() = planarHeight;
            }
            obstacles.push_back(std::move(solid));
        }
        return obstacles;
    }

    std::vector<Eigen::Isometry3d> viewpointsAround(const Eigen::AlignedBox3d &region, int count,
                                                    double elevation, const DepthCamera &camera)
    {
        if (count < 1 || count > 8)
            throw Error("sensing: the number of viewpoints must be 1 to 8");
        if (region.isEmpty())
            throw Error("sensing: nothing to look at (empty region)");
        if (!(std::abs(elevation) < 0.5 * M_PI))
            throw Error("sensing: the elevation must be in (-pi/2, pi/2)");
        const Eigen::Vector3d centre = region.center();
        const double radius = std::max(0.5 * region.diagonal().norm(), 1e-3);
        const double fov = std::min(camera.parameters().horizontalFov, camera.verticalFov());
        // The bounding sphere fits the narrower field of view, with 5 % to spare.
        const double distance = 1.05 * radius / std::sin(0.5 * fov);
        std::vector<Eigen::Isometry3d> poses;
        for (int i = 0; i < count; ++i)
        {
            const double azimuth = -0.5 * M_PI + 2.0 * M_PI * i / count;
            const Eigen::Vector3d direction(std::cos(elevation) * std::cos(azimuth),
                                            std::cos(elevation) * std::sin(azimuth), std::sin(elevation));
            poses.push_back(lookAt(centre + distance * direction, centre));
        }
        return poses;
    }

    std::vector<DepthScan> senseScene(const Scene &scene, const SensingParameters &parameters)
    {
        const std::vector<WorkspaceObject> obstacles = sensedObstacles(scene, parameters.planarHeight);
        // The cameras frame what they are to see, the obstacles; the scene's bounds only when
        // there is none. An arm scene's bounds are the robot's planning volume (a Fetch's is
        // 3 x 2.4 x 2.2 m, mostly empty): framing it put the cameras 6 m away, where one pixel
        // spans 2 cm and one view samples a table top every 3.6 cm, so a 2 cm octree held it as
        // unconnected strips (docs/results/sensing.md, "One viewpoint").
        Eigen::AlignedBox3d region;
        for (const WorkspaceObject &object : obstacles)
            region.extend(worldBounds(object));
        if (region.isEmpty())
        {
            region = scene.bounds;
            if (scene.dimension == 2 && !region.isEmpty())
                region.max().z() = std::max(region.max().z(), parameters.planarHeight);
        }
        DepthCameraParameters cameraParameters = parameters.camera;
        const DepthCamera probe(cameraParameters);
        const std::vector<Eigen::Isometry3d> poses =
            viewpointsAround(region, parameters.viewpoints, parameters.elevation, probe);
        // Far enough to see the far side of the region from every viewpoint.
        const double reach =
            (poses.front().translation() - region.center()).norm() + region.diagonal().norm();
        cameraParameters.maxRange = std::max(cameraParameters.maxRange, reach);
        const DepthCamera camera(cameraParameters);
        std::vector<DepthScan> scans;
        for (std::size_t i = 0; i < poses.size(); ++i)
            scans.push_back(camera.scan(obstacles, poses[i], parameters.seed + i));
        return scans;
    }
} // namespace ompl_portfolio
