// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <cstddef>

namespace ompl_portfolio
{
    /// A weight matrix (rows x cols, column-major) or bias (rows x 1) inside a network's flat
    /// parameter vector.
    struct ParameterBlock
    {
        std::size_t offset;
        int rows, cols;
    };

    /// A fully-connected layer y = W x + b: W is outputs x inputs.
    struct DenseLayer
    {
        ParameterBlock weight, bias;
    };

    /// SELU (Klambauer et al. 2017), the activation of every network in this project.
    inline constexpr float kSeluLambda = 1.0507009873554805f;
    inline constexpr float kSeluAlpha = 1.6732632423543772f;
} // namespace ompl_portfolio
