// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_portfolio/problems/ArmGenerator.h"

#include "ompl_portfolio/core/Error.h"
#include "ompl_portfolio/core/SplitMix64.h"
#include "ompl_portfolio/core/Strings.h"
#include "ompl_portfolio/robot/InverseKinematics.h"
#include "ompl_portfolio/robot/RobotCollisionChecker.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>

namespace ompl_portfolio
{
    namespace
    {
        using robot::CollisionShape;

        /// What differs between the robots: files, group, the tip link and the direction it
        /// approaches along (tip frame), and where the scenes (written for a Fetch standing at the
        /// origin) are moved so the same objects are in the robot's reach.
        struct RobotSpec
        {
            std::string name, urdf, srdf, group, tipLink;
            Eigen::Vector3d approachAxis;
            double tipOffset;            ///< the target is this far ahead of the tip link's origin
            Eigen::Vector3d sceneOffset; ///< added to every scene position
            std::string baseJoint;       ///< a joint outside the group drawn per problem ("" none)
            double baseLow{0.0}, baseHigh{0.0};
        };

        const RobotSpec &robotSpec(const std::string &name)
        {
            // Fetch: shoulder at about (0.15, 0, 0.73 + torso), reach 0.98 m. Panda: shoulder at
            // (0, 0, 0.333), reach 0.85 m: the scenes move 0.3 m closer and 0.5 m lower (the Panda
            // stands on a pedestal of that height).
            static const std::vector<RobotSpec> specs{
                {"fetch", "fetch/fetch_arm.urdf", "fetch/fetch_arm.srdf", "arm", "gripper_link",
                 Eigen::Vector3d::UnitX(), 0.0, Eigen::Vector3d::Zero(), "torso_lift_joint", 0.0, 0.38},
                {"panda", "panda/panda_arm.urdf", "panda/panda_arm.srdf", "arm", "panda_link8",
                 Eigen::Vector3d::UnitZ(), 0.1, Eigen::Vector3d(-0.3, 0.0, -0.5), "", 0.0, 0.0}};
            for (const RobotSpec &spec : specs)
                if (spec.name == name)
                    return spec;
            throw Error("unknown arm robot '" + name + "' (known: " + joined(armGeneratorRobots()) + ")");
        }

        /// A region of end-effector positions relative to an object, and the approach direction.
        struct TargetRegion
        {
            std::string object;
            Eigen::AlignedBox3d positions;
            Eigen::Vector3d approach;
        };

        /// A scene before its pose variation: in the frame of a Fetch at the origin.
        struct SceneDraft
        {
            std::vector<ArmObstacle> obstacles;
            std::vector<TargetRegion> targets;
            double yawRange{0.5};
            double shiftXLow{-0.1}, shiftXHigh{0.1};
        };

        Eigen::Isometry3d placed(const Eigen::Vector3d &centre, double yaw = 0.0, double pitch = 0.0)
        {
            Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
            pose.translate(centre);
            pose.rotate(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
            pose.rotate(Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()));
            return pose;
        }

        Pose poseOf(const Eigen::Isometry3d &isometry)
        {
            Pose pose;
            pose.position = isometry.translation();
            pose.orientation = Eigen::Quaterniond(isometry.linear()).normalized();
            return pose;
        }

        ArmObstacle box(std::string name, const Eigen::Vector3d &size, const Eigen::Isometry3d &pose)
        {
            ArmObstacle o;
            o.name = std::move(name);
            o.kind = CollisionShape::Kind::Box;
            o.size = size;
            o.pose = poseOf(pose);
            return o;
        }

        ArmObstacle box(std::string name, const Eigen::Vector3d &size, const Eigen::Vector3d &centre)
        {
            return box(std::move(name), size, placed(centre));
        }

