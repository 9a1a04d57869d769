// SPDX-License-Identifier: BSD-3-Clause
#include "RobotFiles.h"
#include "support/ConcurrentChecks.h"

#include "ompl_portfolio/core/Error.h"
#include "ompl_portfolio/core/SplitMix64.h"
#include "ompl_portfolio/robot/RobotCollisionChecker.h"

#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/collision_object.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <thread>

using namespace ompl_portfolio;
using namespace ompl_portfolio::robot;
using test::randomConfiguration;

namespace
{
    CollisionShape box(Eigen::Vector3d size, Eigen::Vector3d centre, double yaw = 0.0)
    {
        CollisionShape s;
        s.kind = CollisionShape::Kind::Box;
        s.size = size;
        s.origin = Eigen::Translation3d(centre) * Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ());
        return s;
    }

    CollisionShape cylinder(double radius, double length, Eigen::Vector3d centre)
    {
        CollisionShape s;
        s.kind = CollisionShape::Kind::Cylinder;
        s.size = Eigen::Vector3d(radius, length, 0.0);
        s.origin = Eigen::Isometry3d(Eigen::Translation3d(centre));
        return s;
    }

    /// A table in front of the robot (top, four legs), a can and a tall box on it: the
    /// table_pick family's sizes from manipulation.md.
    std::vector<CollisionShape> tableScene()
    {
        std::vector<CollisionShape> scene{box({1.2, 2.0, 0.04}, {1.05, 0.0, 0.7})};
        for (double x : {0.5, 1.6})
            for (double y : {-0.95, 0.95})
                scene.push_back(box({0.05, 0.05, 0.7}, {x, y, 0.35}));
        scene.push_back(cylinder(0.03, 0.12, {0.7, 0.2, 0.78}));
        scene.push_back(box({0.2, 0.02, 0.4}, {0.8, -0.3, 0.92}, 0.4));
        return scene;
    }

    /// The reference: every checked pair with plain FCL collision objects, no bounding-box pre-test.
    bool bruteForceInCollision(const RobotModel &model, const std::set<std::pair<int, int>> &selfPairs,
                               const std::vector<CollisionShape> &scene, const std::vector<double> &q)
    {
        const auto poses = model.forwardKinematics(q);
        std::vector<std::pair<int, std::unique_ptr<fcl::CollisionObjectd>>> robot;
        for (std::size_t l = 0; l < model.links().size(); ++l)
            for (const auto &s : model.links()[l].shapes)
                robot.emplace_back(static_cast<int>(l),
                                   std::make_unique<fcl::CollisionObjectd>(
                                       RobotCollisionChecker::makeGeometry(s), poses[l] * s.origin));
        const auto collide = [](const fcl::CollisionObjectd &a, const fcl::CollisionObjectd &b)
        {
            fcl::CollisionRequestd request;
            fcl::CollisionResultd result;
            return fcl::collide(&a, &b, request, result) > 0;
        };
        for (const auto &[link, object] : robot)
            for (const auto &o : scene)
                if (collide(*object, fcl::CollisionObjectd(RobotCollisionChecker::makeGeometry(o), o.origin)))
                    return true;
        for (std::size_t i = 0; i < robot.size(); ++i)
            for (std::size_t k = i + 1; k < robot.size(); ++k)
            {
                const int a = std::min(robot[i].first, robot[k].first),
                          b = std::max(robot[i].first, robot[k].first);
                if (selfPairs.count({a, b}) && collide(*robot[i].second, *robot[k].second))
                    return true;
            }
        return false;
    }
} // namespace

TEST(RobotCollisionChecker, SkipsAdjacentDisabledAndRigidlyAttachedLinks)
{
    const test::ShippedRobot fetch = test::loadShippedRobot("fetch");
    const RobotModel &m = fetch.model;
    const auto group = fetch.srdf.planningGroup(m, "arm"); // torso fixed: base and torso are one body
    const RobotCollisionChecker checker(m, fetch.srdf.disabledCollisions, {}, group.jointIndices());
    const auto pairs = checker.selfCheckedLinkPairs();
    const auto has = [&](const std::string &a, const std::string &b)
    {
        const int i = m.linkIndex(a), k = m.linkIndex(b);
        return std::find(pairs.begin(), pairs.end(), std::make_pair(std::min(i, k), std::max(i, k))) !=
               pairs.end();
    };
    EXPECT_FALSE(has("base_link", "torso_lift_link"));          // adjacent (and rigid here)
    EXPECT_FALSE(has("upperarm_roll_link", "elbow_flex_link")); // adjacent
    EXPECT_FALSE(has("base_link", "shoulder_pan_link"));        // SRDF
    EXPECT_TRUE(has("base_link", "elbow_flex_link"));
    EXPECT_TRUE(has("torso_lift_link", "gripper_link"));
    EXPECT_FALSE(has("shoulder_lift_link", "wrist_flex_link")); // SRDF: never in collision when sampled
    EXPECT_TRUE(has("shoulder_lift_link", "forearm_roll_link"));
    EXPECT_FALSE(has("wrist_roll_link", "gripper_link")); // fixed joint: adjacent

    EXPECT_THROW(RobotCollisionChecker(m, {{"base_link", "no_such_link"}}, {}), Error);
}

TEST(RobotCollisionChecker, NamedConfigurationsAreCollisionFree)
{
    for (const std::string name : {"fetch", "panda"})
    {
        const test::ShippedRobot robot = test::loadShippedRobot(name);
        const RobotCollisionChecker checker(robot.model, robot.srdf.disabledCollisions, {});
        for (const std::string state : {"tucked", "ready"})
            EXPECT_FALSE(checker.inCollision(
                robot.srdf.configuration(robot.model, state, robot.model.defaultConfiguration())))
                << name << " " << state;
    }
}

