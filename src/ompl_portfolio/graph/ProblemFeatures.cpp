// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_portfolio/graph/ProblemFeatures.h"

#include "ompl_portfolio/core/Error.h"

#include <algorithm>
#include <cmath>
#include <map>

namespace ompl_portfolio
{
    namespace
    {
        /// Within this distance (m) of the end effector an obstacle counts as near it.
        constexpr double kNearTip = 0.3;
        /// Obstacles whose box comes this close (m) to the robot's root are within reach.
        constexpr double kReach = 1.2;

        /// Distance from `point` to the solid box of `o` (0 inside).
        double distanceToBox(const WorkspaceObject &o, const Eigen::Vector3d &point)
        {
            const Eigen::Vector3d local = o.pose.orientation.conjugate() * (point - o.pose.position);
            const Eigen::Vector3d half = 0.5 * o.extents;
            return (local.cwiseAbs() - half).cwiseMax(0.0).norm();
        }

        std::vector<float> armFeatures(const Scene &scene)
        {
            const RobotQuery &robot = *scene.robot;
            if (robot.goal.size() != robot.start.size() || robot.start.empty())
                throw Error("arm features need the start and goal joint values of group '" + robot.group +
                            "' (the goal is not a single state)");
            double obstacles = 0, volume = 0, nearStart = 0, nearGoal = 0;
            double startClearance = kReach, goalClearance = kReach;
            for (const WorkspaceObject &o : scene.objects)
            {
                if (o.kind != ObjectKind::Obstacle)
                    continue;
                ++obstacles;
                if (distanceToBox(o, Eigen::Vector3d::Zero()) <= kReach)
                    volume += o.extents.prod();
                const double s = distanceToBox(o, robot.startTip), g = distanceToBox(o, robot.goalTip);
                nearStart += s <= kNearTip;
                nearGoal += g <= kNearTip;
                startClearance = std::min(startClearance, s);
                goalClearance = std::min(goalClearance, g);
            }
            double squared = 0, largest = 0;
            for (std::size_t i = 0; i < robot.start.size(); ++i)
            {
                const double d = std::abs(robot.goal[i] - robot.start[i]);
                squared += d * d;
                largest = std::max(largest, d);
            }
            const std::vector<double> values{obstacles,
                                             volume,
                                             nearStart,
                                             nearGoal,
                                             startClearance,
                                             goalClearance,
                                             std::sqrt(squared),
                                             largest,
                                             (robot.goalTip - robot.startTip).norm(),
                                             robot.goalTip.z(),
                                             robot.goalTip.head<2>().norm()};
            return std::vector<float>(values.begin(), values.end());
        }

        std::vector<float> planarFeatures(const Scene &scene);
    } // namespace

    const char *toString(FeatureSet set)
    {
        return set == FeatureSet::Arm ? "arm" : "planar";
    }

    FeatureSet featureSetOf(const Scene &scene)
    {
        return scene.robot ? FeatureSet::Arm : FeatureSet::Planar;
    }

    const std::vector<std::string> &handMadeFeatureNames(FeatureSet set)
    {
        static const std::vector<std::string> planar{
            "obstacles",           "barriers",          "barriers_crossed",    "narrowest_crossed_gap_ratio",
            "narrowest_gap_ratio", "crossed_thickness", "start_goal_distance", "start_goal_dx",
            "start_turn",          "goal_turn"};
        static const std::vector<std::string> arm{"obstacles",
                                                  "obstacle_volume_in_reach",
                                                  "obstacles_near_start_tip",
                                                  "obstacles_near_goal_tip",
                                                  "start_tip_clearance",
                                                  "goal_tip_clearance",
                                                  "joint_distance",
                                                  "largest_joint_move",
                                                  "tip_travel",
                                                  "goal_tip_height",
                                                  "goal_tip_reach"};
        return set == FeatureSet::Arm ? arm : planar;
    }

    FeatureSet featureSetOfNames(const std::vector<std::string> &names, const std::string &origin)
    {
        for (FeatureSet set : {FeatureSet::Planar, FeatureSet::Arm})
            if (names == handMadeFeatureNames(set))
                return set;
        throw Error(origin +
                    ": the feature names are neither this program's planar nor its arm hand-made features");
    }

    std::vector<float> handMadeFeatures(const Scene &scene)
    {
        return featureSetOf(scene) == FeatureSet::Arm ? armFeatures(scene) : planarFeatures(scene);
    }

    namespace
    {
        std::vector<float> planarFeatures(const Scene &scene)
        {
            const WorkspaceObject *start = nullptr, *goal = nullptr;
            std::map<double, std::vector<const WorkspaceObject *>> barriers; // by centre x
            std::size_t obstacles = 0;
            for (const WorkspaceObject &o : scene.objects)
            {
                if (o.kind == ObjectKind::StartPose)
                    start = &o;
                else if (o.kind == ObjectKind::GoalPose)
                    goal = &o;
                else if (o.kind == ObjectKind::Obstacle)
                {
                    ++obstacles;
                    barriers[o.pose.position.x()].push_back(&o);
                }
            }
            if (!start || !goal)
                throw Error("hand-made features need the moving body's start and goal in the scene");
            const double thickness = std::max(1e-9, std::min(start->extents.x(), start->extents.y()));
            const double lo = scene.bounds.min().y(), hi = scene.bounds.max().y();
            const double x0 = std::min(start->pose.position.x(), goal->pose.position.x());
            const double x1 = std::max(start->pose.position.x(), goal->pose.position.x());

            double narrowest = hi - lo, narrowestCrossed = hi - lo, crossedThickness = 0.0;
            int crossed = 0;
            for (const auto &[x, boxes] : barriers)
            {
                // The widest free interval of [lo, hi] left by this barrier's boxes is its gap.
                std::vector<std::pair<double, double>> spans;
                double width = 0.0;
                for (const WorkspaceObject *b : boxes)
                {
                    spans.emplace_back(b->pose.position.y() - 0.5 * b->extents.y(),
                                       b->pose.position.y() + 0.5 * b->extents.y());
                    width = std::max(width, b->extents.x());
                }
                std::sort(spans.begin(), spans.end());
                double gap = 0.0, free = lo;
                for (const auto &[a, b] : spans)
                {
                    gap = std::max(gap, std::min(a, hi) - free);
                    free = std::max(free, b);
                }
                gap = std::max(gap, hi - free);
                narrowest = std::min(narrowest, gap);
                if (x > x0 && x < x1)
                {
                    ++crossed;
                    narrowestCrossed = std::min(narrowestCrossed, gap);
                    crossedThickness += width;
                }
            }
            auto turn = [](const WorkspaceObject &o) { return std::abs(std::sin(o.pose.yaw())); };
            return {static_cast<float>(obstacles),
                    static_cast<float>(barriers.size()),
                    static_cast<float>(crossed),
                    static_cast<float>(narrowestCrossed / thickness),
                    static_cast<float>(narrowest / thickness),
                    static_cast<float>(crossedThickness),
                    static_cast<float>((goal->pose.position - start->pose.position).norm()),
                    static_cast<float>(x1 - x0),
                    static_cast<float>(turn(*start)),
                    static_cast<float>(turn(*goal))};
        }
    } // namespace
} // namespace ompl_portfolio