        ArmObstacle cylinder(std::string name, double radius, double length, const Eigen::Vector3d &centre)
        {
            ArmObstacle o;
            o.name = std::move(name);
            o.kind = CollisionShape::Kind::Cylinder;
            o.size = Eigen::Vector3d(radius, length, 0.0);
            o.pose = poseOf(placed(centre));
            return o;
        }

        Eigen::AlignedBox3d region(double x0, double x1, double y0, double y1, double z0, double z1)
        {
            return Eigen::AlignedBox3d(Eigen::Vector3d(x0, y0, z0), Eigen::Vector3d(x1, y1, z1));
        }

        const Eigen::Vector3d kDown(0.0, 0.0, -1.0);
        const Eigen::Vector3d kForward(1.0, 0.0, 0.0);

        /// A random small object standing on a surface at height `top` (MotionBenchMaker's clutter).
        ArmObstacle clutterObject(SplitMix64 &rng, const std::string &name, double x, double y, double top)
        {
            switch (rng.integer(0, 3))
            {
            case 0:
                return cylinder(name + "_can", 0.03, 0.12, Eigen::Vector3d(x, y, top + 0.06));
            case 1:
                return box(name + "_cube", Eigen::Vector3d::Constant(0.25),
                           placed(Eigen::Vector3d(x, y, top + 0.125), rng.angle()));
            case 2:
                return cylinder(name + "_cylinder", 0.05, 0.35, Eigen::Vector3d(x, y, top + 0.175));
            default:
                return box(name + "_thin_box", Eigen::Vector3d(0.2, 0.02, 0.4),
                           placed(Eigen::Vector3d(x, y, top + 0.2), rng.angle()));
            }
        }

        SceneDraft tablePick(SplitMix64 &rng)
        {
            SceneDraft s;
            const double top = 0.7, x0 = 0.45, x1 = 1.65;
            s.obstacles.push_back(
                box("table_top", Eigen::Vector3d(1.2, 2.0, 0.04), Eigen::Vector3d(1.05, 0, top)));
            int leg = 0;
            for (double x : {x0 + 0.05, x1 - 0.05})
                for (double y : {-0.95, 0.95})
                    s.obstacles.push_back(box("table_leg" + std::to_string(leg++),
                                              Eigen::Vector3d(0.05, 0.05, 0.68),
                                              Eigen::Vector3d(x, y, 0.34)));
            const int clutter = rng.integer(1, 6);
            for (int i = 0; i < clutter; ++i)
                s.obstacles.push_back(clutterObject(rng, "clutter" + std::to_string(i), rng.uniform(0.6, 1.1),
                                                    rng.uniform(-0.7, 0.7), top + 0.02));
            s.targets.push_back({"table_top", region(0.55, 0.85, -0.45, 0.45, top + 0.2, top + 0.4), kDown});
            s.targets.push_back(
                {"table_top", region(0.5, 0.7, -0.45, 0.45, top + 0.12, top + 0.3), kForward});
            return s;
        }

        /// Boards at heights `levels` (their centres), side walls at y = +-width/2.
        SceneDraft bookshelf(SplitMix64 &rng, const std::vector<double> &levels, double depth, double width,
                             double board, double centreX, int maxCans)
        {
            SceneDraft s;
            const double height = levels.back() + board / 2;
            for (std::size_t i = 0; i < levels.size(); ++i)
                s.obstacles.push_back(box("shelf" + std::to_string(i), Eigen::Vector3d(depth, width, board),
                                          Eigen::Vector3d(centreX, 0, levels[i])));
            for (int side = 0; side < 2; ++side)
                s.obstacles.push_back(
                    box(side ? "shelf_side_left" : "shelf_side_right",
                        Eigen::Vector3d(depth + 0.1, board, height),
                        Eigen::Vector3d(centreX, side ? width / 2 : -width / 2, height / 2)));
            const double front = centreX - depth / 2;
            const int cans = rng.integer(1, maxCans);
            for (int i = 0; i < cans; ++i)
            {
                const auto level =
                    static_cast<std::size_t>(rng.integer(0, static_cast<int>(levels.size()) - 2));
                s.obstacles.push_back(
                    cylinder("can" + std::to_string(i), 0.03, 0.12,
                             Eigen::Vector3d(rng.uniform(front + 0.05, front + std::min(0.5, depth - 0.05)),
                                             rng.uniform(-width / 2 + 0.1, width / 2 - 0.1),
                                             levels[level] + board / 2 + 0.06)));
            }
            for (std::size_t i = 0; i + 1 < levels.size(); ++i)
            {
                const double gap = levels[i + 1] - levels[i] - board;
                const double z0 = levels[i] + board / 2 + std::min(0.08, gap * 0.35);
                const double z1 = levels[i] + board / 2 + std::max(gap * 0.65, std::min(0.08, gap * 0.35));
                s.targets.push_back({"shelf" + std::to_string(i),
                                     region(front + 0.05, front + std::min(0.25, depth - 0.05),
                                            -width / 2 + 0.15, width / 2 - 0.15, z0, z1),
                                     kForward});
            }
            return s;
        }

