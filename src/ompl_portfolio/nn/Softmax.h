// SPDX-License-Identifier: BSD-3-Clause
#pragma once

// Classifier scores (private to the library): "lower is faster" is -log P(fastest).

#include <algorithm>
#include <cmath>

namespace ompl_portfolio
{
    /// scores[i] = -log softmax(logits)[i], computed stably (shifted by the largest logit).
    inline void negativeLogSoftmax(const float *logits, int count, double *scores)
    {
        const float top = *std::max_element(logits, logits + count);
        double sum = 0.0;
        for (int p = 0; p < count; ++p)
            sum += std::exp(static_cast<double>(logits[p] - top));
        for (int p = 0; p < count; ++p)
            scores[p] = -(static_cast<double>(logits[p] - top) - std::log(sum));
    }
} // namespace ompl_portfolio
