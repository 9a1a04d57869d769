// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_portfolio/robot/RobotCollisionChecker.h"

#include "ompl_portfolio/core/Error.h"

#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>

#include <ccd/ccd.h>

#include <algorithm>
#include <cmath>
#include <set>

namespace ompl_portfolio::robot
{
    namespace
    {
        /// Per-thread scratch, grown to the largest checker a thread has used.
        struct Scratch
        {
            std::vector<Eigen::Isometry3d> linkPoses;
            std::vector<Eigen::Isometry3d> shapePoses;
            std::vector<Eigen::AlignedBox3d> shapeBoxes;
        };

        Scratch &scratch(std::size_t links, std::size_t shapes)
        {
            thread_local Scratch s;
            if (s.linkPoses.size() < links)
                s.linkPoses.resize(links);
            if (s.shapePoses.size() < shapes)
            {
                s.shapePoses.resize(shapes);
                s.shapeBoxes.resize(shapes);
            }
            return s;
        }

        Eigen::AlignedBox3d worldBox(const Eigen::Isometry3d &pose, const Eigen::Vector3d &half)
        {
            const Eigen::Vector3d extent = pose.linear().cwiseAbs() * half;
            return Eigen::AlignedBox3d(pose.translation() - extent, pose.translation() + extent);
        }

        /// A posed primitive as libccd's GJK sees it: a support function over kind, pose and size.
        struct PosedShape
        {
            CollisionShape::Kind kind;
            const Eigen::Isometry3d *pose;
            const Eigen::Vector3d *half; ///< halfExtents(); for a sphere x is the radius
        };

        /// The point of the shape farthest along `dir` (world frame), as FCL's own libccd
        /// support functions compute it.
        void support(const void *object, const ccd_vec3_t *dir, ccd_vec3_t *out)
        {
            const auto &shape = *static_cast<const PosedShape *>(object);
            const Eigen::Vector3d d(dir->v[0], dir->v[1], dir->v[2]);
            const Eigen::Isometry3d &pose = *shape.pose;
            const Eigen::Vector3d &half = *shape.half;
            Eigen::Vector3d p = pose.translation();
            switch (shape.kind)
            {
            case CollisionShape::Kind::Sphere:
            {
                const double n = d.norm();
                if (n > 0.0)
                    p += (half.x() / n) * d;
                break;
            }
            case CollisionShape::Kind::Box:
            {
                const Eigen::Vector3d local = pose.linear().transpose() * d;
                const Eigen::Vector3d corner((local.x() >= 0 ? 1 : -1) * half.x(),
                                             (local.y() >= 0 ? 1 : -1) * half.y(),
                                             (local.z() >= 0 ? 1 : -1) * half.z());
                p = pose * corner;
                break;
            }
            case CollisionShape::Kind::Cylinder:
            {
                const Eigen::Vector3d local = pose.linear().transpose() * d;
                const double radial = std::hypot(local.x(), local.y());
                Eigen::Vector3d point(0.0, 0.0, (local.z() >= 0 ? 1 : -1) * half.z());
                if (radial > 0.0)
                {
                    point.x() = half.x() * local.x() / radial;
                    point.y() = half.x() * local.y() / radial;
                }
                p = pose * point;
                break;
            }
            }
            out->v[0] = p.x();
            out->v[1] = p.y();
            out->v[2] = p.z();
        }

        const ccd_t &gjkSettings()
        {
            static const ccd_t settings = []
            {
                ccd_t c;
                CCD_INIT(&c);
                c.support1 = support;
                c.support2 = support;
                c.max_iterations = 500; // FCL's default for its libccd solver
                return c;
            }();
            return settings;
        }
    } // namespace

    std::shared_ptr<fcl::CollisionGeometryd> RobotCollisionChecker::makeGeometry(const CollisionShape &shape)
    {
        switch (shape.kind)
        {
        case CollisionShape::Kind::Box:
            return std::make_shared<fcl::Boxd>(shape.size.x(), shape.size.y(), shape.size.z());
        case CollisionShape::Kind::Cylinder:
            return std::make_shared<fcl::Cylinderd>(shape.size.x(), shape.size.y());
        case CollisionShape::Kind::Sphere:
            return std::make_shared<fcl::Sphered>(shape.size.x());
        }
        throw Error("RobotCollisionChecker: unknown shape kind");
    }

    Eigen::Vector3d RobotCollisionChecker::halfExtents(const CollisionShape &shape)
    {
        switch (shape.kind)
        {
        case CollisionShape::Kind::Box:
            return 0.5 * shape.size;
        case CollisionShape::Kind::Cylinder:
            return Eigen::Vector3d(shape.size.x(), shape.size.x(), 0.5 * shape.size.y());
        case CollisionShape::Kind::Sphere:
            return Eigen::Vector3d::Constant(shape.size.x());
        }
        return Eigen::Vector3d::Zero();
    }