        /// A box on a stand at (0.8, 0, 0.44): base, four walls, `lidPitch` lid or a closed top.
        SceneDraft openBox(SplitMix64 &rng)
        {
            SceneDraft s;
            const double cx = 0.8, base = 0.44, half = 0.35, wall = 0.04, h = 0.3;
            s.obstacles.push_back(box("box_stand", Eigen::Vector3d(0.5, 0.5, base - 0.02),
                                      Eigen::Vector3d(cx, 0, (base - 0.02) / 2)));
            s.obstacles.push_back(
                box("box_base", Eigen::Vector3d(0.7, 0.7, wall), Eigen::Vector3d(cx, 0, base)));
            const double wz = base + wall / 2 + h / 2;
            s.obstacles.push_back(box("box_front", Eigen::Vector3d(wall, 0.7, h),
                                      Eigen::Vector3d(cx - half + wall / 2, 0, wz)));
            s.obstacles.push_back(
                box("box_back", Eigen::Vector3d(wall, 0.7, h), Eigen::Vector3d(cx + half - wall / 2, 0, wz)));
            s.obstacles.push_back(
                box("box_left", Eigen::Vector3d(0.7, wall, h), Eigen::Vector3d(cx, half - wall / 2, wz)));
            s.obstacles.push_back(
                box("box_right", Eigen::Vector3d(0.7, wall, h), Eigen::Vector3d(cx, -half + wall / 2, wz)));
            // The lid hinges on the back wall's top edge and opens 45 degrees toward the robot.
            const double hingeX = cx + half, hingeZ = base + wall / 2 + h, a = M_PI / 4;
            s.obstacles.push_back(
                box("box_lid", Eigen::Vector3d(0.7, 0.7, 0.02),
                    placed(Eigen::Vector3d(hingeX - half * std::cos(a), 0, hingeZ + half * std::sin(a)), 0.0,
                           a)));
            const int cans = rng.integer(0, 2);
            for (int i = 0; i < cans; ++i)
                s.obstacles.push_back(
                    cylinder("can" + std::to_string(i), 0.03, 0.12,
                             Eigen::Vector3d(cx + rng.uniform(-0.25, 0.25), rng.uniform(-0.25, 0.25),
                                             base + wall / 2 + 0.06)));
            s.targets.push_back(
                {"box_base", region(cx - 0.15, cx + 0.1, -0.2, 0.2, base + 0.2, base + 0.32), kDown});
            return s;
        }

