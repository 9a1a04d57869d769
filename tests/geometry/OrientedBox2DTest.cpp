// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_portfolio/geometry/OrientedBox2D.h"

#include <fcl/geometry/shape/box.h>
#include <fcl/narrowphase/collision.h>

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <sstream>

namespace
{
    using ompl_portfolio::OrientedBox2D;

    OrientedBox2D box(double x, double y, double angle, double halfWidth, double halfHeight)
    {
        return OrientedBox2D(Eigen::Vector2d(x, y), angle, Eigen::Vector2d(halfWidth, halfHeight));
    }

    /// Intersection must not depend on which box asks.
    void expectIntersects(const OrientedBox2D &a, const OrientedBox2D &b, bool expected)
    {
        EXPECT_EQ(a.intersects(b), expected);
        EXPECT_EQ(b.intersects(a), expected);
    }

    TEST(OrientedBox2D, StoresItsPoseAndAxis)
    {
        const OrientedBox2D b = box(0.3, 0.4, M_PI / 2, 0.05, 0.015);
        EXPECT_EQ(b.center(), Eigen::Vector2d(0.3, 0.4));
        EXPECT_EQ(b.halfExtents(), Eigen::Vector2d(0.05, 0.015));
        EXPECT_DOUBLE_EQ(b.angle(), M_PI / 2);
        EXPECT_NEAR(b.axis().x(), 0.0, 1e-15);
        EXPECT_NEAR(b.axis().y(), 1.0, 1e-15);
    }

    TEST(OrientedBox2D, ContainsPointsInsideAndOnTheEdgeOnly)
    {
        // Half sizes 0.2 x 0.1, turned by 90 degrees: covers x in [0.9, 1.1], y in [1.8, 2.2].
        const OrientedBox2D b = box(1.0, 2.0, M_PI / 2, 0.2, 0.1);
        EXPECT_TRUE(b.contains(Eigen::Vector2d(1.0, 2.0)));
        EXPECT_TRUE(b.contains(Eigen::Vector2d(1.05, 2.15)));
        EXPECT_TRUE(b.contains(Eigen::Vector2d(1.0, 2.2 - 1e-12)));
        EXPECT_FALSE(b.contains(Eigen::Vector2d(1.15, 2.0))); // inside only if not turned
        EXPECT_FALSE(b.contains(Eigen::Vector2d(1.0, 2.25)));
    }

    TEST(OrientedBox2D, SeparateAxisAlignedBoxesDoNotIntersect)
    {
        expectIntersects(box(0, 0, 0, 0.5, 0.5), box(1.5, 0, 0, 0.5, 0.5), false);
        expectIntersects(box(0, 0, 0, 0.5, 0.5), box(0, -1.2, 0, 0.5, 0.5), false);
    }

    TEST(OrientedBox2D, OverlappingBoxesIntersect)
    {
        expectIntersects(box(0, 0, 0, 0.5, 0.5), box(0.9, 0.3, 0, 0.5, 0.5), true);
        expectIntersects(box(0, 0, 0.3, 0.5, 0.1), box(0.2, 0.1, -1.1, 0.2, 0.4), true);
    }

    TEST(OrientedBox2D, BoxContainedInAnotherIntersects)
    {
        expectIntersects(box(0, 0, 0, 1.0, 1.0), box(0.1, -0.2, 0.7, 0.1, 0.05), true);
    }

    TEST(OrientedBox2D, TouchingBoxesIntersect)
    {
        // Values exact in binary: the faces meet at x = 0.5 and the corners at (0.5, 0.5).
        expectIntersects(box(0, 0, 0, 0.5, 0.5), box(1.0, 0, 0, 0.5, 0.5), true);
        expectIntersects(box(0, 0, 0, 0.5, 0.5), box(1.0, 1.0, 0, 0.5, 0.5), true);
        expectIntersects(box(0, 0, 0, 0.5, 0.25), box(0, 0.5, 0, 0.25, 0.25), true);
    }

    TEST(OrientedBox2D, BoxesJustApartDoNotIntersect)
    {
        expectIntersects(box(0, 0, 0, 0.5, 0.5), box(1.0 + 1e-12, 0, 0, 0.5, 0.5), false);
    }

    TEST(OrientedBox2D, CornerOfRotatedBoxPokingIntoFaceIntersects)
    {
        // A unit square turned by 45 degrees reaches sqrt(2)/2 ~ 0.7071 along x.
        const OrientedBox2D diamond = box(0, 0, M_PI / 4, 0.5, 0.5);
        expectIntersects(diamond, box(0.9, 0, 0, 0.2, 0.5), true);   // face at x = 0.70
        expectIntersects(diamond, box(0.92, 0, 0, 0.2, 0.5), false); // face at x = 0.72
    }

    TEST(OrientedBox2D, OnlyTheRotatedBoxAxisSeparates)
    {
        // The bounding boxes overlap, but the square's corner (0.4, 0.4) lies outside the
        // diamond |x| + |y| <= 0.7071: only the diamond's own axes see the gap.
        const OrientedBox2D diamond = box(0, 0, M_PI / 4, 0.5, 0.5);
        expectIntersects(diamond, box(0.6, 0.6, 0, 0.2, 0.2), false);
        // Moved closer, the corner (0.33, 0.33) is inside.
        expectIntersects(diamond, box(0.53, 0.53, 0, 0.2, 0.2), true);
    }

