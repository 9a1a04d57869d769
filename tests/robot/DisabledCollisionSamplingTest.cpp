// SPDX-License-Identifier: BSD-3-Clause
#include "RobotFiles.h"

#include "ompl_portfolio/core/Error.h"
#include "ompl_portfolio/robot/DisabledCollisionSampling.h"

#include <gtest/gtest.h>

#include <set>

using namespace ompl_portfolio;
using namespace ompl_portfolio::robot;

namespace
{
    const std::string kBoxbot = std::string(OMPL_PORTFOLIO_SOURCE_DIR) + "/tests/data/robots/boxbot.urdf";
}

TEST(DisabledCollisionSampling, ClassifiesAdjacentDefaultAndNeverPairsReproducibly)
{
    const RobotModel robot = RobotModel::fromUrdfFile(kBoxbot);
    const auto pairs = sampleDisabledCollisions(robot, 2000, 7);
    EXPECT_EQ(pairs.size(), sampleDisabledCollisions(robot, 2000, 7).size());
    std::multiset<std::string> reasons;
    for (const auto &p : pairs)
        reasons.insert(p.reason);
    EXPECT_EQ(reasons.count("Adjacent"), 4u); // the chain base - link1 - ... - link4
    // link2 cannot fold down to the base (never); link3 and link4 can reach the base and link1.
    const auto has = [&](const std::string &a, const std::string &b)
    {
        for (const auto &p : pairs)
            if (p.link1 == a && p.link2 == b)
                return true;
        return false;
    };
    EXPECT_TRUE(has("base", "link1"));
    EXPECT_TRUE(has("base", "link2"));
    EXPECT_FALSE(has("base", "link3"));
    EXPECT_FALSE(has("link1", "link3"));
    EXPECT_FALSE(has("link1", "link4"));
    // With one sample nearly every pair looks never-colliding: the sample count matters.
    EXPECT_GT(sampleDisabledCollisions(robot, 1, 7).size(), pairs.size());
    EXPECT_THROW(sampleDisabledCollisions(robot, 0, 7), Error);
    EXPECT_EQ(disabledCollisionsXml({{"a", "b", "Never"}}),
              "  <disable_collisions link1=\"a\" link2=\"b\" reason=\"Never\"/>\n");
}

TEST(DisabledCollisionSampling, ShippedSrdfsHoldTheSampledPairs)
{
    // The command in each SRDF's comment: `srdf-pairs --samples 100000 --seed 1`.
    for (const std::string name : {"fetch", "panda"})
    {
        const test::ShippedRobot robot = test::loadShippedRobot(name);
        std::vector<std::pair<std::string, std::string>> sampled;
        for (const auto &p : sampleDisabledCollisions(robot.model, 100000, 1))
            sampled.emplace_back(p.link1, p.link2);
        EXPECT_EQ(robot.srdf.disabledCollisions, sampled) << name;
    }
}
