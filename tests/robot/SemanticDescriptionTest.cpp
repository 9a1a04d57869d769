// SPDX-License-Identifier: BSD-3-Clause
#include "RobotFiles.h"

#include "ompl_portfolio/core/Error.h"
#include "ompl_portfolio/robot/SemanticDescription.h"

#include <gtest/gtest.h>

using namespace ompl_portfolio;
using namespace ompl_portfolio::robot;

namespace
{
    std::string messageOf(const std::string &srdf, const RobotModel &model)
    {
        try
        {
            SemanticDescription::fromString(srdf, "x.srdf", model);
        }
        catch (const Error &e)
        {
            return e.what();
        }
        return "(no error)";
    }
} // namespace

TEST(SemanticDescription, ReadsGroupsStatesAndDisabledPairs)
{
    const test::ShippedRobot fetch = test::loadShippedRobot("fetch");
    ASSERT_EQ(fetch.srdf.groups.size(), 2u);
    EXPECT_EQ(fetch.srdf.groups[0].joints,
              (std::vector<std::string>{"shoulder_pan_joint", "shoulder_lift_joint", "upperarm_roll_joint",
                                        "elbow_flex_joint", "forearm_roll_joint", "wrist_flex_joint",
                                        "wrist_roll_joint"}));
    // srdf-pairs' output (9 adjacent + 17 never colliding), written into the file.
    EXPECT_EQ(fetch.srdf.disabledCollisions.size(), 26u);
    EXPECT_EQ(fetch.srdf.disabledCollisions[9],
              std::make_pair(std::string("base_link"), std::string("shoulder_pan_link")));
    const auto tucked = fetch.srdf.configuration(fetch.model, "tucked", fetch.model.defaultConfiguration());
    EXPECT_DOUBLE_EQ(tucked[static_cast<std::size_t>(fetch.model.jointIndex("torso_lift_joint"))], 0.1);
    EXPECT_DOUBLE_EQ(tucked[static_cast<std::size_t>(fetch.model.jointIndex("elbow_flex_joint"))], 1.72);
    EXPECT_THROW(fetch.srdf.configuration(fetch.model, "no_state", fetch.model.defaultConfiguration()),
                 Error);
    EXPECT_THROW(fetch.srdf.planningGroup(fetch.model, "no_group"), Error);

    // Explicit joint lists keep their order and drop fixed joints.
    const auto srdf = SemanticDescription::fromString(R"(<robot name="fetch_arm">
      <group name="wrist"><joint name="wrist_roll_joint"/><joint name="wrist_flex_joint"/><joint name="gripper_axis"/></group>
      <virtual_joint name="world" type="fixed" parent_frame="world" child_link="base_link"/>
    </robot>)",
                                                      "inline.srdf", fetch.model);
    EXPECT_EQ(srdf.groups.at(0).joints, (std::vector<std::string>{"wrist_roll_joint", "wrist_flex_joint"}));
    ASSERT_TRUE(srdf.virtualJoint.has_value());
    EXPECT_EQ(srdf.virtualJoint->name, "world");
    EXPECT_EQ(srdf.virtualJoint->type, SemanticDescription::VirtualJoint::Type::Fixed);
    EXPECT_EQ(srdf.virtualJoint->parentFrame, "world");
    EXPECT_EQ(srdf.virtualJoint->childLink, "base_link");
    EXPECT_FALSE(fetch.srdf.virtualJoint.has_value()); // the shipped robots have none
}

TEST(SemanticDescription, AJointNamedTwiceInAGroupIsOneJointAsInMoveIt)
{
    // Found by fuzz_srdf: the same chain twice in one group was accepted here and then refused
    // by PlanningGroup with a message naming the URDF, not the SRDF. MoveIt collects a group's
    // joints into a set, so overlapping chains and a <joint> already in a chain are one joint.
    const test::ShippedRobot panda = test::loadShippedRobot("panda");
    const auto srdf = SemanticDescription::fromString(R"(<robot name="panda_arm">
      <group name="twice"><chain base_link="panda_link0" tip_link="panda_link8"/><chain base_link="panda_link0" tip_link="panda_link8"/></group>
      <group name="overlap"><chain base_link="panda_link0" tip_link="panda_link4"/><chain base_link="panda_link2" tip_link="panda_link8"/><joint name="panda_joint1"/></group>
    </robot>)",
                                                      "twice.srdf", panda.model);
    const std::vector<std::string> arm = panda.srdf.groups.at(0).joints;
    ASSERT_EQ(arm.size(), 7u);
    for (const auto &group : srdf.groups)
    {
        EXPECT_EQ(group.joints, arm) << group.name;
        EXPECT_EQ(srdf.planningGroup(panda.model, group.name).size(), 7u) << group.name;
    }
}

