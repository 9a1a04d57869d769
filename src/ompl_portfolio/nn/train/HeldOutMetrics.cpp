// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_portfolio/nn/train/HeldOutMetrics.h"

#include "ompl_portfolio/core/Error.h"
#include "ompl_portfolio/dataset/SelectionMetrics.h"

#include <nlohmann/json.hpp>

namespace ompl_portfolio
{
    std::string heldOutMetricsJson(const RuntimeDataset &dataset, const DatasetSplit &split,
                                   const std::vector<std::vector<double>> &scores, bool scoresAreTimes)
    {
        if (scores.size() != split.test.size())
            throw Error("held-out metrics: one score vector per test problem expected");
        nlohmann::ordered_json metrics = nlohmann::ordered_json::object();
        if (split.test.empty())
            return metrics.dump();
        const std::size_t planners = dataset.planners.size();
        std::vector<std::vector<double>> times;
        for (std::size_t i : split.test)
            times.push_back(dataset.problems[i].meanSeconds);
        const SelectionQuality quality = selectionQuality(scores, times);
        metrics["test_problems"] = split.test.size();
        metrics["test_accuracy"] = quality.accuracy;
        metrics["test_selected_s"] = quality.selectedSeconds;
        metrics["test_oracle_s"] = quality.oracleSeconds;

        // Single best solver: the planner with the lowest total on the training split.
        const std::size_t sbs = singleBestRanking(dataset, split.train).front();
        double sbsSeconds = 0.0;
        for (const auto &t : times)
            sbsSeconds += t[sbs];
        metrics["sbs"] = dataset.planners[sbs];
        metrics["test_sbs_s"] = sbsSeconds;
        if (const auto gap = gapClosed(sbsSeconds, quality.oracleSeconds, quality.selectedSeconds))
            metrics["test_gap_closed"] = *gap;
        if (scoresAreTimes)
        {
            nlohmann::ordered_json rho;
            for (std::size_t p = 0; p < planners; ++p)
            {
                std::vector<double> predicted, actual;
                for (std::size_t k = 0; k < scores.size(); ++k)
                {
                    predicted.push_back(scores[k][p]);
                    actual.push_back(times[k][p]);
                }
                rho[dataset.planners[p]] = spearman(predicted, actual);
            }
            metrics["test_spearman"] = rho;
        }
        return metrics.dump();
    }
} // namespace ompl_portfolio
