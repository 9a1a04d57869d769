// SPDX-License-Identifier: BSD-3-Clause
#include "RobotFiles.h"

#include "ompl_portfolio/core/Error.h"
#include "ompl_portfolio/robot/PlanningGroup.h"
#include "ompl_portfolio/robot/RobotModel.h"
#include "support/ErrorOf.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace ompl_portfolio;
using namespace ompl_portfolio::robot;

namespace
{
    constexpr double kTol = 1e-9;

    void expectNear(const Eigen::Vector3d &actual, const Eigen::Vector3d &expected, double tol = kTol)
    {
        EXPECT_NEAR((actual - expected).norm(), 0.0, tol)
            << "actual " << actual.transpose() << " expected " << expected.transpose();
    }

    using test::errorOf;

    const char *kTwoLinkUrdf = R"(<robot name="two">
  <link name="a"><collision><geometry><box size="1 1 1"/></geometry></collision></link>
  <link name="b"><collision><origin xyz="0 0 0.5"/><geometry><cylinder radius="0.1" length="1"/></geometry></collision>
    <collision><geometry><sphere radius="0.2"/></geometry></collision></link>
  <link name="c"/>
  <joint name="j1" type="continuous"><parent link="a"/><child link="b"/><origin xyz="0 0 1"/><axis xyz="0 0 2"/></joint>
  <joint name="j2" type="prismatic"><parent link="b"/><child link="c"/><origin xyz="1 0 0" rpy="0 0 1.5707963267948966"/>
    <axis xyz="1 0 0"/><limit lower="-0.5" upper="0.5" effort="1" velocity="1"/></joint>
</robot>)";
} // namespace

TEST(RobotModel, ReadsJointsShapesAndLimits)
{
    const RobotModel model = RobotModel::fromUrdfString(kTwoLinkUrdf, "two.urdf");
    EXPECT_EQ(model.name(), "two");
    ASSERT_EQ(model.links().size(), 3u);
    ASSERT_EQ(model.joints().size(), 2u);
    EXPECT_EQ(model.links()[0].name, "a");
    const Joint &j1 = model.joints()[static_cast<std::size_t>(model.jointIndex("j1"))];
    EXPECT_EQ(j1.type, Joint::Type::Continuous);
    expectNear(j1.axis, Eigen::Vector3d::UnitZ()); // normalised
    EXPECT_TRUE(std::isinf(j1.upper));
    const Joint &j2 = model.joints()[static_cast<std::size_t>(model.jointIndex("j2"))];
    EXPECT_EQ(j2.type, Joint::Type::Prismatic);
    EXPECT_DOUBLE_EQ(j2.lower, -0.5);
    EXPECT_DOUBLE_EQ(j2.upper, 0.5);
    const Link &b = model.links()[static_cast<std::size_t>(model.linkIndex("b"))];
    ASSERT_EQ(b.shapes.size(), 2u);
    EXPECT_EQ(b.shapes[0].kind, CollisionShape::Kind::Cylinder);
    EXPECT_DOUBLE_EQ(b.shapes[0].size.x(), 0.1);
    EXPECT_DOUBLE_EQ(b.shapes[0].size.y(), 1.0);
    expectNear(b.shapes[0].origin.translation(), Eigen::Vector3d(0, 0, 0.5));
    EXPECT_EQ(b.shapes[1].kind, CollisionShape::Kind::Sphere);
    EXPECT_TRUE(model.links()[static_cast<std::size_t>(model.linkIndex("c"))].shapes.empty());
}

TEST(RobotModel, ForwardKinematicsComposesOriginsAndMotions)
{
    const RobotModel model = RobotModel::fromUrdfString(kTwoLinkUrdf, "two.urdf");
    // j1 turns b by pi/2 about z; c sits 1 along b's x, turned a further pi/2, and slides 0.25
    // along its own x.
    const auto poses = model.forwardKinematics({M_PI / 2, 0.25});
    const int c = model.linkIndex("c");
    expectNear(poses[static_cast<std::size_t>(c)].translation(),
               Eigen::Vector3d(0, 1, 1) + Eigen::Vector3d(-0.25, 0, 0));
    expectNear(poses[static_cast<std::size_t>(c)].linear() * Eigen::Vector3d::UnitX(),
               -Eigen::Vector3d::UnitX());
    EXPECT_THROW(model.forwardKinematics({0.0}), Error);
}

