// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_portfolio/nn/DefaultModel.h"

namespace ompl_portfolio
{
    // defaultModelText() is generated from the model file at build time (cmake/EmbedText.cmake).

    std::shared_ptr<const RuntimePredictor> defaultPredictor()
    {
        static const std::shared_ptr<const RuntimePredictor> predictor =
            predictorFromText(defaultModelText(), "the compiled-in default model");
        return predictor;
    }
} // namespace ompl_portfolio