TEST(SemanticDescription, ReadsVirtualJointTypesAsSrdfdomDoes)
{
    const RobotModel model = test::loadShippedRobot("fetch").model;
    const auto typeOf = [&](const std::string &type)
    {
        return SemanticDescription::fromString(
                   "<robot><virtual_joint name='v' type='" + type +
                       "' parent_frame='odom_combined' child_link='base_link'/></robot>",
                   "x.srdf", model)
            .virtualJoint->type;
    };
    using Type = SemanticDescription::VirtualJoint::Type;
    EXPECT_EQ(typeOf("fixed"), Type::Fixed);
    EXPECT_EQ(typeOf("planar"), Type::Planar);
    EXPECT_EQ(typeOf("floating"), Type::Floating);
    EXPECT_EQ(typeOf(" Floating "), Type::Floating); // trimmed, any case
    EXPECT_EQ(typeOf("PLANAR"), Type::Planar);
}

TEST(SemanticDescription, MalformedFilesNameFileLineAndElement)
{
    const RobotModel model = test::loadShippedRobot("fetch").model;
    EXPECT_EQ(messageOf("<robot><group name='a'>", model).rfind("x.srdf:1: malformed SRDF", 0), 0u);
    EXPECT_EQ(messageOf("<robt/>", model), "x.srdf:1: malformed SRDF: root element is not <robot>");
    EXPECT_EQ(messageOf("<robot>\n<disable_collisions link1='base_link' link2='nope'/></robot>", model),
              "x.srdf:2: <disable_collisions>: link 'nope' not in robot 'fetch_arm'");
    EXPECT_EQ(messageOf("<robot>\n<disable_collisions link1='base_link'/></robot>", model),
              "x.srdf:2: <disable_collisions> missing attribute 'link2'");
    EXPECT_EQ(
        messageOf(
            "<robot><group name='g'>\n<chain base_link='gripper_link' tip_link='base_link'/></group></robot>",
            model),
        "x.srdf:2: <chain>: link 'base_link' does not descend from 'gripper_link'");
    EXPECT_EQ(messageOf("<robot><group name='g'>\n<joint name='elbow'/></group></robot>", model),
              "x.srdf:2: <joint>: joint 'elbow' not in robot 'fetch_arm'");
    EXPECT_EQ(messageOf("<robot><group name='g'>\n<link name='base_link'/></group></robot>", model),
              "x.srdf:2: <group> 'g': <link> is not yet supported (use <chain> or <joint>)");
    EXPECT_EQ(messageOf("<robot><group name='g'><joint name='elbow_flex_joint'/></group>\n<group_state "
                        "name='s' group='g'>"
                        "<joint name='elbow_flex_joint' value='abc'/></group_state></robot>",
                        model),
              "x.srdf:2: <joint> 'elbow_flex_joint': value 'abc' is not a number");
    EXPECT_EQ(messageOf("<robot><group_state name='s' group='g'/></robot>", model),
              "x.srdf: <group_state> 's': unknown group 'g'");

    // Virtual joints: srdfdom would log an unknown type and assume fixed; here it is an error.
    const auto virtualJoint = [&](const std::string &attributes, const std::string &more = "")
    { return messageOf("<robot>\n<virtual_joint " + attributes + "/>" + more + "</robot>", model); };
    EXPECT_EQ(virtualJoint("name='v' type='revolute' parent_frame='world' child_link='base_link'"),
              "x.srdf:2: <virtual_joint> 'v': unknown type 'revolute' (known: fixed, planar, floating)");
    EXPECT_EQ(virtualJoint("name='v' parent_frame='world' child_link='base_link'"),
              "x.srdf:2: <virtual_joint> missing attribute 'type'");
    EXPECT_EQ(virtualJoint("name='v' type='fixed' child_link='base_link'"),
              "x.srdf:2: <virtual_joint> missing attribute 'parent_frame'");
    EXPECT_EQ(virtualJoint("name='v' type='fixed' parent_frame='world' child_link='nope'"),
              "x.srdf:2: <virtual_joint>: link 'nope' not in robot 'fetch_arm'");
    EXPECT_EQ(
        virtualJoint("name='v' type='fixed' parent_frame='world' child_link='gripper_link'"),
        "x.srdf:2: <virtual_joint> 'v': child_link 'gripper_link' is not the root link 'base_link' of robot "
        "'fetch_arm'");
    EXPECT_EQ(
        virtualJoint("name='v' type='fixed' parent_frame='gripper_link' child_link='base_link'"),
        "x.srdf:2: <virtual_joint> 'v': parent_frame 'gripper_link' is a link of robot 'fetch_arm' (the "
        "parent is a frame outside the robot)");
    EXPECT_EQ(
        virtualJoint("name='v' type='fixed' parent_frame='world' child_link='base_link'",
                     "\n<virtual_joint name='w' type='fixed' parent_frame='map' child_link='base_link'/>"),
        "x.srdf:3: <virtual_joint> 'w': a second virtual joint (the root link has one parent: 'v')");
    try
    {
        SemanticDescription::fromFile("/nonexistent/x.srdf", model);
        FAIL();
    }
    catch (const Error &e)
    {
        EXPECT_STREQ(e.what(), "/nonexistent/x.srdf: cannot open SRDF file");
    }
}