TEST(RobotModel, MalformedFilesAreOneLineErrorsNamingFileAndElement)
{
    const std::string missing = errorOf([] { RobotModel::fromUrdfFile("/nonexistent/robot.urdf"); });
    EXPECT_NE(missing.find("/nonexistent/robot.urdf"), std::string::npos) << missing;

    const std::string notXml =
        errorOf([] { RobotModel::fromUrdfString("<robot name='x'><link", "bad.urdf"); });
    EXPECT_EQ(notXml.rfind("bad.urdf:1: malformed URDF: not well-formed XML", 0), 0u) << notXml;
    EXPECT_EQ(notXml.find('\n'), std::string::npos);

    const std::string noLimit = errorOf(
        []
        {
            RobotModel::fromUrdfString(R"(<robot name="r"><link name="a"/><link name="b"/>
              <joint name="j" type="revolute"><parent link="a"/><child link="b"/><axis xyz="0 0 1"/></joint></robot>)",
                                       "nolimit.urdf");
        });
    EXPECT_EQ(noLimit.rfind("nolimit.urdf: ", 0), 0u) << noLimit;
    EXPECT_NE(noLimit.find("limit"), std::string::npos) << noLimit;

    const std::string mesh = errorOf(
        []
        {
            RobotModel::fromUrdfString(R"(<robot name="r"><link name="hand"><collision><geometry>
              <mesh filename="package://x/hand.stl"/></geometry></collision></link></robot>)",
                                       "mesh.urdf");
        });
    EXPECT_NE(mesh.find("mesh.urdf"), std::string::npos) << mesh;
    EXPECT_NE(mesh.find("'hand'"), std::string::npos) << mesh;
    EXPECT_NE(mesh.find("hand.stl"), std::string::npos) << mesh;
    EXPECT_NE(mesh.find("package 'x' not found"), std::string::npos) << mesh;

    const std::string badLimits = errorOf(
        []
        {
            RobotModel::fromUrdfString(R"(<robot name="r"><link name="a"/><link name="b"/>
              <joint name="j" type="prismatic"><parent link="a"/><child link="b"/><axis xyz="1 0 0"/>
              <limit lower="1" upper="0" effort="1" velocity="1"/></joint></robot>)",
                                       "limits.urdf");
        });
    EXPECT_NE(badLimits.find("joint 'j'"), std::string::npos) << badLimits;

    const std::string shortBox = errorOf(
        []
        {
            RobotModel::fromUrdfString(
                R"(<robot name="r"><link name="a"><collision><geometry><box size="1 1"/></geometry></collision></link></robot>)",
                "box.urdf");
        });
    EXPECT_EQ(shortBox.rfind("box.urdf: malformed URDF: ", 0), 0u) << shortBox; // urdfdom drops it, we do not
    EXPECT_THROW(RobotModel::fromUrdfString(R"(<robot name="r"><link name="a"><collision><geometry>
                   <cylinder radius="0.1" length="0"/></geometry></collision></link></robot>)",
                                            "cyl.urdf"),
                 Error);
    const std::string brokenTree = errorOf(
        []
        {
            RobotModel::fromUrdfString(R"(<robot name="r"><link name="a"/>
              <joint name="j" type="fixed"><parent link="a"/><child link="zz"/></joint></robot>)",
                                       "tree.urdf");
        });
    EXPECT_NE(brokenTree.find("[zz]"), std::string::npos) << brokenTree;
}

TEST(RobotModel, PlanningGroupRejectsFixedUnknownAndRepeatedJoints)
{
    const test::ShippedRobot fetch = test::loadShippedRobot("fetch");
    EXPECT_THROW(PlanningGroup(fetch.model, "g", {"gripper_axis"}), Error);
    EXPECT_THROW(PlanningGroup(fetch.model, "g", {"no_such_joint"}), Error);
    EXPECT_THROW(PlanningGroup(fetch.model, "g", {"shoulder_pan_joint", "shoulder_pan_joint"}), Error);
    EXPECT_THROW(PlanningGroup(fetch.model, "g", {}), Error);
    EXPECT_THROW(chainJoints(fetch.model, "gripper_link", "base_link"), Error);
    EXPECT_EQ(chainJoints(fetch.model, "shoulder_lift_link", "elbow_flex_link"),
              (std::vector<std::string>{"upperarm_roll_joint", "elbow_flex_joint"}));
}

