// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <Eigen/Core>

namespace ompl_portfolio
{
    /// A rectangle in the plane: centre, rotation about z and half side lengths. The rotation's
    /// cosine and sine are computed once at construction, so many tests against one box are cheap.
    class OrientedBox2D
    {
    public:
        OrientedBox2D(const Eigen::Vector2d &center, double angle, const Eigen::Vector2d &halfExtents);

        const Eigen::Vector2d &center() const { return center_; }
        const Eigen::Vector2d &halfExtents() const { return half_; }
        double angle() const { return angle_; }
        /// Unit vector of the box's local x axis (the local y axis is its left normal).
        const Eigen::Vector2d &axis() const { return axis_; }

        /// Exact overlap test by the separating axis theorem (4 candidate axes). Boxes are closed
        /// sets: boxes that only touch intersect.
        bool intersects(const OrientedBox2D &other) const;
        /// True if the point lies inside the box or on its boundary.
        bool contains(const Eigen::Vector2d &point) const;

    private:
        /// Half the length of this box's projection onto a unit direction.
        double projectedRadius(const Eigen::Vector2d &direction) const;

        Eigen::Vector2d center_;
        double angle_;
        Eigen::Vector2d half_;
        Eigen::Vector2d axis_;
    };
} // namespace ompl_portfolio
