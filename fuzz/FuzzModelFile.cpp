// SPDX-License-Identifier: BSD-3-Clause
// Model files of every kind (gnn, fc, trees, ensemble: the kind dispatch of predict, explain and
// evaluate), then one prediction on a fixed problem, which must be finite.
#include "FuzzTarget.h"

#include "ompl_portfolio/nn/RuntimePredictor.h"
#include "ompl_portfolio/problems/Nav2dGenerator.h"

#include <cmath>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    static const ompl_portfolio::Scene scene = ompl_portfolio::Nav2dGenerator().generate(1, 0).scene();
    const std::string text(reinterpret_cast<const char *>(data), size);
    ompl_portfolio::fuzz::expectCleanRejection(
        [&]
        {
            const auto predictor = ompl_portfolio::predictorFromText(text, "fuzz.json");
            for (double score : predictor->predict(scene))
                if (!std::isfinite(score)) // accepted garbage, not a crash
                    throw ompl_portfolio::Error("fuzz.json: non-finite score");
        },
        "fuzz.json");
    return 0;
}
