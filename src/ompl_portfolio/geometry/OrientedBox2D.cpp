// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_portfolio/geometry/OrientedBox2D.h"

#include <cmath>

namespace ompl_portfolio
{
    OrientedBox2D::OrientedBox2D(const Eigen::Vector2d &center, double angle,
                                 const Eigen::Vector2d &halfExtents)
        : center_(center), angle_(angle), half_(halfExtents), axis_(std::cos(angle), std::sin(angle))
    {
    }

    double OrientedBox2D::projectedRadius(const Eigen::Vector2d &direction) const
    {
        const Eigen::Vector2d normal(-axis_.y(), axis_.x());
        return half_.x() * std::abs(axis_.dot(direction)) + half_.y() * std::abs(normal.dot(direction));
    }

    bool OrientedBox2D::intersects(const OrientedBox2D &other) const
    {
        const Eigen::Vector2d d = other.center_ - center_;
        const Eigen::Vector2d candidates[4] = {axis_, Eigen::Vector2d(-axis_.y(), axis_.x()), other.axis_,
                                               Eigen::Vector2d(-other.axis_.y(), other.axis_.x())};
        for (const Eigen::Vector2d &n : candidates)
            if (std::abs(d.dot(n)) > projectedRadius(n) + other.projectedRadius(n))
                return false;
        return true;
    }

    bool OrientedBox2D::contains(const Eigen::Vector2d &point) const
    {
        const Eigen::Vector2d d = point - center_;
        const Eigen::Vector2d normal(-axis_.y(), axis_.x());
        return std::abs(d.dot(axis_)) <= half_.x() && std::abs(d.dot(normal)) <= half_.y();
    }
} // namespace ompl_portfolio
