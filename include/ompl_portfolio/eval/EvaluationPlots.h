// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include "ompl_portfolio/eval/PortfolioEvaluation.h"

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace ompl_portfolio
{
    /// One figure of the evaluation report.
    struct EvaluationPlot
    {
        std::string file;    ///< name inside the output directory, e.g. "winners.svg"
        std::string caption; ///< one sentence: what is drawn and how to read it
        std::string svg;     ///< the document
    };

    /// The report's figures, a deterministic function of the report (no measured time is drawn):
    ///  - predicted_vs_true_NAME.svg per regressor model: predicted against true mean time of every
    ///    held-out problem and planner, log-log, coloured by planner, with the diagonal;
    ///  - cumulative_runtime.svg: per Table I method, the solvable held-out problems sorted by the
    ///    true mean time of that method's pick (x), against the running total of those times (y,
    ///    log); each curve ends at the method's Table I total;
    ///  - winners.svg: per planner, how often it is fastest (labels) and how often each method
    ///    picks it, on the solvable held-out problems;
    ///  - problems.svg: illustrativeProblems() drawn, with true times and every method's pick;
    ///  - scene_families.svg (data of two or more scene families, e.g. arms): familyProblems()
    ///    drawn the same way.
    std::vector<EvaluationPlot> evaluationPlots(const EvaluationReport &report);

    /// The Table I row the problem drawings illustrate: the first GNN regressor, else the first
    /// GNN, else the first model; none without models.
    std::optional<std::size_t> illustratedMethod(const EvaluationReport &report);

    /// A solvable held-out problem chosen for the drawings (an index into table1.solvable).
    struct IllustrativeProblem
    {
        std::size_t solvable{0};
        bool right{false}; ///< the method's pick has the best true mean time
    };

    /// Up to `perKind` problems where Table I row `row` picks a fastest planner, those where a
    /// right pick saves most against the SBS first, then up to `perKind` where it is wrong, the
    /// largest regret (pick - best) first; ties by problem id.
    std::vector<IllustrativeProblem> illustrativeProblems(const EvaluationReport &report, std::size_t row,
                                                          std::size_t perKind = 2);

    /// One solvable held-out problem per scene family (selectionByFamily()'s order): the one where
    /// Table I row `row`'s pick and the SBS differ most in true mean time; ties by problem id.
    /// Empty for data of fewer than two scene families.
    std::vector<IllustrativeProblem> familyProblems(const EvaluationReport &report, std::size_t row);

    /// `name` as a file name part: letters, digits, '.', '-' and '_' kept, anything else '_'.
    std::string fileNamePart(const std::string &name);
} // namespace ompl_portfolio
