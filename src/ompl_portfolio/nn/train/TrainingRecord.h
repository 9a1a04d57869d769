// SPDX-License-Identifier: BSD-3-Clause
#pragma once

// The part of a model's "training" record every trainer writes alike (private to the tools
// library).

#include "ompl_portfolio/dataset/RuntimeDataset.h"

#include <nlohmann/json.hpp>

#include <cstdint>

namespace ompl_portfolio
{
    /// The part of a model's "training" record every predictor shares: which data, which split.
    inline nlohmann::ordered_json trainingRecord(const RuntimeDataset &dataset, const DatasetSplit &split,
                                                 std::uint64_t splitSeed, double testFraction,
                                                 double validationFraction)
    {
        nlohmann::ordered_json training;
        training["data_fingerprint"] = dataset.fingerprint;
        training["problems"] = dataset.problems.size();
        training["timeout_s"] = dataset.timeoutSeconds;
        training["split_seed"] = splitSeed;
        training["test_fraction"] = testFraction;
        training["validation_fraction"] = validationFraction;
        training["train_problems"] = split.train.size();
        training["validation_problems"] = split.validation.size();
        return training;
    }
} // namespace ompl_portfolio
