// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_portfolio/nn/RuntimePredictor.h"

#include "ompl_portfolio/core/Error.h"
#include "ompl_portfolio/core/FileIO.h"
#include "ompl_portfolio/nn/EnsembleModel.h"
#include "ompl_portfolio/nn/FcModel.h"
#include "ompl_portfolio/nn/GnnModel.h"
#include "ompl_portfolio/nn/PredictionTask.h"
#include "ompl_portfolio/nn/TreeModel.h"
#include "ModelDocument.h"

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
        return predictorFromDocument(parseModelDocument(text, origin));
    }

    std::unique_ptr<RuntimePredictor> predictorFromDocument(const ModelDocument &document)
    {
        const std::string kind = ModelReader(document.origin).string(document.json, "kind");
        if (kind == "gnn")
            return std::make_unique<GnnModel>(GnnModel::fromDocument(document));
        if (kind == "trees")
            return std::make_unique<TreeModel>(TreeModel::fromDocument(document));
        if (kind == "fc")
            return std::make_unique<FcModel>(FcModel::fromDocument(document));
        if (kind == "ensemble")
            return std::make_unique<EnsembleModel>(EnsembleModel::fromDocument(document));
        ModelReader(document.origin).fail("unknown kind '" + kind + "' (known: ensemble, fc, gnn, trees)");
    }
} // namespace ompl_portfolio