TEST(RobotCollisionChecker, DetectsSceneAndSelfCollision)
{
    const test::ShippedRobot fetch = test::loadShippedRobot("fetch");
    const RobotModel &m = fetch.model;
    std::vector<double> q = fetch.srdf.configuration(m, "ready", m.defaultConfiguration());
    const Eigen::Vector3d gripper =
        m.forwardKinematics(q)[static_cast<std::size_t>(m.linkIndex("gripper_link"))].translation();
    const RobotCollisionChecker free(m, fetch.srdf.disabledCollisions,
                                     {box({0.1, 0.1, 0.1}, gripper + Eigen::Vector3d(0, 1, 0))});
    EXPECT_FALSE(free.inCollision(q));
    const RobotCollisionChecker blocked(m, fetch.srdf.disabledCollisions, {box({0.1, 0.1, 0.1}, gripper)});
    EXPECT_TRUE(blocked.inCollision(q));
    // The elbow folded fully back brings the wrist into the upper arm.
    q[static_cast<std::size_t>(m.jointIndex("elbow_flex_joint"))] = 2.251;
    q[static_cast<std::size_t>(m.jointIndex("wrist_flex_joint"))] = 2.16;
    EXPECT_TRUE(free.inCollision(q));
}

TEST(RobotCollisionChecker, AgreesWithBruteForceFclOnRandomConfigurations)
{
    for (const std::string name : {"fetch", "panda"})
    {
        const test::ShippedRobot robot = test::loadShippedRobot(name);
        const auto scene = tableScene();
        const RobotCollisionChecker checker(robot.model, robot.srdf.disabledCollisions, scene);
        const auto pairVector = checker.selfCheckedLinkPairs();
        const std::set<std::pair<int, int>> pairs(pairVector.begin(), pairVector.end());
        SplitMix64 rng(name == "fetch" ? 13 : 14);
        int colliding = 0;
        const int n = 2000;
        for (int i = 0; i < n; ++i)
        {
            const auto q = randomConfiguration(robot.model, rng);
            const bool expected = bruteForceInCollision(robot.model, pairs, scene, q);
            ASSERT_EQ(checker.inCollision(q), expected) << name << " sample " << i;
            colliding += expected;
        }
        // Both outcomes are well represented, so the comparison means something (the Panda's SRDF
        // disables its wrist pairs that collide in the default configuration, so fewer collide).
        EXPECT_GT(colliding, n / 20) << name;
        EXPECT_LT(colliding, n * 9 / 10) << name;
    }
}

TEST(RobotCollisionChecker, AllowedContactsSkipExactlyTheirLinkObstaclePairs)
{
    const test::ShippedRobot robot = test::loadShippedRobot("fetch");
    const RobotModel &m = robot.model;
    const auto scene = tableScene();
    const std::vector<CollisionShape> withoutTop(scene.begin() + 1, scene.end());
    // Every link allowed to touch the table top is the scene without it.
    std::vector<std::pair<int, std::size_t>> everyLinkAndTop;
    for (std::size_t l = 0; l < m.links().size(); ++l)
        everyLinkAndTop.emplace_back(static_cast<int>(l), 0);
    const RobotCollisionChecker allowed(m, robot.srdf.disabledCollisions, scene, {}, nullptr,
                                        everyLinkAndTop);
    const RobotCollisionChecker reference(m, robot.srdf.disabledCollisions, withoutTop);
    const RobotCollisionChecker full(m, robot.srdf.disabledCollisions, scene);
    SplitMix64 rng(15);
    int differs = 0;
    for (int i = 0; i < 2000; ++i)
    {
        const auto q = randomConfiguration(m, rng);
        ASSERT_EQ(allowed.inCollision(q), reference.inCollision(q)) << "sample " << i;
        differs += full.inCollision(q) != reference.inCollision(q);
    }
    EXPECT_GT(differs, 20); // the table top matters in enough samples to tell

    // One link's contact: the gripper inside a box touches it only through the gripper's shapes.
    std::vector<double> q = robot.srdf.configuration(m, "ready", m.defaultConfiguration());
    const int gripper = m.linkIndex("gripper_link");
    const Eigen::Vector3d at =
        m.forwardKinematics(q)[static_cast<std::size_t>(gripper)] * Eigen::Vector3d(-0.09, 0, 0);
    const std::vector<CollisionShape> cube{box({0.02, 0.02, 0.02}, at)};
    EXPECT_TRUE(RobotCollisionChecker(m, robot.srdf.disabledCollisions, cube).inCollision(q));
    EXPECT_FALSE(RobotCollisionChecker(m, robot.srdf.disabledCollisions, cube, {}, nullptr, {{gripper, 0}})
                     .inCollision(q));

    EXPECT_THROW(RobotCollisionChecker(m, {}, cube, {}, nullptr, {{gripper, 1}}), Error);
    EXPECT_THROW(RobotCollisionChecker(m, {}, cube, {}, nullptr, {{-1, 0}}), Error);
}

TEST(RobotCollisionChecker, ConcurrentChecksGiveTheSameAnswers)
{
    const test::ShippedRobot panda = test::loadShippedRobot("panda");
    const RobotCollisionChecker checker(panda.model, panda.srdf.disabledCollisions, tableScene());
    SplitMix64 rng(5);
    std::vector<std::vector<double>> qs;
    for (int i = 0; i < 500; ++i)
        qs.push_back(randomConfiguration(panda.model, rng));
    test::expectSharedRobotCheckerGivesTheSerialAnswers(checker, qs);
}
