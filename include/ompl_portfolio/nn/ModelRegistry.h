// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include "ompl_portfolio/nn/Applicability.h"
#include "ompl_portfolio/nn/RuntimePredictor.h"

#include <memory>
#include <string>
#include <vector>

namespace ompl_portfolio
{
    /// A model the PortfolioPlanner may use without being told: its predictor, where it came
    /// from, and its applicability record, which says the scene kinds and state space it fits.
    struct RegisteredModel
    {
        std::string origin; ///< "the compiled-in default model", "the compiled-in model NAME" or the file's path
        std::shared_ptr<const RuntimePredictor> predictor;
        std::shared_ptr<const Applicability> applicability; ///< null: fits nothing but is the last resort
    };

    /// Models by the kind of scene they fit. At first use it holds the compiled-in default,
    /// the further compiled-in models (compiledModels(), nn/DefaultModel.h) and every model
    /// file named in the environment variable OMPL_PORTFOLIO_MODELS
    /// (colon-separated paths, an installed arm model for instance); a file that does not load
    /// is left out with a warning naming it. Thread-safe.
    class ModelRegistry
    {
    public:
        /// The process-wide registry.
        static ModelRegistry &instance();
        /// Loads and adds a model file (it is asked before the models already there). Throws
        /// Error naming the file if it does not load or has no applicability record (a model
        /// that cannot say what it fits cannot be chosen by scene kind).
        void add(const std::string &path);
        /// A snapshot of the models, most recently added first.
        std::vector<RegisteredModel> models() const;
        /// The first model whose record fits scenes of `kind` (sceneKind()) planned in `space`
        /// (stateSpaceName()), or null.
        std::shared_ptr<const RegisteredModel> find(const std::string &kind, const std::string &space) const;
        /// The first model for state space `space` whatever its scene kinds, else the
        /// compiled-in default: the PortfolioPlanner's model before it sees a scene.
        std::shared_ptr<const RegisteredModel> forSpace(const std::string &space) const;
        /// "origin: scene kinds in space; ..." of every model, for a fallback message.
        std::string describe() const;

    private:
        ModelRegistry();
        struct State;
        std::shared_ptr<State> state_;
    };
} // namespace ompl_portfolio
