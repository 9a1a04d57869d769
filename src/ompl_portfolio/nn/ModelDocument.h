// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include "ompl_portfolio/core/Hash.h"
#include "ompl_portfolio/nn/RuntimeDataset.h"

#include <nlohmann/json.hpp>

#include <string>

namespace ompl_portfolio
{
    /// Checksum of a model document without its "fnv1a64" field (compact dump): any change to a
    /// value, not only to the weights, is detected, so a damaged file never loads as a wrong model.
    inline std::string modelDocumentChecksum(nlohmann::ordered_json document)
    {
        document.erase("fnv1a64");
        return toHex(fnv1a64(document.dump()));
    }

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