    TEST(OrientedBox2D, TwoRotatedBoxesCornerToCorner)
    {
        // Two diamonds side by side along x: corners at +-0.7071 from each centre.
        const OrientedBox2D left = box(0, 0, M_PI / 4, 0.5, 0.5);
        expectIntersects(left, box(1.40, 0, -M_PI / 4, 0.5, 0.5), true);
        expectIntersects(left, box(1.43, 0, -M_PI / 4, 0.5, 0.5), false);
    }

    TEST(OrientedBox2D, ThinRotatedBarCrossingABoxDiagonally)
    {
        // A long thin bar along the diagonal y = x passes through the unit square's centre...
        expectIntersects(box(0, 0, 0, 0.5, 0.5), box(0, 0, M_PI / 4, 2.0, 0.01), true);
        // ...and a parallel bar shifted by 0.75 along the normal (-1, 1)/sqrt(2) misses the
        // corner (-0.5, 0.5), which lies only 0.7071 from the diagonal.
        const double shift = 0.75 / std::sqrt(2.0);
        expectIntersects(box(0, 0, 0, 0.5, 0.5), box(-shift, shift, M_PI / 4, 2.0, 0.01), false);
    }

    // ---- cross-check against FCL ---------------------------------------------------------

    struct RandomPair
    {
        double blockX, blockY, blockAngle;
        double otherX, otherY, otherAngle, otherWidth, otherHeight;
    };

    constexpr double kBlockWidth = 0.10;
    constexpr double kBlockHeight = 0.03;

    /// The planar box as FCL sees it: a box of height 1 at z = 0, turned about z.
    bool fclCollide(double x1, double y1, double angle1, double w1, double h1, double x2, double y2,
                    double angle2, double w2, double h2)
    {
        const fcl::Boxd first(w1, h1, 1.0), second(w2, h2, 1.0);
        fcl::Transform3d pose1 = fcl::Transform3d::Identity(), pose2 = fcl::Transform3d::Identity();
        pose1.linear() = Eigen::AngleAxisd(angle1, Eigen::Vector3d::UnitZ()).toRotationMatrix();
        pose1.translation() = Eigen::Vector3d(x1, y1, 0.0);
        pose2.linear() = Eigen::AngleAxisd(angle2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
        pose2.translation() = Eigen::Vector3d(x2, y2, 0.0);
        fcl::CollisionRequestd request;
        fcl::CollisionResultd result;
        fcl::collide(&first, pose1, &second, pose2, request, result);
        return result.isCollision();
    }

    std::string describe(const RandomPair &p, bool ours, bool theirs)
    {
        std::ostringstream text;
        text.precision(17);
        text << "block centre (" << p.blockX << ", " << p.blockY << ") angle " << p.blockAngle << " size "
             << kBlockWidth << " x " << kBlockHeight << "; other centre (" << p.otherX << ", " << p.otherY
             << ") angle " << p.otherAngle << " size " << p.otherWidth << " x " << p.otherHeight
             << "; OrientedBox2D says " << ours << ", FCL says " << theirs;
        return text.str();
    }

    TEST(OrientedBox2D, AgreesWithFclOnRandomPairs)
    {
        constexpr int kPairs = 100000;
        std::mt19937_64 rng(20240611);
        std::uniform_real_distribution<double> position(0.0, 0.9), angle(-M_PI, M_PI), size(0.01, 0.6);
        std::bernoulli_distribution axisAligned(0.5);

        int disagreements = 0, collisions = 0;
        std::string firstDisagreement;
        for (int i = 0; i < kPairs; ++i)
        {
            RandomPair p;
            p.blockX = position(rng);
            p.blockY = position(rng);
            p.blockAngle = angle(rng);
            p.otherX = position(rng);
            p.otherY = position(rng);
            p.otherAngle = axisAligned(rng) ? 0.0 : angle(rng);
            p.otherWidth = size(rng);
            p.otherHeight = size(rng);

            const OrientedBox2D block =
                box(p.blockX, p.blockY, p.blockAngle, 0.5 * kBlockWidth, 0.5 * kBlockHeight);
            const OrientedBox2D other =
                box(p.otherX, p.otherY, p.otherAngle, 0.5 * p.otherWidth, 0.5 * p.otherHeight);
            const bool ours = block.intersects(other);
            const bool theirs = fclCollide(p.blockX, p.blockY, p.blockAngle, kBlockWidth, kBlockHeight,
                                           p.otherX, p.otherY, p.otherAngle, p.otherWidth, p.otherHeight);
            collisions += theirs ? 1 : 0;
            if (ours != theirs && disagreements++ == 0)
                firstDisagreement = describe(p, ours, theirs);
        }
        EXPECT_EQ(disagreements, 0) << "first disagreement: " << firstDisagreement;
        // Both outcomes must be common, or the comparison proves little.
        EXPECT_GT(collisions, kPairs / 10);
        EXPECT_LT(collisions, kPairs - kPairs / 10);
    }
} // namespace
