// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include "ompl_portfolio/nn/Applicability.h"

#include <cstddef>
#include <string>

namespace ompl_portfolio
{
    struct RuntimeDataset;
    struct DatasetSplit;
    class LabelDatabase;

    /// The record of a model trained on `dataset` with `split`: features of the training
    /// problems (ranges, mean, covariance), the threshold from the validation problems, the
    /// label range from the training problems and the dataset's timeout. Throws Error if a side
    /// of the split is empty.
    Applicability calibrateApplicability(const RuntimeDataset &dataset, const DatasetSplit &split,
                                         const std::string &stateSpace = "SE2");

    /// What calibrateModel() did.
    struct Calibration
    {
        /// The model document with its new `applicability` section.
        std::string modelText;
        Applicability record;
        /// Held-out (test split) problems, and how many of them the record puts outside: for the
        /// report only, the threshold is chosen on the validation split.
        std::size_t testProblems{0}, testOutside{0};
    };

    /// Adds an applicability record to a trained model (any kind) without touching its weights:
    /// reloads the model's training data from `db` (its planners; the data fingerprint must match
    /// the model's training record), re-makes the model's split (its seed and fractions) and
    /// calibrates on it. An empty `stateSpace` is the training problems' own (stateSpaceName()).
    /// Throws Error naming the model or the database.
    Calibration calibrateModel(const std::string &modelText, const std::string &origin,
                               const LabelDatabase &db, const std::string &stateSpace = "");
} // namespace ompl_portfolio
