// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_portfolio/nn/train/TreeTrainer.h"

#include "ompl_portfolio/core/Error.h"
#include "ompl_portfolio/graph/ProblemFeatures.h"
#include "ompl_portfolio/nn/train/FitOptions.h"
#include "ompl_portfolio/nn/train/HeldOutMetrics.h"
#include "../XgboostHandles.h"
#include "TrainingRecord.h"

#include <nlohmann/json.hpp>
#include <xgboost/c_api.h>

namespace ompl_portfolio
{
    using nlohmann::ordered_json;
    using xgboost::check;
    using xgboost::Matrix;

    TreeModel trainTrees(const RuntimeDataset &dataset, const TreeOptions &options)
    {
        if (dataset.problems.empty())
            throw Error("no labelled problems to train on");
        if (options.rounds < 1 || options.maxDepth < 1 || !(options.learningRate > 0) ||
            !(options.subsample > 0) || options.subsample > 1)
            throw Error(
                "tree options: rounds, depth and learning rate must be positive, subsample in (0, 1]");
        const DatasetSplit split =
            splitByProblem(dataset, options.splitSeed, options.testFraction, options.validationFraction);
        if (split.train.empty())
            throw Error("too few problems for a training split");
        const FeatureSet set = featureSetOf(dataset.problems[split.train.front()].problem->scene());
        const std::size_t columns = handMadeFeatureNames(set).size();
        std::vector<float> rows;
        for (std::size_t i : split.train)
        {
            const Scene scene = dataset.problems[i].problem->scene();
            if (featureSetOf(scene) != set)
                throw Error("problem '" + dataset.problems[i].problem->id() + "': the training split mixes " +
                            toString(set) + " and " + toString(featureSetOf(scene)) + " scenes");
            const auto f = handMadeFeatures(scene);
            rows.insert(rows.end(), f.begin(), f.end());
        }
        const Matrix train(rows, columns);

        TreeModel model;
        model.planners_ = dataset.planners;
        model.featureSet_ = set;
        for (std::size_t p = 0; p < dataset.planners.size(); ++p)
        {
            std::vector<float> labels;
            for (std::size_t i : split.train)
                labels.push_back(static_cast<float>(logTimeTarget(dataset.problems[i].meanSeconds[p])));
            check(XGDMatrixSetFloatInfo(train.handle, "label", labels.data(), labels.size()), "labels");
            BoosterHandle handle = nullptr;
            check(XGBoosterCreate(&train.handle, 1, &handle), "create");
            TreeModel::Booster booster(handle);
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
            scores.push_back(model.predict(dataset.problems[i].problem->scene()));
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
} // namespace ompl_portfolio
