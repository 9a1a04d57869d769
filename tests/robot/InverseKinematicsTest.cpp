// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_portfolio/robot/InverseKinematics.h"

#include "ompl_portfolio/core/Error.h"
#include "robot/RobotFiles.h"

#include <gtest/gtest.h>

#include <cmath>

namespace
{
    using namespace ompl_portfolio;
    using namespace ompl_portfolio::robot;

    struct IkCase
    {
        const char *robot;
        const char *tip;
    };

    class InverseKinematicsTest : public ::testing::TestWithParam<IkCase>
    {
    };

    /// Poses of random configurations are reachable by construction; IK from random restarts (not
    /// from the configuration that made the pose) must find a configuration with the same tip pose.
    TEST_P(InverseKinematicsTest, ConvergesOnRandomReachablePoses)
    {
        const auto shipped = test::loadShippedRobot(GetParam().robot);
        const PlanningGroup group = shipped.srdf.planningGroup(shipped.model, "arm");
        const InverseKinematics ik(shipped.model, group, shipped.model.linkIndex(GetParam().tip));
        const std::vector<double> full = shipped.model.defaultConfiguration();
        SplitMix64 rng(42);
        const int poses = 40;
        int converged = 0;
        for (int i = 0; i < poses; ++i)
        {
            const std::vector<double> made = ik.randomGroupValues(rng);
            const Eigen::Isometry3d target = ik.tipPose(made, full);
            const auto solution = ik.solve(target, full, rng);
            if (!solution)
                continue;
            ++converged;
            const Eigen::Isometry3d reached = ik.tipPose(*solution, full);
            EXPECT_LT((reached.translation() - target.translation()).norm(), 1.1e-3);
            EXPECT_LT(Eigen::AngleAxisd(reached.linear() * target.linear().transpose()).angle(), 1.1e-2);
            for (std::size_t k = 0; k < solution->size(); ++k)
            {
                const Joint &joint = shipped.model.joints()[group.jointIndices()[k]];
                if (joint.type == Joint::Type::Continuous)
                {
                    EXPECT_GE((*solution)[k], -M_PI);
                    EXPECT_LT((*solution)[k], M_PI);
                }
                else
                {
                    EXPECT_GE((*solution)[k], joint.lower);
                    EXPECT_LE((*solution)[k], joint.upper);
                }
            }
        }
        // Seeded: the rate is a fixed outcome; 90 % is what a DLS solver with restarts must reach.
        EXPECT_GE(converged, poses * 9 / 10) << converged << " of " << poses;
    }

    TEST_P(InverseKinematicsTest, PositionOnlyAndAcceptCallback)
    {
        const auto shipped = test::loadShippedRobot(GetParam().robot);
        const PlanningGroup group = shipped.srdf.planningGroup(shipped.model, "arm");
        const InverseKinematics ik(shipped.model, group, shipped.model.linkIndex(GetParam().tip));
        const std::vector<double> full = shipped.model.defaultConfiguration();
        SplitMix64 rng(7);
        const Eigen::Isometry3d target = ik.tipPose(ik.randomGroupValues(rng), full);
        IkOptions options;
        options.orientation = false;
        const auto solution = ik.solve(target, full, rng, options);
        ASSERT_TRUE(solution);
        EXPECT_LT((ik.tipPose(*solution, full).translation() - target.translation()).norm(), 1.1e-3);
        // A callback that rejects everything makes every attempt fail.
        EXPECT_FALSE(
            ik.solve(target, full, rng, options, nullptr, [](const std::vector<double> &) { return false; }));
        // The seed is tried first: seeded with an exact solution, the answer is that solution.
        const auto again = ik.solve(target, full, rng, options, &*solution);
        ASSERT_TRUE(again);
        EXPECT_EQ(*again, *solution);
    }

    INSTANTIATE_TEST_SUITE_P(ShippedRobots, InverseKinematicsTest,
                             ::testing::Values(IkCase{"fetch", "gripper_link"},
                                               IkCase{"panda", "panda_link8"}),
                             [](const auto &info) { return std::string(info.param.robot); });

    TEST(InverseKinematics, RejectsATipNoGroupJointMoves)
    {
        const auto shipped = test::loadShippedRobot("fetch");
        const PlanningGroup group = shipped.srdf.planningGroup(shipped.model, "arm");
        EXPECT_THROW(InverseKinematics(shipped.model, group, shipped.model.linkIndex("base_link")), Error);
        const InverseKinematics ik(shipped.model, group, shipped.model.linkIndex("gripper_link"));
        SplitMix64 rng(1);
        EXPECT_THROW(ik.solve(Eigen::Isometry3d::Identity(), {0.0}, rng), Error);
    }
} // namespace