        SceneDraft cage(SplitMix64 &rng)
        {
            SceneDraft s;
            const double cx = 0.8, base = 0.44, half = 0.3, wall = 0.04, h = 0.4;
            s.obstacles.push_back(box("cage_stand", Eigen::Vector3d(0.5, 0.5, base - 0.02),
                                      Eigen::Vector3d(cx, 0, (base - 0.02) / 2)));
            s.obstacles.push_back(
                box("cage_base", Eigen::Vector3d(0.6, 0.6, wall), Eigen::Vector3d(cx, 0, base)));
            const double wz = base + wall / 2 + h / 2;
            s.obstacles.push_back(box("cage_back", Eigen::Vector3d(wall, 0.6, h),
                                      Eigen::Vector3d(cx + half - wall / 2, 0, wz)));
            s.obstacles.push_back(
                box("cage_left", Eigen::Vector3d(0.6, wall, h), Eigen::Vector3d(cx, half - wall / 2, wz)));
            s.obstacles.push_back(
                box("cage_right", Eigen::Vector3d(0.6, wall, h), Eigen::Vector3d(cx, -half + wall / 2, wz)));
            s.obstacles.push_back(
                box("cage_lid", Eigen::Vector3d(0.6, 0.6, wall), Eigen::Vector3d(cx, 0, base + wall + h)));
            for (int bar = 0; bar < 2; ++bar)
                s.obstacles.push_back(
                    box(bar ? "cage_bar_left" : "cage_bar_right", Eigen::Vector3d(0.03, 0.03, h),
                        Eigen::Vector3d(cx - half + 0.015, (bar ? 1 : -1) * rng.uniform(0.1, 0.14), wz)));
            const Eigen::Vector3d cube(cx + rng.uniform(-0.05, 0.15), rng.uniform(-0.12, 0.12),
                                       base + wall / 2 + 0.035);
            s.obstacles.push_back(
                box("cube", Eigen::Vector3d::Constant(0.07), placed(cube, rng.uniform(-0.5, 0.5))));
            s.targets.push_back({"cube",
                                 region(cube.x() - 0.14, cube.x() - 0.09, cube.y() - 0.02, cube.y() + 0.02,
                                        cube.z() + 0.02, cube.z() + 0.08),
                                 kForward});
            return s;
        }

