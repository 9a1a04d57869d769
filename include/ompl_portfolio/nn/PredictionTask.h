// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <string>

namespace ompl_portfolio
{
    /// What a learned predictor's outputs mean.
    enum class PredictionTask
    {
        Classify, ///< softmax over planners: which is fastest
        Regress   ///< per planner, log of the mean time in seconds
    };
    const char *toString(PredictionTask task);
    /// Inverse of toString; throws Error for an unknown name.
    PredictionTask predictionTaskFromString(const std::string &name);
} // namespace ompl_portfolio
