// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include "ompl_portfolio/problems/Problem.h"

#include <cstddef>
#include <map>
#include <string>
#include <vector>

namespace ompl_portfolio
{
    /// What a probe run found for one problem.
    struct ProbeOutcome
    {
        bool solved{false};
        std::string planner; ///< the planner that solved it ("" when none did)
        double seconds{0.0}; ///< its wall time
    };

    /// The probe of MotionBenchMaker-style data sets (keep only problems some planner solves
    /// within a generous limit): one seeded run (executeRun, run index 0) of each planner in
    /// turn, until one finds an exact solution within `timeoutSeconds`. Throws Error for an
    /// unknown planner name or a limit that is not positive.
    ProbeOutcome probeProblem(const Problem &problem, const std::vector<std::string> &planners,
                              double timeoutSeconds);

    /// Kept and discarded counts of a probe, by group (e.g. scene family).
    struct ProbeTally
    {
        std::size_t kept{0};
        std::size_t discarded{0};
        double discardedFraction() const
        {
            return kept + discarded ? static_cast<double>(discarded) / static_cast<double>(kept + discarded)
                                    : 0.0;
        }
    };

    /// The group a problem line belongs to for a probe's report: its `generator.scene` (arm
    /// problems), else its family.
    std::string probeGroupOf(const Problem &problem);

    /// Tallies as one line per group, "GROUP: kept K, discarded D (P %)", sorted by group.
    std::string formatProbeTallies(const std::map<std::string, ProbeTally> &tallies);
} // namespace ompl_portfolio
