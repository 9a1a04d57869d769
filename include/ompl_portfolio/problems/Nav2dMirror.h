// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include "ompl_portfolio/problems/Nav2dProblem.h"
#include "ompl_portfolio/scene/Scene.h"

#include <array>
#include <string>

namespace ompl_portfolio
{
    /// A mirror image of the workspace: about the vertical line through its centre
    /// (x = (xMin + xMax) / 2), the horizontal one (y = (yMin + yMax) / 2), or both (a half turn).
    /// The SE(2) space, the block and the planners' uniform sampling look the same in every image,
    /// so a problem's runtime distribution is the same in all four.
    enum class Mirror
    {
        X,
        Y,
        XY
    };

    /// "x", "y" or "xy".
    const char *toString(Mirror mirror);

    /// The three mirror images, in the order X, Y, XY.
    inline constexpr std::array<Mirror, 3> kMirrors{Mirror::X, Mirror::Y, Mirror::XY};

    /// Heading `theta` seen in the mirror: pi - theta about x, -theta about y, theta + pi for both;
    /// wrapped to (-pi, pi].
    double mirroredHeading(double theta, Mirror mirror);

    /// `pose` of a problem with these bounds, seen in the mirror.
    PlanarPose mirroredPose(const Nav2dProblem &problem, const PlanarPose &pose, Mirror mirror);

    /// The problem seen in the mirror: start, goal and every obstacle's pose mirrored (sizes, bounds,
    /// block and generator unchanged). The id records the image: "ID~mirror-x", "~mirror-y" or
    /// "~mirror-xy" appended, or the suffix of an image already mirrored composed with this one
    /// (so mirroring twice about the same axes gives back the original id).
    Nav2dProblem mirrored(const Nav2dProblem &problem, Mirror mirror);

    /// A planar scene (Scene::dimension 2, no robot) seen in the same mirror about the centre of its
    /// bounds: every object's position and heading mirrored as mirroredPose() does, bounds, sizes,
    /// kinds and names unchanged. The scene of a mirrored problem, up to the rounding of the heading
    /// through the scene's quaternion. Throws Error for a 3D scene or an arm's.
    Scene mirroredScene(const Scene &scene, Mirror mirror);
} // namespace ompl_portfolio
