// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include "ompl_portfolio/nn/FcModel.h"
#include "ompl_portfolio/dataset/RuntimeDataset.h"
#include "ompl_portfolio/nn/train/FitOptions.h"

#include <vector>

namespace ompl_portfolio
{
    /// How to train the fully-connected occupancy-grid baseline (defaults: the paper's layer
    /// sizes on a 32 x 32 grid with 4 x 4 samples per cell; see GridOptions).
    struct FcTrainOptions : FitOptions
    {
        GridOptions grid;
        std::vector<int> gridBranch{512, 256};
        std::vector<int> poseBranch{100, 50};
        std::vector<int> trunk{400, 200};
    };

    struct FcTrainResult
    {
        FcModel model;
        std::vector<EpochReport> history;
        DatasetSplit split;
        double seconds{0.0};
        double examplesPerSecond{0.0};
    };

    /// Train the baseline with the same loop, loss, split and held-out metrics as trainGnn(),
    /// so the two compare directly. Deterministic given the options.
    FcTrainResult trainFc(const RuntimeDataset &dataset, const FcTrainOptions &options);
} // namespace ompl_portfolio