    RobotCollisionChecker::RobotCollisionChecker(
        RobotModel model, const std::vector<std::pair<std::string, std::string>> &disabledPairs,
        const std::vector<CollisionShape> &obstacles, const std::vector<int> &movingJoints)
        : model_(std::move(model))
    {
        const auto &links = model_.links();
        const auto &joints = model_.joints();
        for (std::size_t l = 0; l < links.size(); ++l)
            for (const auto &s : links[l].shapes)
                shapes_.push_back({static_cast<int>(l), s.kind, s.origin, halfExtents(s)});
        for (const auto &o : obstacles)
            obstacles_.push_back({o.kind, o.origin, halfExtents(o), worldBox(o.origin, halfExtents(o))});

        std::vector<bool> moving(joints.size(), movingJoints.empty());
        for (int j : movingJoints)
        {
            if (j < 0 || j >= static_cast<int>(joints.size()))
                throw Error(model_.source() + ": RobotCollisionChecker: joint index " + std::to_string(j) +
                            " out of range");
            moving[j] = true;
        }
        // The nearest ancestor link with geometry (adjacency) and the rigid body (the nearest
        // moving joint above, -1 for the root body) of every link.
        std::vector<int> geometricParent(links.size(), -1), body(links.size(), -1);
        for (std::size_t l = 1; l < links.size(); ++l)
        {
            const Joint &joint = joints[links[l].parentJoint];
            const int parent = joint.parentLink;
            geometricParent[l] = links[parent].shapes.empty() ? geometricParent[parent] : parent;
            body[l] = (joint.movable() && moving[links[l].parentJoint]) ? links[l].parentJoint : body[parent];
        }
        std::set<std::pair<int, int>> skipped;
        for (const auto &[a, b] : disabledPairs)
        {
            const int i = model_.linkIndex(a), k = model_.linkIndex(b);
            skipped.insert({std::min(i, k), std::max(i, k)});
        }
        for (std::size_t s = 0; s < shapes_.size(); ++s)
            for (std::size_t t = s + 1; t < shapes_.size(); ++t)
            {
                const int a = std::min(shapes_[s].link, shapes_[t].link),
                          b = std::max(shapes_[s].link, shapes_[t].link);
                if (a == b || geometricParent[b] == a || geometricParent[a] == b || body[a] == body[b] ||
                    skipped.count({a, b}))
                    continue;
                selfShapePairs_.emplace_back(static_cast<int>(s), static_cast<int>(t));
            }
    }

    std::vector<std::pair<int, int>> RobotCollisionChecker::selfCheckedLinkPairs() const
    {
        std::set<std::pair<int, int>> pairs;
        for (const auto &[s, t] : selfShapePairs_)
            pairs.insert(
                {std::min(shapes_[s].link, shapes_[t].link), std::max(shapes_[s].link, shapes_[t].link)});
        return {pairs.begin(), pairs.end()};
    }

    bool RobotCollisionChecker::inCollision(const std::vector<double> &jointValues) const
    {
        if (jointValues.size() != model_.joints().size())
            throw Error(model_.source() + ": inCollision: " + std::to_string(jointValues.size()) +
                        " joint values, expected " + std::to_string(model_.joints().size()));
        return inCollision(jointValues.data());
    }

    bool RobotCollisionChecker::inCollision(const double *jointValues) const
    {
        Scratch &s = scratch(model_.links().size(), shapes_.size());
        model_.forwardKinematics(jointValues, s.linkPoses.data());
        for (std::size_t i = 0; i < shapes_.size(); ++i)
        {
            s.shapePoses[i] = s.linkPoses[shapes_[i].link] * shapes_[i].origin;
            s.shapeBoxes[i] = worldBox(s.shapePoses[i], shapes_[i].half);
        }
        // Narrow phase: GJK of libccd (the solver behind FCL's default narrow phase) on our own
        // support functions. fcl::collide would allocate two GJK objects per primitive pair
        // (GJKInitializer::createGJKObject) and a contact vector per box-box hit; this does not.
        const ccd_t &gjk = gjkSettings();
        const auto narrow = [&gjk](const PosedShape &a, const PosedShape &b)
        { return ccdGJKIntersect(&a, &b, &gjk) != 0; };
        // Scene first: in cluttered problems most invalid states touch the scene.
        for (std::size_t i = 0; i < shapes_.size(); ++i)
        {
            const PosedShape link{shapes_[i].kind, &s.shapePoses[i], &shapes_[i].half};
            for (const auto &o : obstacles_)
                if (s.shapeBoxes[i].intersects(o.box) && narrow(link, {o.kind, &o.pose, &o.half}))
                    return true;
        }
        for (const auto &[a, b] : selfShapePairs_)
            if (s.shapeBoxes[a].intersects(s.shapeBoxes[b]) &&
                narrow({shapes_[a].kind, &s.shapePoses[a], &shapes_[a].half},
                       {shapes_[b].kind, &s.shapePoses[b], &shapes_[b].half}))
                return true;
        return false;
    }
} // namespace ompl_portfolio::robot
