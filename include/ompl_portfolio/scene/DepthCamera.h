// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include "ompl_portfolio/scene/Scene.h"

#include <Eigen/Geometry>

#include <cstdint>
#include <optional>
#include <vector>

namespace ompl_portfolio
{
    /// A simulated pinhole depth camera. Its frame is the optical frame: z along the optical
    /// axis, x to the right of the image, y down. Depth is the distance along z (as real depth
    /// cameras report it), not along the ray.
    struct DepthCameraParameters
    {
        int width{320};
        int height{240};
        double horizontalFov{1.0471975511965976}; ///< radians (60 degrees); square pixels
        double minRange{0.05};                    ///< depths below this are no reading
        double maxRange{5.0};                     ///< depths beyond this are no reading
        double depthNoise{0.002};                 ///< standard deviation of the Gaussian depth noise (m)
    };

    /// One depth image turned into points, in the workspace frame.
    struct DepthScan
    {
        Eigen::Vector3d origin{Eigen::Vector3d::Zero()}; ///< the camera centre (sensor origin)
        std::vector<Eigen::Vector3d> points;             ///< one per pixel with a reading
        /// Row-major depth image (height x width); NaN where a pixel has no reading.
        std::vector<double> depth;
    };

    /// The camera's pose (optical frame -> workspace frame) looking from `eye` at `target`,
    /// image up as close to `up` as possible. Throws Error if eye == target or the view is
    /// parallel to `up`.
    Eigen::Isometry3d lookAt(const Eigen::Vector3d &eye, const Eigen::Vector3d &target,
                             const Eigen::Vector3d &up = Eigen::Vector3d::UnitZ());

    /// Ray casts depth images against workspace objects: boxes (ShapeKind::Box) exactly by the
    /// slab test, meshes (ShapeKind::Mesh, an FCL BVH over triangles) exactly by ray/triangle
    /// tests behind a bounding-box test. Other shapes are an Error (they cannot be sensed).
    class DepthCamera
    {
    public:
        /// Throws Error for a non-positive size, a field of view outside (0, pi), a range that
        /// is not 0 <= min < max or a negative noise.
        explicit DepthCamera(DepthCameraParameters parameters = {});

        const DepthCameraParameters &parameters() const { return parameters_; }
        /// Vertical field of view implied by the horizontal one and the aspect ratio.
        double verticalFov() const;

        /// Distance along the unit ray `direction` from `origin` to the first surface of any
        /// object, or nothing if the ray hits none.
        static std::optional<double> castRay(const std::vector<WorkspaceObject> &objects,
                                             const Eigen::Vector3d &origin, const Eigen::Vector3d &direction);

        /// One image from `pose` (see lookAt). Noise comes from SplitMix64(seed), one draw per
        /// pixel with a hit in row-major order, so a scan is the same bytes for a seed.
        DepthScan scan(const std::vector<WorkspaceObject> &objects, const Eigen::Isometry3d &pose,
                       std::uint64_t seed) const;

    private:
        DepthCameraParameters parameters_;
    };

    /// How a scene is looked at: the camera, how many viewpoints, and the noise seed.
    struct SensingParameters
    {
        DepthCameraParameters camera;
        int viewpoints{3};     ///< 1 to 8, spread evenly on a circle around the scene
        double elevation{0.6}; ///< radians above the horizontal plane of the scene's centre
        std::uint64_t seed{1}; ///< viewpoint i uses seed + i
        /// Planar scenes (dimension 2) have no height: their boxes are sensed as prisms of this
        /// height standing on z = 0.
        double planarHeight{0.1};
    };

    /// The solid obstacles of a scene as the camera sees them (ObjectKind::Obstacle only: the
    /// moving body and robot links are not part of the sensed world); planar boxes become prisms
    /// of `planarHeight` on z = 0.
    std::vector<WorkspaceObject> sensedObstacles(const Scene &scene, double planarHeight);

    /// Camera poses around `region`: on a circle about its centre at `elevation`, far enough for
    /// the whole region to be in view (its bounding sphere inside the vertical field of view),
    /// azimuths 2 pi i / count starting at -y. Throws Error for a count outside 1..8 or an
    /// empty region.
    std::vector<Eigen::Isometry3d> viewpointsAround(const Eigen::AlignedBox3d &region, int count,
                                                    double elevation, const DepthCamera &camera);

    /// The scene's obstacles scanned from every viewpoint (sensedObstacles + viewpointsAround
    /// around the obstacles' bounds; the scene's bounds if it has no obstacle). The camera's
    /// maximum range is raised to cover the region from that distance if it is too short.
    std::vector<DepthScan> senseScene(const Scene &scene, const SensingParameters &parameters);
} // namespace ompl_portfolio
