// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include "ompl_portfolio/graph/ProblemFeatures.h"

#include "ompl_portfolio/nn/RuntimePredictor.h"

#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

namespace ompl_portfolio
{
    struct ModelDocument; // src/ompl_portfolio/nn/ModelDocument.h

    struct RuntimeDataset;
    struct TreeOptions;
    class TreeModel;
    /// Defined in nn/train/TreeTrainer.h (the tools library).
    TreeModel trainTrees(const RuntimeDataset &dataset, const TreeOptions &options);

    /// The algorithm-selection field's strong classical baseline: per planner, a gradient-boosted
    /// tree regressor of the log mean time on handMadeFeatures(). XGBoost (Debian's
    /// libxgboost-dev) does the boosting; see CONTRIBUTING.md for why. Trained (trainTrees()) on
    /// the same seeded split by problem as the GNN, so their held-out metrics compare directly.
    class TreeModel : public RuntimePredictor
    {
    public:
        static constexpr const char *kFormat = "ompl_portfolio.model/1";

        /// Throws Error naming the file and what is wrong.
        static TreeModel load(const std::string &path);
        static TreeModel fromText(const std::string &text, const std::string &origin);
        /// The same for a document parsed and checked once (loadPredictor(), an ensemble's members).
        static TreeModel fromDocument(const ModelDocument &document);
        void save(const std::string &path) const;
        std::string toText() const;

        const std::vector<std::string> &planners() const override { return planners_; }
        bool predictsTime() const override { return true; }
        std::vector<double> predict(const Scene &scene) const override;
        std::string singleBestPlanner() const override;

        std::string trainingJson{"{}"};
        std::string metricsJson{"{}"};

    private:
        struct BoosterFree
        {
            void operator()(void *booster) const;
        };
        using Booster = std::unique_ptr<void, BoosterFree>; ///< an XGBoost BoosterHandle

        TreeModel() = default;
        friend TreeModel trainTrees(const RuntimeDataset &dataset, const TreeOptions &options);

        std::vector<std::string> planners_;
        /// The hand-made features the trees read (a planar model cannot read an arm scene).
        FeatureSet featureSet_{FeatureSet::Planar};
        std::vector<Booster> boosters_;        ///< one per planner
        std::vector<std::string> boosterJson_; ///< each booster as XGBoost's JSON model
        /// XGBoost's DMatrix-based prediction is not documented as thread-safe: serialise it.
        std::unique_ptr<std::mutex> mutex_{std::make_unique<std::mutex>()};
    };
} // namespace ompl_portfolio