// ---- Fetch: poses computed by hand from the joint table of manipulation.md ----------------

namespace
{
    /// Full configuration of the Fetch model from torso + 7 arm values.
    std::vector<double> fetchConfiguration(const RobotModel &model, double torso, std::vector<double> arm)
    {
        std::vector<double> q(model.joints().size(), 0.0);
        q[static_cast<std::size_t>(model.jointIndex("torso_lift_joint"))] = torso;
        const char *names[] = {"shoulder_pan_joint", "shoulder_lift_joint", "upperarm_roll_joint",
                               "elbow_flex_joint",   "forearm_roll_joint",  "wrist_flex_joint",
                               "wrist_roll_joint"};
        for (std::size_t i = 0; i < 7; ++i)
            q[static_cast<std::size_t>(model.jointIndex(names[i]))] = arm[i];
        return q;
    }

    Eigen::Vector3d linkPosition(const RobotModel &model, const std::vector<double> &q,
                                 const std::string &link)
    {
        return model.forwardKinematics(q)[static_cast<std::size_t>(model.linkIndex(link))].translation();
    }

    // Shoulder pan axis with the torso down: (-0.086875 + 0.119525, 0, 0.37743 + 0.34858).
    const Eigen::Vector3d kFetchPan(0.03265, 0.0, 0.72601);
    // Shoulder lift axis: +0.117 x, +0.06 z from the pan; gripper_link is 0.97845 further along x
    // (0.219 + 0.133 + 0.197 + 0.1245 + 0.1385 + 0.16645) with every arm joint at zero.
    const Eigen::Vector3d kFetchLift = kFetchPan + Eigen::Vector3d(0.117, 0.0, 0.06);
    constexpr double kFetchReach = 0.97845;
} // namespace

TEST(FetchRobot, LoadsEightMovableJointsAndGroups)
{
    const test::ShippedRobot fetch = test::loadShippedRobot("fetch");
    int movable = 0, continuous = 0;
    for (const auto &j : fetch.model.joints())
    {
        movable += j.movable();
        continuous += j.type == Joint::Type::Continuous;
    }
    EXPECT_EQ(movable, 8);
    EXPECT_EQ(continuous, 3);
    EXPECT_EQ(fetch.srdf.planningGroup(fetch.model, "arm").size(), 7u);
    EXPECT_EQ(fetch.srdf.planningGroup(fetch.model, "arm_with_torso").size(), 8u);
    EXPECT_EQ(fetch.model
                  .joints()[static_cast<std::size_t>(
                      fetch.srdf.planningGroup(fetch.model, "arm_with_torso").jointIndices()[0])]
                  .name,
              "torso_lift_joint");
    for (const auto &l : fetch.model.links())
        EXPECT_EQ(l.shapes.size(), 1u) << l.name; // one box stand-in per link
}

TEST(FetchRobot, ForwardKinematicsMatchesHandComputedPoses)
{
    const RobotModel model = test::loadShippedRobot("fetch").model;
    const auto zero = fetchConfiguration(model, 0.0, {0, 0, 0, 0, 0, 0, 0});
    expectNear(linkPosition(model, zero, "shoulder_pan_link"), kFetchPan);
    expectNear(linkPosition(model, zero, "gripper_link"), kFetchLift + Eigen::Vector3d(kFetchReach, 0, 0));

    // Torso raised 0.3: everything above it moves up by 0.3.
    const auto raised = fetchConfiguration(model, 0.3, {0, 0, 0, 0, 0, 0, 0});
    expectNear(linkPosition(model, raised, "gripper_link"),
               kFetchLift + Eigen::Vector3d(kFetchReach, 0, 0.3));

    // Pan pi/2: the arm points along +y from the pan axis.
    const auto pan = fetchConfiguration(model, 0.0, {M_PI / 2, 0, 0, 0, 0, 0, 0});
    expectNear(linkPosition(model, pan, "gripper_link"),
               kFetchPan + Eigen::Vector3d(0, 0.117 + kFetchReach, 0.06));

    // Lift pi/2 about +y: the arm points straight down from the lift axis.
    const auto lift = fetchConfiguration(model, 0.0, {0, M_PI / 2, 0, 0, 0, 0, 0});
    expectNear(linkPosition(model, lift, "gripper_link"), kFetchLift + Eigen::Vector3d(0, 0, -kFetchReach));

    // Elbow flex pi/2: the forearm (0.197 + 0.1245 + 0.1385 + 0.16645) points down from the elbow.
    const auto elbow = fetchConfiguration(model, 0.0, {0, 0, 0, M_PI / 2, 0, 0, 0});
    const Eigen::Vector3d elbowAxis = kFetchLift + Eigen::Vector3d(0.219 + 0.133, 0, 0);
    expectNear(linkPosition(model, elbow, "gripper_link"), elbowAxis + Eigen::Vector3d(0, 0, -0.62645));

    // Rolls about the arm's own x axis leave a straight arm's gripper where it is.
    const auto roll = fetchConfiguration(model, 0.0, {0, 0, 1.0, 0, -2.0, 0, 3.0});
    expectNear(linkPosition(model, roll, "gripper_link"), kFetchLift + Eigen::Vector3d(kFetchReach, 0, 0));
}

