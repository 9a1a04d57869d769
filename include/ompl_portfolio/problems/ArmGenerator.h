// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include "ompl_portfolio/problems/ArmFamily.h"

#include <cstdint>
#include <string>
#include <vector>

namespace ompl_portfolio
{
    /// The scene families of ArmGenerator, after MotionBenchMaker's (sizes in docs/formats.md,
    /// section "Arm scene families"), plus the paper's house setting.
    const std::vector<std::string> &armSceneFamilies();

    /// The robots ArmGenerator knows: "fetch" and "panda" (data/robots/).
    const std::vector<std::string> &armGeneratorRobots();

    /// Parameters of ArmGenerator. Problem `index` uses robot `robots[index % robots.size()]` and
    /// scene family `scenes[(index / robots.size()) % scenes.size()]`, so any run of consecutive
    /// indices mixes them evenly.
    struct ArmGeneratorParameters
    {
        std::vector<std::string> robots{armGeneratorRobots()};
        std::vector<std::string> scenes{armSceneFamilies()};
        /// Share of starts and of goals (drawn independently) from inverse kinematics of an
        /// end-effector pose relative to an object (inside a shelf, above the table, into the
        /// box), as MotionBenchMaker makes them; the rest, and every start and goal of the house
        /// family (the paper's setting), are random collision-free configurations.
        double ikFraction{0.5};
        int configurationDraws{2000}; ///< random configurations tried for one collision-free one
        int sceneAttempts{8};         ///< scene draws tried for a valid start and goal

        /// Parses generator options (`generate --option KEY=VALUE`): robots=fetch,panda,
        /// scenes=table_pick,..., ik_fraction=0.5. Throws Error naming an unknown key or value.
        static ArmGeneratorParameters
        fromOptions(const std::vector<std::pair<std::string, std::string>> &options);
    };

    /// Deterministic generator of arm problems: problem `index` of `seed` is always the same
    /// bytes, independent of how many are generated (SplitMix64 per (seed, index)). A scene is
    /// drawn with MotionBenchMaker's variation (the whole scene shifted by up to +-0.1 m in x and
    /// y and turned about the robot's vertical axis within the family's yaw range, small objects
    /// moved on their own, clutter counts random); the start is a random collision-free
    /// configuration or an IK solution for a pose relative to an object, and so is the goal. When no valid
    /// start and goal are found in sceneAttempts scene draws, the last draw is kept (it labels as an invalid
    /// start or goal).
    class ArmGenerator
    {
    public:
        /// Throws Error for an unknown robot or scene family or a parameter out of range.
        explicit ArmGenerator(ArmGeneratorParameters parameters = {});
        ArmFamilyProblem generate(std::uint64_t seed, std::uint64_t index) const;

    private:
        ArmGeneratorParameters parameters_;
    };
} // namespace ompl_portfolio
