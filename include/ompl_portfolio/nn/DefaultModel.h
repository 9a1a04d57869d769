// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include "ompl_portfolio/nn/RuntimePredictor.h"

#include <memory>
#include <string>
#include <vector>

namespace ompl_portfolio
{
    /// Text of the model compiled into the library (models/nav2d_gnn_regress.json at build
    /// time), so a PortfolioPlanner needs no model path and no installed data files.
    const std::string &defaultModelText();

    /// The compiled-in model, parsed once per process and shared (predictors are thread-safe).
    std::shared_ptr<const RuntimePredictor> defaultPredictor();

    /// A further model compiled in beside the default (CMake OMPL_PORTFOLIO_COMPILED_MODELS,
    /// e.g. an arm model); each has an applicability record, checked when CMake configures.
    struct CompiledModel
    {
        std::string fileName;           ///< the model file's name, e.g. "arm_gnn_regress.json"
        const std::string &(*text)();   ///< its bytes, joined at first call
    };

    /// The further compiled-in models in the order CMake was given them; empty by default.
    const std::vector<CompiledModel> &compiledModels();
} // namespace ompl_portfolio