        SceneDraft kitchen(SplitMix64 &rng)
        {
            SceneDraft s;
            s.yawRange = 0.3;
            s.shiftXLow = 0.0; // the counter's front is 0.35 m from the base's centre: no closer
            s.shiftXHigh = 0.1;
            const double counterTop = 0.88;
            s.obstacles.push_back(box("counter", Eigen::Vector3d(0.83, 2.46, counterTop),
                                      Eigen::Vector3d(0.765, 0.09, counterTop / 2)));
            // Wall cupboard x 0.45..1.17, y -1.15..0.55, z 1.32..2.05, open at the front.
            const double x0 = 0.45, x1 = 1.17, y0 = -1.15, y1 = 0.55, z0 = 1.32, z1 = 2.05, t = 0.02;
            const double cx = (x0 + x1) / 2, cy = (y0 + y1) / 2, cz = (z0 + z1) / 2;
            s.obstacles.push_back(box("cupboard_bottom", Eigen::Vector3d(x1 - x0, y1 - y0, t),
                                      Eigen::Vector3d(cx, cy, z0 + t / 2)));
            s.obstacles.push_back(box("cupboard_top", Eigen::Vector3d(x1 - x0, y1 - y0, t),
                                      Eigen::Vector3d(cx, cy, z1 - t / 2)));
            s.obstacles.push_back(
                box("cupboard_shelf", Eigen::Vector3d(x1 - x0, y1 - y0, t), Eigen::Vector3d(cx, cy, 1.68)));
            s.obstacles.push_back(box("cupboard_back", Eigen::Vector3d(t, y1 - y0, z1 - z0),
                                      Eigen::Vector3d(x1 - t / 2, cy, cz)));
            s.obstacles.push_back(box("cupboard_left", Eigen::Vector3d(x1 - x0, t, z1 - z0),
                                      Eigen::Vector3d(cx, y1 - t / 2, cz)));
            s.obstacles.push_back(box("cupboard_right", Eigen::Vector3d(x1 - x0, t, z1 - z0),
                                      Eigen::Vector3d(cx, y0 + t / 2, cz)));
            // Two cupboard doors hinged at the outer front edges, open between 0 and 90 degrees.
            const double doorWidth = (y1 - y0) / 2;
            for (int door = 0; door < 2; ++door)
            {
                const double angle = rng.uniform(0.0, M_PI / 2);
                const double sign = door ? -1.0 : 1.0; // left door hinges at y1 and closes toward -y
                const double hingeY = door ? y1 : y0;
                const Eigen::Vector3d centre(x0 - 0.01 - doorWidth / 2 * std::sin(angle),
                                             hingeY + (door ? -1.0 : 1.0) * doorWidth / 2 * std::cos(angle),
                                             cz);
                s.obstacles.push_back(box(door ? "cupboard_door_left" : "cupboard_door_right",
                                          Eigen::Vector3d(0.02, doorWidth, z1 - z0),
                                          placed(centre, sign * angle)));
            }
            // The dishwasher door hinges at the counter's front bottom edge and opens toward the robot.
            const double dishY = rng.uniform(0.55, 0.95), open = rng.uniform(0.0, M_PI / 2),
                         doorHeight = 0.75;
            s.obstacles.push_back(box("dishwasher_door", Eigen::Vector3d(0.03, 0.6, doorHeight),
                                      placed(Eigen::Vector3d(0.35 - 0.015 - doorHeight / 2 * std::sin(open),
                                                             dishY, 0.05 + doorHeight / 2 * std::cos(open)),
                                             0.0, -open)));
            const int cans = rng.integer(0, 3);
            for (int i = 0; i < cans; ++i)
                s.obstacles.push_back(clutterObject(rng, "counter_clutter" + std::to_string(i),
                                                    rng.uniform(0.55, 1.0), rng.uniform(-0.6, 0.6),
                                                    counterTop));
            s.targets.push_back(
                {"counter", region(0.45, 0.75, -0.5, 0.5, counterTop + 0.12, counterTop + 0.3), kDown});
            s.targets.push_back(
                {"cupboard_bottom", region(0.5, 0.65, -0.8, 0.3, z0 + 0.1, z0 + 0.22), kForward});
            return s;
        }

        /// The paper's house setting: the robot next to 6-11 pieces of furniture (cabinets,
        /// dishwashers, ovens, fridges, microwaves) facing it, in random directions.
        SceneDraft house(SplitMix64 &rng)
        {
            SceneDraft s;
            s.yawRange = M_PI;
            struct Furniture
            {
                const char *name;
                Eigen::Vector3d size; // width (across), depth (toward the robot), height
            };
            static const Furniture kinds[] = {{"cabinet", {0.8, 0.45, 0.9}},
                                              {"dishwasher", {0.6, 0.6, 0.85}},
                                              {"oven", {0.6, 0.65, 0.9}},
                                              {"fridge", {0.75, 0.7, 1.8}},
                                              {"microwave", {0.5, 0.4, 0.3}}};
            struct Placed
            {
                Eigen::Vector2d centre;
                double radius, top;
            };
            std::vector<Placed> placedPieces;
            const int count = rng.integer(6, 11);
            for (int i = 0; i < count; ++i)
            {
                const Furniture &kind = kinds[rng.integer(0, 4)];
                const std::string name = std::string(kind.name) + std::to_string(i);
                const Eigen::Vector3d size(kind.size.y(), kind.size.x(), kind.size.z()); // x = depth
                if (std::string(kind.name) == "microwave")
                {
                    // On top of a lower piece placed before, else on a 0.9 m counter stand-in.
                    std::vector<const Placed *> low;
                    for (const Placed &p : placedPieces)
                        if (p.top < 1.0)
                            low.push_back(&p);
                    if (!low.empty())
                    {
                        const Placed &support =
                            *low[static_cast<std::size_t>(rng.integer(0, static_cast<int>(low.size()) - 1))];
                        const double yaw = std::atan2(support.centre.y(), support.centre.x());
                        s.obstacles.push_back(
                            box(name, size,
                                placed(Eigen::Vector3d(support.centre.x(), support.centre.y(),
                                                       support.top + size.z() / 2),
                                       yaw + rng.uniform(-0.2, 0.2))));
                        continue;
                    }
                }
                for (int attempt = 0; attempt < 40; ++attempt)
                {
                    const double direction = rng.angle();
                    const double distance = rng.uniform(0.55, 1.3) + size.x() / 2;
                    const Eigen::Vector2d centre(distance * std::cos(direction),
                                                 distance * std::sin(direction));
                    const double radius = 0.5 * std::hypot(size.x(), size.y());
                    bool free = centre.norm() - radius > 0.42; // clear of the robot's base
                    for (const Placed &p : placedPieces)
                        free = free && (centre - p.centre).norm() > 0.85 * (radius + p.radius);
                    if (!free)
                        continue;
                    const double height = std::string(kind.name) == "microwave" ? 0.9 : 0.0;
                    s.obstacles.push_back(
                        box(name, size,
                            placed(Eigen::Vector3d(centre.x(), centre.y(), height + size.z() / 2),
                                   direction + rng.uniform(-0.15, 0.15))));
                    placedPieces.push_back({centre, radius, height + size.z()});
                    break;
                }
            }
            return s;
        }

