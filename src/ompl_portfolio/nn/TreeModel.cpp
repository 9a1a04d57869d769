// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_portfolio/nn/TreeModel.h"

#include "ompl_portfolio/graph/ProblemFeatures.h"
#include "ompl_portfolio/core/Error.h"
#include "ompl_portfolio/core/FileIO.h"
#include "ModelDocument.h"
#include "ompl_portfolio/nn/train/HeldOutMetrics.h"
#include "ompl_portfolio/nn/train/GnnTrainer.h"

#include <nlohmann/json.hpp>
#include <xgboost/c_api.h>

#include <cmath>

namespace ompl_portfolio
{
    using nlohmann::ordered_json;

    namespace
    {
        void check(int rc, const char *what)
        {
            if (rc != 0)
                throw Error(std::string("XGBoost ") + what + ": " + XGBGetLastError());
        }

        /// A DMatrix that frees itself.
        struct Matrix
        {
            DMatrixHandle handle{nullptr};
            Matrix(const std::vector<float> &rows, std::size_t columns,
                   const std::vector<float> *labels = nullptr)
            {
                check(XGDMatrixCreateFromMat(rows.data(), rows.size() / columns, columns, NAN, &handle),
                      "matrix");
                if (labels)
                    check(XGDMatrixSetFloatInfo(handle, "label", labels->data(), labels->size()), "labels");
            }
            ~Matrix() { XGDMatrixFree(handle); }
            Matrix(const Matrix &) = delete;
            Matrix &operator=(const Matrix &) = delete;
        };

    } // namespace

    void TreeModel::BoosterFree::operator()(void *booster) const
    {
        XGBoosterFree(booster);
    }

    TreeModel TreeModel::train(const RuntimeDataset &dataset, const TreeOptions &options)
    {
        if (dataset.problems.empty())
            throw Error("no labelled problems to train on");
        if (options.rounds < 1 || options.maxDepth < 1 || !(options.learningRate > 0) ||
            !(options.subsample > 0) || options.subsample > 1)
            throw Error(
                "tree options: rounds, depth and learning rate must be positive, subsample in (0, 1]");
        const DatasetSplit split =
            splitByProblem(dataset, options.splitSeed, options.testFraction, options.validationFraction);
        const std::size_t columns = handMadeFeatureNames().size();
        std::vector<float> rows;
        for (std::size_t i : split.train)
        {
            const auto f = handMadeFeatures(dataset.problems[i].problem.scene());
            rows.insert(rows.end(), f.begin(), f.end());
        }
        const Matrix train(rows, columns);

        TreeModel model;
        model.planners_ = dataset.planners;
        for (std::size_t p = 0; p < dataset.planners.size(); ++p)
        {
            std::vector<float> labels;
            for (std::size_t i : split.train)
                labels.push_back(static_cast<float>(logTimeTarget(dataset.problems[i].meanSeconds[p])));
            check(XGDMatrixSetFloatInfo(train.handle, "label", labels.data(), labels.size()), "labels");
            BoosterHandle handle = nullptr;
            check(XGBoosterCreate(&train.handle, 1, &handle), "create");
            Booster booster(handle);
            const std::string seed = std::to_string(options.seed % 2147483647ULL);
            const std::pair<const char *, std::string> parameters[] = {
                {"objective", "reg:squarederror"},
                {"max_depth", std::to_string(options.maxDepth)},
                {"eta", std::to_string(options.learningRate)},
                {"subsample", std::to_string(options.subsample)},
                {"seed", seed},
                {"nthread", "1"}, // deterministic and fair to the single-core GNN trainer
                {"verbosity", "0"}};
            for (const auto &[name, value] : parameters)
                check(XGBoosterSetParam(handle, name, value.c_str()), "parameter");
            for (int round = 0; round < options.rounds; ++round)
                check(XGBoosterUpdateOneIter(handle, round, train.handle), "training");
            bst_ulong length = 0;
            const char *bytes = nullptr;
            check(XGBoosterSaveModelToBuffer(handle, R"({"format": "json"})", &length, &bytes), "save");
            model.boosterJson_.emplace_back(bytes, length);
            model.boosters_.push_back(std::move(booster));
        }

        std::vector<std::vector<double>> scores;
        for (std::size_t i : split.test)
            scores.push_back(model.predict(dataset.problems[i].problem.scene()));
        model.metricsJson = heldOutMetricsJson(dataset, split, scores, true);
        ordered_json training = trainingRecord(dataset, split, options.splitSeed, options.testFraction,
                                               options.validationFraction);
        training["rounds"] = options.rounds;
        training["max_depth"] = options.maxDepth;
        training["learning_rate"] = options.learningRate;
        training["subsample"] = options.subsample;
        training["seed"] = options.seed;
        model.trainingJson = training.dump();
        return model;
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
        auto fail = [&origin](const std::string &what) -> Error
        { return Error("model '" + origin + "': " + what); };
        ordered_json j;
        try
        {
            j = ordered_json::parse(text);
        }
        catch (const nlohmann::json::exception &e)
        {
            throw fail(std::string("not valid JSON, the file may be truncated or corrupted (") + e.what() +
                       ")");
        }
        if (!j.is_object() || !j.contains("format") || j["format"] != kFormat)
            throw fail(std::string("not a model file of format '") + kFormat + "'");
        if (!j.contains("fnv1a64") || !j["fnv1a64"].is_string() ||
            j["fnv1a64"].get<std::string>() != modelDocumentChecksum(j))
            throw fail("checksum mismatch: the file is corrupted or was edited");
        if (!j.contains("kind") || j["kind"] != "trees")
            throw fail("field 'kind' must be \"trees\"");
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
