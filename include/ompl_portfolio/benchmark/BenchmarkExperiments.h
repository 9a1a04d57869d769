// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include "ompl_portfolio/benchmark/BenchmarkRunner.h"
#include "ompl_portfolio/problems/Nav2dProblem.h"

namespace ompl_portfolio
{
    /// A nav2d problem as a benchmark experiment: its planning context (the same the labeller
    /// uses), its box scene, its validity-check counter, and the problem id as a property.
    BenchmarkExperiment nav2dExperiment(const Nav2dProblem &problem);
} // namespace ompl_portfolio
