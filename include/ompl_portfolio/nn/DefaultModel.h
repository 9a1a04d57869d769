// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include "ompl_portfolio/nn/RuntimePredictor.h"

#include <memory>
#include <string>

namespace ompl_portfolio
{
    /// Text of the model compiled into the library (models/nav2d_gnn_regress.json at build
    /// time), so a PortfolioPlanner needs no model path and no installed data files.
    const std::string &defaultModelText();

    /// The compiled-in model, parsed once per process and shared (predictors are thread-safe).
    std::shared_ptr<const RuntimePredictor> defaultPredictor();
} // namespace ompl_portfolio
