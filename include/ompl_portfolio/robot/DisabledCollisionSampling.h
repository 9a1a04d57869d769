// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include "ompl_portfolio/robot/RobotModel.h"

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace ompl_portfolio::robot
{
    /// A link pair whose collisions need not be checked, with MoveIt's reason words.
    struct DisabledCollision
    {
        std::string link1, link2;
        std::string reason; ///< "Adjacent", "Default", "Always" or "Never"
    };

    /// The link pairs an SRDF may disable, found as MoveIt's setup assistant finds them: adjacent
    /// links ("Adjacent"); pairs in collision at the default configuration ("Default"); pairs in
    /// collision in every one of `samples` uniform random configurations ("Always"); pairs in
    /// collision in none of them ("Never"). Continuous joints are sampled in [-pi, pi); the
    /// configurations come from SplitMix64(`seed`), so a run is reproducible. Pairs of links
    /// that no moving joint separates are left out (RobotCollisionChecker never tests them).
    /// Sorted by reason in that order, then by link index.
    std::vector<DisabledCollision> sampleDisabledCollisions(const RobotModel &model, std::size_t samples,
                                                            std::uint64_t seed);

    /// The pairs as SRDF elements, one `<disable_collisions link1= link2= reason=/>` per line.
    std::string disabledCollisionsXml(const std::vector<DisabledCollision> &pairs);
} // namespace ompl_portfolio::robot