        SceneDraft draftScene(const std::string &family, SplitMix64 &rng)
        {
            if (family == "table_pick")
                return tablePick(rng);
            if (family == "bookshelf_tall")
                return bookshelf(rng, {0.7, 1.0, 1.3, 1.6}, 1.2, 1.0, 0.04, 1.0, 4);
            if (family == "bookshelf_small")
                return bookshelf(rng, {0.5, 0.8, 1.1}, 0.6, 0.8, 0.03, 0.85, 3);
            if (family == "bookshelf_thin")
                return bookshelf(rng, {0.55, 0.8, 1.05, 1.3, 1.55}, 0.35, 1.0, 0.02, 0.75, 4);
            if (family == "box")
                return openBox(rng);
            if (family == "cage")
                return cage(rng);
            if (family == "kitchen")
                return kitchen(rng);
            if (family == "house")
                return house(rng);
            throw Error("unknown arm scene family '" + family + "' (known: " + joined(armSceneFamilies()) +
                        ")");
        }

        /// A tip pose whose approach axis points along `approach`, rolled by `roll` about it.
        Eigen::Isometry3d targetPose(const RobotSpec &spec, const Eigen::Vector3d &position,
                                     const Eigen::Vector3d &approach, double roll)
        {
            const Eigen::Vector3d d = approach.normalized();
            const Eigen::Quaterniond align = Eigen::Quaterniond::FromTwoVectors(spec.approachAxis, d);
            Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
            pose.translate(position - spec.tipOffset * d);
            pose.rotate(Eigen::AngleAxisd(roll, d) * align);
            return pose;
        }

        double groupDistance(const std::vector<double> &a, const std::vector<double> &b)
        {
            double sum = 0.0;
            for (std::size_t i = 0; i < a.size(); ++i)
                sum += (a[i] - b[i]) * (a[i] - b[i]);
            return std::sqrt(sum);
        }
    } // namespace

    const std::vector<std::string> &armSceneFamilies()
    {
        static const std::vector<std::string> names{
            "table_pick", "bookshelf_tall", "bookshelf_small", "bookshelf_thin",
            "box",        "cage",           "kitchen",         "house"};
        return names;
    }

    const std::vector<std::string> &armGeneratorRobots()
    {
        static const std::vector<std::string> names{"fetch", "panda"};
        return names;
    }

