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

    /// The "sbs" entry of a model's held-out metrics if it names one of its planners, else the
    /// first planner.
    inline std::string singleBestFromMetrics(const std::string &metricsJson,
                                             const std::vector<std::string> &planners)
    {
        const auto metrics = nlohmann::json::parse(metricsJson, nullptr, false);
        if (metrics.is_object() && metrics.contains("sbs") && metrics["sbs"].is_string())
        {
            const std::string name = metrics["sbs"].get<std::string>();
            for (const std::string &planner : planners)
                if (planner == name)
                    return name;
        }
        return planners.front();
    }
} // namespace ompl_portfolio
