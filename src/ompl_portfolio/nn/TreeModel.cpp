// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_portfolio/nn/TreeModel.h"

#include "ompl_portfolio/core/Error.h"
#include "ompl_portfolio/core/FileIO.h"
#include "ompl_portfolio/graph/ProblemFeatures.h"
#include "ModelDocument.h"
#include "XgboostHandles.h"

#include <nlohmann/json.hpp>
#include <xgboost/c_api.h>

namespace ompl_portfolio
{
    using nlohmann::ordered_json;
    using xgboost::check;
    using xgboost::Matrix;

    void TreeModel::BoosterFree::operator()(void *booster) const
    {
        XGBoosterFree(booster);
    }

    std::string TreeModel::singleBestPlanner() const
    {
        return singleBestFromMetrics(metricsJson, planners_);
    }

    std::vector<double> TreeModel::predict(const Scene &scene) const
    {
        const std::vector<float> features = handMadeFeatures(scene);
        std::lock_guard<std::mutex> lock(*mutex_);
        const Matrix row(features, features.size());
        std::vector<double> scores;
        for (const Booster &booster : boosters_)
        {
            bst_ulong length = 0;
            const float *result = nullptr;
            check(XGBoosterPredict(booster.get(), row.handle, 0, 0, 0, &length, &result), "predict");
            if (length != 1)
                throw Error("XGBoost predict: expected one value per row");
            scores.push_back(static_cast<double>(result[0]));
        }
        return scores;
    }

    std::string TreeModel::toText() const
    {
        ordered_json j;
        j["format"] = kFormat;
        j["kind"] = "trees";
        j["task"] = "regress";
        j["planners"] = planners_;
        j["features"] = handMadeFeatureNames();
        j["training"] = ordered_json::parse(trainingJson);
        j["metrics"] = ordered_json::parse(metricsJson);
        j["boosters"] = boosterJson_;
        j["fnv1a64"] = modelDocumentChecksum(j);
        return j.dump() + "\n";
    }

    TreeModel TreeModel::fromText(const std::string &text, const std::string &origin)
    {
        return fromDocument(parseModelDocument(text, origin));
    }

    TreeModel TreeModel::fromDocument(const ModelDocument &document)
    {
        const std::string &origin = document.origin;
        auto fail = [&origin](const std::string &what) -> Error
        { return Error("model '" + origin + "': " + what); };
        const ordered_json &j = document.json;
        ModelReader(origin).requireKind(j, "trees");
        if (!j.contains("features") || j["features"] != ordered_json(handMadeFeatureNames()))
            throw fail("the model was trained on other features than this program computes");
        if (!j.contains("planners") || !j["planners"].is_array() || j["planners"].empty() ||
            !j.contains("boosters") || !j["boosters"].is_array() ||
            j["boosters"].size() != j["planners"].size())
            throw fail("fields 'planners' and 'boosters' must be arrays of the same, non-zero length");
        if (!j.contains("training") || !j["training"].is_object() || !j.contains("metrics") ||
            !j["metrics"].is_object())
            throw fail("fields 'training' and 'metrics' must be objects");
        TreeModel model;
        for (const auto &name : j["planners"])
        {
            if (!name.is_string())
                throw fail("field 'planners' must hold names");
            model.planners_.push_back(name.get<std::string>());
        }
        for (const auto &booster : j["boosters"])
        {
            if (!booster.is_string())
                throw fail("field 'boosters' must hold XGBoost JSON models");
            BoosterHandle handle = nullptr;
            check(XGBoosterCreate(nullptr, 0, &handle), "create");
            Booster owned(handle);
            const std::string bytes = booster.get<std::string>();
            if (XGBoosterLoadModelFromBuffer(handle, bytes.data(), bytes.size()) != 0)
                throw fail(std::string("a booster does not load: ") + XGBGetLastError());
            // One thread per prediction, like the GNN: XGBoost's default OpenMP team costs tens of
            // milliseconds per call on a loaded machine, which is more than the selection saves.
            check(XGBoosterSetParam(handle, "nthread", "1"), "parameter");
            model.boosterJson_.push_back(bytes);
            model.boosters_.push_back(std::move(owned));
        }
        model.trainingJson = j["training"].dump();
        model.metricsJson = j["metrics"].dump();
        return model;
    }

    TreeModel TreeModel::load(const std::string &path)
    {
        return fromText(readFile(path, "model"), path);
    }

    void TreeModel::save(const std::string &path) const
    {
        writeFileAtomically(path, toText(), "model");
    }
} // namespace ompl_portfolio