    ArmGeneratorParameters
    ArmGeneratorParameters::fromOptions(const std::vector<std::pair<std::string, std::string>> &options)
    {
        auto list = [](const std::string &value)
        {
            std::vector<std::string> out;
            std::size_t begin = 0;
            while (begin <= value.size())
            {
                const std::size_t end = std::min(value.find(',', begin), value.size());
                if (end > begin)
                    out.push_back(value.substr(begin, end - begin));
                begin = end + 1;
            }
            return out;
        };
        ArmGeneratorParameters p;
        for (const auto &[key, value] : options)
        {
            if (key == "robots")
                p.robots = list(value);
            else if (key == "scenes")
                p.scenes = list(value);
            else if (key == "ik_fraction")
            {
                try
                {
                    std::size_t used = 0;
                    p.ikFraction = std::stod(value, &used);
                    if (used != value.size())
                        throw std::invalid_argument(value);
                }
                catch (const std::exception &)
                {
                    throw Error("arm generator option 'ik_fraction' must be a number, got '" + value + "'");
                }
            }
            else
                throw Error("unknown arm generator option '" + key +
                            "' (known: robots, scenes, ik_fraction)");
        }
        return p;
    }

    ArmGenerator::ArmGenerator(ArmGeneratorParameters parameters) : parameters_(std::move(parameters))
    {
        const ArmGeneratorParameters &p = parameters_;
        if (p.robots.empty() || p.scenes.empty())
            throw Error("arm generator: empty robot or scene list");
        for (const std::string &r : p.robots)
            robotSpec(r);
        for (const std::string &s : p.scenes)
            if (std::find(armSceneFamilies().begin(), armSceneFamilies().end(), s) ==
                armSceneFamilies().end())
                throw Error("unknown arm scene family '" + s + "' (known: " + joined(armSceneFamilies()) +
                            ")");
        if (!(p.ikFraction >= 0.0 && p.ikFraction <= 1.0))
            throw Error("arm generator: ik_fraction must be in [0, 1]");
        if (p.configurationDraws < 1 || p.sceneAttempts < 1)
            throw Error("arm generator: configurationDraws and sceneAttempts must be positive");
    }

