// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include "ompl_portfolio/nn/RuntimePredictor.h"
#include "ompl_portfolio/scene/SceneProvider.h"

#include <ompl/base/Planner.h>

#include <map>
#include <memory>
#include <string>
#include <vector>

namespace ompl_portfolio
{
    /// The PortfolioPlanner's name in plannerFactories() and benchmark logs.
    inline constexpr const char *kPortfolioPlannerName = "Portfolio";

    /// A meta-planner: predicts which child planner will solve the problem fastest and lets it
    /// solve. The workspace scene comes from a scene provider (see sceneProviders()), the
    /// prediction from a RuntimePredictor (by default the model compiled into the library).
    ///
    /// The children solve the portfolio's own problem definition with the caller's termination
    /// condition, so the selection time counts inside the caller's budget and each solution
    /// path carries the name of the child that found it. When nothing can be predicted (no
    /// model, no scene provider, a scene the model does not fit, a provider that throws) the
    /// fallback child runs and a warning is logged; solve() never fails because of selection.
    ///
    /// Schedule mode (schedule_factor f > 0, needs a model that predicts times): the children
    /// predicted at most 10 times slower than the best run in rounds r = 0, 1, ..., in predicted
    /// order, each for f * 2^r times the best predicted time, keeping its search tree between
    /// slices, until one finds an exact solution or the caller's condition ends. This bounds
    /// the cost of a misprediction.
    class PortfolioPlanner : public ompl::base::Planner
    {
    public:
        /// Uses the compiled-in default model unless the `model` parameter names a file.
        explicit PortfolioPlanner(const ompl::base::SpaceInformationPtr &si);
        /// Uses `predictor` (for instance one model shared by many planners).
        PortfolioPlanner(const ompl::base::SpaceInformationPtr &si,
                         std::shared_ptr<const RuntimePredictor> predictor);
        ~PortfolioPlanner() override;

        using ompl::base::Planner::solve; // keep solve(double seconds) visible
        ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition &ptc) override;
        void clear() override;
        void setup() override;
        void checkValidity() override;
        void setProblemDefinition(const ompl::base::ProblemDefinitionPtr &pdef) override;
        /// The data of the child that ran last, plus the properties "chosen planner", "chosen
        /// planner index", "selection time us", "predicted time <child>", "fallback" and
        /// "children run", so every ompl::tools::Benchmark run records the decision.
        void getPlannerData(ompl::base::PlannerData &data) const override;

        /// Parameter `model`: model file; empty (default) for the compiled-in model.
        void setModel(const std::string &path);
        const std::string &getModel() const { return modelPath_; }
        /// Parameter `scene_provider`: name in sceneProviders(); empty (default) for the only
        /// registered provider.
        void setSceneProviderName(const std::string &name);
        const std::string &getSceneProviderName() const { return sceneProviderName_; }
        /// A provider used instead of the named one (for providers not in the registry).
        void setSceneProvider(SceneProviderPtr provider);
        /// Parameter `children`: comma-separated planner names from plannerFactories(); empty (default)
        /// for the model's planners. Throws Error for an unknown name.
        void setChildren(const std::string &names);
        std::string getChildren() const;
        /// Parameter `fallback`: the child to run when nothing can be predicted; empty (default)
        /// for the model's single best planner.
        void setFallback(const std::string &name);
        const std::string &getFallback() const { return fallbackName_; }
        /// Parameter `schedule_factor`: 0 (default) runs only the predicted-fastest child.
        void setScheduleFactor(double factor);
        double getScheduleFactor() const { return scheduleFactor_; }

        /// What the last solve() decided and did.
        struct Selection
        {
            /// Child names, predicted fastest first.
            std::vector<std::string> ranking;
            /// Predicted mean seconds per ranking entry (NaN without a time-predicting model).
            std::vector<double> predictedSeconds;
            /// Scene, graph and network, in seconds.
            double selectionSeconds{0.0};
            /// Why the prediction was not used (empty if it was).
            std::string fallbackReason;
            /// Children that ran, in the order they first ran (more than one only in schedule mode).
            std::vector<std::string> ran;
            /// How many times a child's solve() was called (the schedule's slices; 1 without).
            int slices{0};
        };
        const Selection &lastSelection() const { return selection_; }

        /// The children, created by setup().
        const std::vector<ompl::base::PlannerPtr> &children() const { return children_; }

    private:
        void resolvePredictor();
        void createChildren();
        Selection select() const;
        SceneProviderPtr sceneProvider() const;

        std::string modelPath_;
        std::string sceneProviderName_;
        SceneProviderPtr sceneProvider_;
        std::vector<std::string> childNames_;
        std::string fallbackName_;
        double scheduleFactor_{0.0};

        /// Set by the constructor; otherwise resolved from modelPath_ in setup().
        std::shared_ptr<const RuntimePredictor> explicitPredictor_;
        std::shared_ptr<const RuntimePredictor> predictor_;
        std::string predictorError_;

        std::vector<ompl::base::PlannerPtr> children_;
        Selection selection_;
        ompl::base::PlannerPtr lastChild_;
    };
} // namespace ompl_portfolio
