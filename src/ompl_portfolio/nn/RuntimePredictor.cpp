// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_portfolio/nn/RuntimePredictor.h"

#include "ompl_portfolio/baselines/TreeModel.h"
#include "ompl_portfolio/core/Error.h"
#include "ompl_portfolio/core/FileIO.h"
#include "ompl_portfolio/nn/EnsembleModel.h"
#include "ompl_portfolio/nn/FcModel.h"
#include "ompl_portfolio/nn/GnnModel.h"
#include "ompl_portfolio/nn/PredictionTask.h"

#include "../core/JsonNesting.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <numeric>

namespace ompl_portfolio
{
    const char *toString(PredictionTask task)
    {
        return task == PredictionTask::Classify ? "classify" : "regress";
    }

    PredictionTask predictionTaskFromString(const std::string &name)
    {
        if (name == "classify")
            return PredictionTask::Classify;
        if (name == "regress")
            return PredictionTask::Regress;
        throw Error("unknown task '" + name + "' (known: classify, regress)");
    }

    std::vector<std::size_t> rankingOf(const std::vector<double> &scores)
    {
        std::vector<std::size_t> order(scores.size());
        std::iota(order.begin(), order.end(), 0);
        // NaN (a broken model) ranks last; plain < would not be a strict weak ordering.
        std::stable_sort(order.begin(), order.end(),
                         [&](std::size_t a, std::size_t b)
                         { return std::isnan(scores[b]) ? !std::isnan(scores[a]) : scores[a] < scores[b]; });
        return order;
    }

    double predictedValue(double score, bool predictsTime)
    {
        return predictsTime ? std::exp(score) : std::exp(-score);
    }

    std::vector<std::size_t> RuntimePredictor::ranking(const Scene &scene) const
    {
        return rankingOf(predict(scene));
    }

    std::unique_ptr<RuntimePredictor> loadPredictor(const std::string &path)
    {
        return predictorFromText(readFile(path, "model"), path);
    }

    std::unique_ptr<RuntimePredictor> predictorFromText(const std::string &text, const std::string &origin)
    {
        try
        {
            requireJsonNesting(text);
        }
        catch (const Error &e)
        {
            throw Error("model '" + origin + "': " + e.what());
        }
        std::string kind;
        try
        {
            const auto j = nlohmann::json::parse(text);
            if (j.is_object() && j.contains("kind") && j["kind"].is_string())
                kind = j["kind"].get<std::string>();
        }
        catch (const nlohmann::json::exception &)
        {
            // Reported below by the model reader, with its details.
        }
        if (kind == "trees")
            return std::make_unique<TreeModel>(TreeModel::fromText(text, origin));
        if (kind == "fc")
            return std::make_unique<FcModel>(FcModel::fromText(text, origin));
        if (kind == "ensemble")
            return std::make_unique<EnsembleModel>(EnsembleModel::fromText(text, origin));
        return std::make_unique<GnnModel>(GnnModel::fromText(text, origin));
    }
} // namespace ompl_portfolio