    ArmFamilyProblem ArmGenerator::generate(std::uint64_t seed, std::uint64_t index) const
    {
        const ArmGeneratorParameters &p = parameters_;
        const RobotSpec &spec = robotSpec(p.robots[index % p.robots.size()]);
        const std::string &family = p.scenes[(index / p.robots.size()) % p.scenes.size()];
        // One stream per (seed, index): a problem never depends on how many came before it.
        SplitMix64 rng(seed * 0x9e3779b97f4a7c15ULL ^ (index + 0x2545f4914f6cdd1dULL));
        rng.next();

        const auto robot = ArmRobot::load(spec.urdf, spec.srdf);
        const robot::RobotModel &model = robot->model;
        const robot::PlanningGroup group = robot->semantics.planningGroup(model, spec.group);
        const robot::InverseKinematics ik(model, group, model.linkIndex(spec.tipLink));

        std::vector<std::pair<std::string, double>> baseValues;
        std::vector<ArmObstacle> obstacles;
        std::vector<double> start, goal;
        std::string startKind, goalKind;
        for (int attempt = 0; attempt < p.sceneAttempts; ++attempt)
        {
            baseValues.clear();
            if (!spec.baseJoint.empty())
                baseValues.emplace_back(spec.baseJoint, rng.uniform(spec.baseLow, spec.baseHigh));
            SceneDraft draft = draftScene(family, rng);
            // MotionBenchMaker's variation: the whole scene turned about the robot's vertical axis
            // and shifted, then moved into the robot's reach.
            const double yaw = rng.uniform(-draft.yawRange, draft.yawRange);
            const Eigen::Vector3d shift(rng.uniform(draft.shiftXLow, draft.shiftXHigh),
                                        rng.uniform(-0.1, 0.1), 0.0);
            const Eigen::Isometry3d variation = Eigen::Translation3d(shift) *
                                                Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                                                Eigen::Translation3d(spec.sceneOffset);
            obstacles.clear();
            for (ArmObstacle &o : draft.obstacles)
            {
                o.pose = poseOf(variation * o.pose.isometry());
                obstacles.push_back(std::move(o));
            }
            if (spec.name == "panda")
                obstacles.push_back(
                    box("pedestal", Eigen::Vector3d(0.3, 0.3, 0.49), Eigen::Vector3d(0, 0, -0.255)));

            std::vector<double> full = model.defaultConfiguration();
            for (const auto &[name, value] : baseValues)
                full[model.jointIndex(name)] = value;
            std::vector<CollisionShape> shapes;
            for (const ArmObstacle &o : obstacles)
                shapes.push_back(o.collisionShape());
            const robot::RobotCollisionChecker checker(model, robot->semantics.disabledCollisions, shapes,
                                                       group.jointIndices());
            std::vector<double> scratch = full;
            auto valid = [&](const std::vector<double> &q)
            {
                group.scatter(q.data(), scratch.data());
                return !checker.inCollision(scratch.data());
            };
            // An end of the problem: by IK of a pose at an object (ikFraction of the time, where
            // the family has targets), else a random collision-free configuration; the goal at
            // least 0.5 rad (joint-space norm) from the start.
            auto drawEnd = [&](std::vector<double> &q, std::string &kind, const std::vector<double> *other)
            {
                auto farEnough = [&](const std::vector<double> &c)
                { return !other || groupDistance(c, *other) > 0.5; };
                if (!draft.targets.empty() && rng.unit() < p.ikFraction)
                    for (int draw = 0; draw < 10; ++draw)
                    {
                        const TargetRegion &target = draft.targets[static_cast<std::size_t>(
                            rng.integer(0, static_cast<int>(draft.targets.size()) - 1))];
                        const Eigen::AlignedBox3d &box = target.positions;
                        const Eigen::Vector3d local(rng.uniform(box.min().x(), box.max().x()),
                                                    rng.uniform(box.min().y(), box.max().y()),
                                                    rng.uniform(box.min().z(), box.max().z()));
                        const Eigen::Isometry3d pose =
                            targetPose(spec, variation * local, variation.linear() * target.approach,
                                       rng.uniform(-M_PI / 6, M_PI / 6));
                        robot::IkOptions options;
                        options.restarts = 10;
                        const auto solution =
                            ik.solve(pose, full, rng, options, nullptr,
                                     [&](const std::vector<double> &c) { return valid(c) && farEnough(c); });
                        if (solution)
                        {
                            q = *solution;
                            kind = "ik:" + target.object;
                            return true;
                        }
                    }
                kind = "random";
                for (int draw = 0; draw < p.configurationDraws; ++draw)
                {
                    q = ik.randomGroupValues(rng);
                    if (valid(q) && farEnough(q))
                        return true;
                }
                return false;
            };
            const bool startFound = drawEnd(start, startKind, nullptr);
            const bool goalFound = startFound && drawEnd(goal, goalKind, &start);
            if (!startFound)
                start = ik.randomGroupValues(rng);
            if (!goalFound)
                goal = ik.randomGroupValues(rng);
            if (startFound && goalFound)
                break;
        }
        char id[80];
        std::snprintf(id, sizeof id, "arm-%s-%s-s%llu-%06llu", spec.name.c_str(), family.c_str(),
                      static_cast<unsigned long long>(seed), static_cast<unsigned long long>(index));
        const nlohmann::ordered_json generator = {
            {"name", "arm-scenes"}, {"seed", seed},       {"index", index},  {"robot", spec.name},
            {"scene", family},      {"start", startKind}, {"goal", goalKind}};
        return ArmFamilyProblem(id, robot, spec.group, std::move(baseValues), std::move(obstacles),
                                std::move(start), std::move(goal), std::nullopt, generator.dump());
    }
} // namespace ompl_portfolio
