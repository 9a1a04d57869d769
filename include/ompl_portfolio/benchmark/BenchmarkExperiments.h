// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include "ompl_portfolio/benchmark/BenchmarkConfig.h"
#include "ompl_portfolio/benchmark/BenchmarkRunner.h"
#include "ompl_portfolio/problems/Problem.h"

namespace ompl_portfolio
{
    /// A nav2d problem as a benchmark experiment: its planning context (the same the labeller
    /// uses), its box scene, its validity-check counter, and the problem id as a property.
    BenchmarkExperiment problemExperiment(const Problem &problem);

    /// The experiments a configuration describes: each selected problem of its problem file,
    /// its MoveIt arm problem (armProblemFromMoveIt, as a problem of a problem file), or its mesh
    /// problem; with its goal threshold, objective and context parameters applied.
    /// Throws Error "config:LINE: ..." for an unknown context parameter or value, a selection
    /// outside the problem file, an unknown problem id.
    std::vector<BenchmarkExperiment> experimentsOf(const BenchmarkConfig &config);

    /// The configuration's planners, parameters tagged with their lines.
    std::vector<PlannerInstance> plannerInstancesOf(const BenchmarkConfig &config);

    BenchmarkLimits limitsOf(const BenchmarkConfig &config);
} // namespace ompl_portfolio
