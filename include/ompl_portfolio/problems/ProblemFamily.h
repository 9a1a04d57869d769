// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include "ompl_portfolio/core/Registry.h"
#include "ompl_portfolio/problems/Problem.h"

#include <cstdint>
#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace ompl_portfolio
{
    /// A registered problem family: how to read its problem lines and, if it has one, its
    /// seeded generator.
    struct ProblemFamily
    {
        /// Reads one line whose `family` field names this family; throws Error naming the field.
        std::function<ProblemPtr(const std::string &line)> read;
        /// Problem `index` of the sequence of `seed`: always the same bytes, independent of how
        /// many are generated. Empty for a family without a generator.
        std::function<ProblemPtr(std::uint64_t seed, std::uint64_t index)> generate;
        /// A generator of this family with options (`generate --option KEY=VALUE`), e.g. the
        /// robots and scene families of "arm"; throws Error naming an unknown option. Empty for a
        /// family whose generator takes none.
        std::function<std::function<ProblemPtr(std::uint64_t seed, std::uint64_t index)>(
            const std::vector<std::pair<std::string, std::string>> &options)>
            configure;
    };

    /// Registry of problem families by name; "nav2d" (Nav2dGenerator with default parameters),
    /// "rigid-body" (RigidBodyBoxGenerator) and "arm" (ArmGenerator) are registered on first use.
    Registry<ProblemFamily> &problemFamilies();

    /// A problem line of any registered family: field `family` picks the reader. Throws Error
    /// naming the field, or the unknown family and the known ones.
    ProblemPtr problemFromLine(const std::string &line);
} // namespace ompl_portfolio
