// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include "ompl_portfolio/core/Registry.h"
#include "ompl_portfolio/problems/Nav2dProblem.h"

#include <cstdint>
#include <functional>

namespace ompl_portfolio
{
    /// A problem family: problem `index` of a seeded sequence.
    using ProblemFamily = std::function<Nav2dProblem(std::uint64_t seed, std::uint64_t index)>;

    /// Registry of problem families by name; "nav2d" (Nav2dGenerator with default parameters)
    /// is registered on first use.
    Registry<ProblemFamily> &problemFamilies();
} // namespace ompl_portfolio
