// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_portfolio/problems/Nav2dMirror.h"

#include "ompl_portfolio/core/Error.h"

#include <cmath>
#include <string_view>

namespace ompl_portfolio
{
    namespace
    {
        /// Images as bit sets (bit 0: about x, bit 1: about y), so composing two is an exclusive or.
        unsigned bitsOf(Mirror mirror)
        {
            switch (mirror)
            {
            case Mirror::X:
                return 1u;
            case Mirror::Y:
                return 2u;
            case Mirror::XY:
                break;
            }
            return 3u;
        }

        constexpr std::string_view kSuffixes[] = {"", "~mirror-x", "~mirror-y", "~mirror-xy"};

        /// `theta` in (-pi, pi].
        double wrapped(double theta)
        {
            const double twoPi = 2.0 * M_PI;
            double t = std::remainder(theta, twoPi); // in [-pi, pi]
            if (t <= -M_PI)
                t += twoPi;
            return t;
        }
    } // namespace

    const char *toString(Mirror mirror)
    {
        switch (mirror)
        {
        case Mirror::X:
            return "x";
        case Mirror::Y:
            return "y";
        case Mirror::XY:
            break;
        }
        return "xy";
    }

    double mirroredHeading(double theta, Mirror mirror)
    {
        switch (mirror)
        {
        case Mirror::X:
            return wrapped(M_PI - theta);
        case Mirror::Y:
            return wrapped(-theta);
        case Mirror::XY:
            break;
        }
        return wrapped(theta + M_PI);
    }

    PlanarPose mirroredPose(const Nav2dProblem &problem, const PlanarPose &pose, Mirror mirror)
    {
        const unsigned bits = bitsOf(mirror);
        PlanarPose image = pose;
        if (bits & 1u)
            image.x = (problem.xMin + problem.xMax) - pose.x;
        if (bits & 2u)
            image.y = (problem.yMin + problem.yMax) - pose.y;
        image.theta = mirroredHeading(pose.theta, mirror);
        return image;
    }

    Nav2dProblem mirrored(const Nav2dProblem &problem, Mirror mirror)
    {
        Nav2dProblem image = problem;
        image.start = mirroredPose(problem, problem.start, mirror);
        image.goal = mirroredPose(problem, problem.goal, mirror);
        for (PlanarBox &box : image.obstacles)
            box.pose = mirroredPose(problem, box.pose, mirror);

        std::string_view base = problem.id;
        unsigned bits = bitsOf(mirror);
        for (unsigned b = 3; b >= 1; --b)
        {
            const std::string_view suffix = kSuffixes[b];
            if (base.size() > suffix.size() && base.substr(base.size() - suffix.size()) == suffix)
            {
                base.remove_suffix(suffix.size());
                bits ^= b;
                break;
            }
        }
        image.id = std::string(base) + std::string(kSuffixes[bits]);
        return image;
    }

    Scene mirroredScene(const Scene &scene, Mirror mirror)
    {
        if (scene.dimension != 2 || scene.robot)
            throw Error("only a planar scene has mirror images about its centre (this one is " +
                        std::string(scene.robot ? "an arm's" : "3D") + ")");
        Nav2dProblem frame; // only its bounds are read
        frame.xMin = scene.bounds.min().x();
        frame.xMax = scene.bounds.max().x();
        frame.yMin = scene.bounds.min().y();
        frame.yMax = scene.bounds.max().y();
        Scene image = scene;
        for (WorkspaceObject &object : image.objects)
        {
            const PlanarPose pose{object.pose.position.x(), object.pose.position.y(), object.pose.yaw()};
            const PlanarPose mirroredPlanar = mirroredPose(frame, pose, mirror);
            object.pose = Pose::planar(mirroredPlanar.x, mirroredPlanar.y, mirroredPlanar.theta);
        }
        return image;
    }
} // namespace ompl_portfolio
