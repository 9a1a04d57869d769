// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include "ompl_portfolio/dataset/RuntimeDataset.h"
#include "ompl_portfolio/nn/TreeModel.h"

#include <cstdint>

namespace ompl_portfolio
{
    /// Gradient-boosted trees (XGBoost) setup for the classical baseline.
    struct TreeOptions
    {
        int rounds{300};
        int maxDepth{4};
        double learningRate{0.05};
        double subsample{0.8};
        std::uint64_t seed{1};
        std::uint64_t splitSeed{kDefaultSplitSeed};
        double testFraction{kDefaultTestFraction};
        double validationFraction{kDefaultValidationFraction};
    };

    /// Train the tree baseline: per planner, XGBoost boosting of the log mean time on the
    /// hand-made features of the training split; the held-out (test split) metrics are stored in
    /// the model. Throws Error for an empty dataset or options out of range.
    TreeModel trainTrees(const RuntimeDataset &dataset, const TreeOptions &options);
} // namespace ompl_portfolio
