// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include "ompl_portfolio/nn/GnnModel.h"
#include "ompl_portfolio/dataset/RuntimeDataset.h"
#include "ompl_portfolio/nn/train/FitOptions.h"

#include <vector>

namespace ompl_portfolio
{
    /// How to train an EdgeConv model (defaults: the compact regression model with mean
    /// aggregation and readout; the paper's sizes are {{512, 512}, {256, 256}} with a head of {512}).
    struct TrainOptions : FitOptions
    {
        GraphOptions graph{};
        std::vector<std::vector<int>> edgeConv{{64, 64}, {32, 32}};
        std::vector<int> head{64};
        /// Means, not the paper's sums: the sums' activations grow with k, the node count and
        /// the width, and the paper-size network does not train with them (README). Means gave
        /// the lower validation loss at both sizes.
        Aggregation aggregation{Aggregation::Mean};
        Readout readout{Readout::Mean};
        /// Per-problem inputs beside the graph, and the widths of their branch.
        GlobalFeatures globalFeatures{GlobalFeatures::None};
        std::vector<int> globalBranch{32};
    };

    struct TrainResult
    {
        GnnModel model;
        std::vector<EpochReport> history;
        DatasetSplit split;
        double seconds{0.0};
        double graphsPerSecond{0.0};
    };

    /// Train an EdgeConv model on the training split with Adam, keep the parameters of the
    /// best validation loss, and store the held-out (test split) metrics in the model.
    /// Deterministic given the options (single-threaded Eigen, seeded shuffling and init).
    TrainResult trainGnn(const RuntimeDataset &dataset, const TrainOptions &options);
} // namespace ompl_portfolio
