// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include "ompl_portfolio/dataset/RuntimeDataset.h"

#include <string>
#include <vector>

namespace ompl_portfolio
{
    /// The metrics every trained predictor stores about its test split, as a JSON object:
    /// test_problems, test_accuracy, test_selected_s (true time of the picks), test_oracle_s,
    /// sbs (lowest total on the training split), test_sbs_s, test_gap_closed and, for
    /// time-valued scores, test_spearman per planner. `scores[k]` belongs to problem
    /// `split.test[k]`, lower is faster.
    std::string heldOutMetricsJson(const RuntimeDataset &dataset, const DatasetSplit &split,
                                   const std::vector<std::vector<double>> &scores, bool scoresAreTimes);
} // namespace ompl_portfolio