// ---- Panda: the flange at zero is (0.088, 0, 0.926) facing down ----------------------------

namespace
{
    std::vector<double> pandaConfiguration(const RobotModel &model, const std::vector<double> &arm)
    {
        std::vector<double> q(model.joints().size(), 0.0);
        for (std::size_t i = 0; i < 7; ++i)
            q[static_cast<std::size_t>(model.jointIndex("panda_joint" + std::to_string(i + 1)))] = arm[i];
        return q;
    }
} // namespace

TEST(PandaRobot, ForwardKinematicsMatchesHandComputedPoses)
{
    const test::ShippedRobot panda = test::loadShippedRobot("panda");
    const RobotModel &model = panda.model;
    EXPECT_EQ(panda.srdf.planningGroup(model, "arm").size(), 7u);

    // Zero: shoulder 0.333 up, elbow 0.316 above it and 0.0825 forward, wrist 0.384 above the
    // elbow and back over the base axis; the flange 0.088 forward and 0.107 down.
    const auto zero = model.forwardKinematics(pandaConfiguration(model, {0, 0, 0, 0, 0, 0, 0}));
    const auto at = [&model](const std::vector<Eigen::Isometry3d> &poses, const std::string &link)
    { return poses[static_cast<std::size_t>(model.linkIndex(link))]; };
    expectNear(at(zero, "panda_link2").translation(), Eigen::Vector3d(0, 0, 0.333));
    expectNear(at(zero, "panda_link4").translation(), Eigen::Vector3d(0.0825, 0, 0.649));
    expectNear(at(zero, "panda_link5").translation(), Eigen::Vector3d(0, 0, 1.033));
    expectNear(at(zero, "panda_link8").translation(), Eigen::Vector3d(0.088, 0, 0.926));
    expectNear(at(zero, "panda_link8").linear() * Eigen::Vector3d::UnitZ(), -Eigen::Vector3d::UnitZ());

    // Joint 1 at pi/2 turns the whole arm about the base z axis.
    const auto turned = model.forwardKinematics(pandaConfiguration(model, {M_PI / 2, 0, 0, 0, 0, 0, 0}));
    expectNear(at(turned, "panda_link8").translation(), Eigen::Vector3d(0, 0.088, 0.926));

    // Joint 2 at pi/2 tips the arm forward about the shoulder: link2's z is base +y, and a
    // positive turn about +y takes the upper arm from +z to +x; the elbow's two 0.0825 offsets
    // (forward, then back) now cancel in z.
    const auto tipped = model.forwardKinematics(pandaConfiguration(model, {0, M_PI / 2, 0, 0, 0, 0, 0}));
    expectNear(at(tipped, "panda_link5").translation(),
               Eigen::Vector3d(0.316 + 0.384, 0, 0.333 - 0.0825 + 0.0825));

    // Joint 4 at -pi/2 folds the forearm: it points forward (+x) from the elbow, 0.384 long.
    const auto folded = model.forwardKinematics(pandaConfiguration(model, {0, 0, 0, -M_PI / 2, 0, 0, 0}));
    expectNear(at(folded, "panda_link5").translation(), Eigen::Vector3d(0.0825 + 0.384, 0, 0.649 + 0.0825));
}
