// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include "ompl_portfolio/problems/Nav2dProblem.h"

#include <cstdint>

namespace ompl_portfolio
{
    /// Parameters of the paper's 2D narrow-gap family. The paper fixes the workspace, the start
    /// and goal rows, 1-3 full-height vertical barriers with one gap each and a few uncontrolled
    /// (possibly infeasible) placements; it leaves sizes open. The defaults below are ours,
    /// chosen so that planner choice matters (README, "The nav2d data set").
    struct Nav2dParameters
    {
        double workspace{0.9};    ///< block centre in [0, workspace]^2
        double robotWidth{0.10};  ///< block length (local x)
        double robotHeight{0.03}; ///< block thickness (local y)
        int minBarriers{1};
        int maxBarriers{3};
        double barrierThicknessMin{0.02};
        double barrierThicknessMax{0.05};
        double gapWidthMin{0.04}; ///< controlled gaps: always wider than robotHeight
        double gapWidthMax{0.12};
        /// Barrier centres are drawn in [barrierXMargin, workspace - barrierXMargin].
        double barrierXMargin{0.1};
        /// Controlled placements keep barrier centres this far apart, so the block can turn
        /// between two barriers (its diagonal plus both half thicknesses plus slack).
        double minBarrierSpacing{0.16};
        /// Fraction of problems whose barriers are placed without the spacing rule and whose
        /// gaps are drawn from [uncontrolledGapWidthMin, gapWidthMax]: some are infeasible.
        double uncontrolledFraction{0.05};
        double uncontrolledGapWidthMin{0.02};
    };

    /// Deterministic generator: problem `index` of seed `seed` is always the same bytes, and
    /// does not depend on how many problems are generated.
    class Nav2dGenerator
    {
    public:
        explicit Nav2dGenerator(Nav2dParameters parameters = {});

        Nav2dProblem generate(std::uint64_t seed, std::uint64_t index) const;

        const Nav2dParameters &parameters() const { return parameters_; }

    private:
        Nav2dParameters parameters_;
    };
} // namespace ompl_portfolio
