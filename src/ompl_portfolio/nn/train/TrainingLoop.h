// SPDX-License-Identifier: BSD-3-Clause
#pragma once

// What every network trainer shares (private to the library): Adam, the standardised log-time
// targets, the loss, and the epoch loop with mini-batches, early stopping and held-out scoring.
// A trainer supplies only how its network runs forward and backward on a range of examples.

#include "ompl_portfolio/dataset/RuntimeDataset.h"
#include "ompl_portfolio/nn/train/FitOptions.h"

#include <nlohmann/json.hpp>
#include <Eigen/Core>

#include <cstddef>
#include <functional>
#include <vector>

namespace ompl_portfolio::training
{
    /// Adam (Kingma & Ba 2015) over one flat parameter vector.
    class Adam
    {
    public:
        Adam(std::size_t size, double learningRate);
        void step(std::vector<float> &parameters, const std::vector<float> &gradient);

    private:
        static constexpr double kBeta1 = 0.9, kBeta2 = 0.999, kEpsilon = 1e-8;
        double rate_;
        int t_{0};
        std::vector<float> m_, v_;
    };

    /// Per problem of the dataset: the standardised log mean time of each planner (fitted on the
    /// training split: log t = value * scale + offset) and the fastest planner.
    struct Targets
    {
        Eigen::MatrixXf standardised; ///< problems x planners
        Eigen::VectorXf offset, scale;
        std::vector<int> fastest;
    };
    Targets fitTargets(const RuntimeDataset &dataset, const std::vector<std::size_t> &train);

    /// Examples `indices[begin, end)` -> network outputs (rows = examples).
    using ForwardRange = std::function<Eigen::MatrixXf(const std::vector<std::size_t> &indices,
                                                       std::size_t begin, std::size_t end)>;
    /// The same plus backward: adds dLoss/dParameters into `gradient` for dLoss/dOutputs given
    /// by `outputGradient`.
    using BackwardRange =
        std::function<void(const std::vector<std::size_t> &indices, std::size_t begin, std::size_t end,
                           const std::function<Eigen::MatrixXf(const Eigen::MatrixXf &)> &outputGradient,
                           std::vector<float> &gradient)>;

    struct Outcome
    {
        std::vector<EpochReport> history;
        double bestValidationLoss{0.0};
        /// Scores ("lower is faster") of the test problems with the best parameters.
        std::vector<std::vector<double>> testScores;
        std::size_t examplesSeen{0};
        std::size_t trainExamples{0}; ///< training examples per epoch (problems plus augmented copies)
        double trainingSeconds{0.0}; ///< wall time of the optimisation steps only
    };

    /// Checks the options every trainer shares; throws Error.
    void checkFitOptions(const FitOptions &options);

    /// Adam on shuffled mini-batches of `split.train`, early stopping on the validation loss;
    /// leaves the best parameters in `parameters` and scores the test split with them.
    /// Deterministic given the options.
    Outcome fit(const RuntimeDataset &dataset, const DatasetSplit &split, const FitOptions &options,
                const Targets &targets, std::vector<float> &parameters, const ForwardRange &forward,
                const BackwardRange &backward);

    /// The model's "training" record: trainingRecord() plus the fit's settings and outcome. `dataset`
    /// and `split` are the labelled problems, not the augmented examples (Outcome::trainExamples).
    nlohmann::ordered_json fitRecord(const RuntimeDataset &dataset, const DatasetSplit &split,
                                     const FitOptions &options, const Outcome &outcome);
} // namespace ompl_portfolio::training
