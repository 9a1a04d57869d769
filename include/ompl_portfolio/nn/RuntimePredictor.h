// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include "ompl_portfolio/scene/Scene.h"

#include <memory>
#include <string>
#include <vector>

namespace ompl_portfolio
{
    /// Predicts, for a scene, how the planners of a portfolio will do. Scores are "lower is
    /// faster": predicted log mean seconds for a regressor, -log P(fastest) for a classifier.
    /// Implementations are thread-safe for concurrent predict() calls.
    class RuntimePredictor
    {
    public:
        virtual ~RuntimePredictor() = default;

        /// Planner names in score order.
        virtual const std::vector<std::string> &planners() const = 0;
        /// True if scores are log seconds (comparable across problems), false for classifiers.
        virtual bool predictsTime() const = 0;
        /// One score per planner; throws Error if the scene does not fit the predictor.
        virtual std::vector<double> predict(const Scene &scene) const = 0;

        /// Planner indices, best first.
        std::vector<std::size_t> ranking(const Scene &scene) const;

        /// The planner to use when a scene cannot be predicted: the single best planner on the
        /// model's training data if the model records it, else the first planner.
        virtual std::string singleBestPlanner() const { return planners().front(); }
    };

    /// Indices of `scores` from lowest (fastest) to highest; ties keep planner order.
    std::vector<std::size_t> rankingOf(const std::vector<double> &scores);

    /// A score in the unit a user reads: predicted seconds exp(score) if `predictsTime`, else
    /// the classifier's probability of the planner being fastest, exp(-score).
    double predictedValue(double score, bool predictsTime);

    /// Load any model file (`kind` gnn, trees, fc or ensemble); throws Error naming the file.
    std::unique_ptr<RuntimePredictor> loadPredictor(const std::string &path);
    /// The same for a model file's text; `origin` names it in errors.
    std::unique_ptr<RuntimePredictor> predictorFromText(const std::string &text, const std::string &origin);
} // namespace ompl_portfolio
