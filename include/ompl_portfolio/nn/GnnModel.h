// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include "ompl_portfolio/graph/WorkspaceGraph.h"
#include "ompl_portfolio/nn/GnnNetwork.h"
#include "ompl_portfolio/nn/PredictionTask.h"
#include "ompl_portfolio/nn/RuntimePredictor.h"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace ompl_portfolio
{
    struct ModelDocument; // src/ompl_portfolio/nn/ModelDocument.h

    /// Per-problem inputs of the network's global branch, beside the graph. HandMade: the
    /// tree baseline's hand-made features (graph/ProblemFeatures.h) - scalars a graph of
    /// boxes only implies (the narrowest gap on the way, how many barriers lie between start and
    /// goal) and that decide how far apart easy problems' times are.
    /// Joints: an arm's start then goal joint values (Scene::robot), the paper's joint branch.
    enum class GlobalFeatures
    {
        None,
        HandMade,
        Joints
    };
    std::string toString(GlobalFeatures features);
    /// Throws Error listing the accepted names.
    GlobalFeatures globalFeaturesFromString(const std::string &text);
    /// How many inputs `features` gives the global branch (Joints: for a group of `groupJoints`).
    int globalFeatureCount(GlobalFeatures features, int groupJoints = 0);

    /// A trained EdgeConv runtime predictor: network, graph construction, feature and output
    /// normalisation, planner names, and how it was trained. Saved as one self-describing,
    /// versioned file (docs/formats.md).
    class GnnModel : public RuntimePredictor
    {
    public:
        /// Throws Error unless the architecture's sizes fit the schema, the planners and
        /// `global` (architecture.globalInputs == globalFeatureCount(global); for Joints any
        /// positive even count).
        GnnModel(GnnArchitecture architecture, GraphOptions graph, PredictionTask task,
                 std::vector<std::string> planners, GlobalFeatures global = GlobalFeatures::None);

        static constexpr const char *kFormat = "ompl_portfolio.model/1";

        /// Load a model file; throws Error naming the file and what is wrong (truncated,
        /// corrupted, wrong format version, inconsistent sizes, non-finite weights).
        static GnnModel load(const std::string &path);
        static GnnModel fromText(const std::string &text, const std::string &origin);
        /// The same for a document parsed and checked once (loadPredictor(), an ensemble's members).
        static GnnModel fromDocument(const ModelDocument &document);
        /// Write atomically (temporary file + rename).
        void save(const std::string &path) const;
        std::string toText() const;

        const std::vector<std::string> &planners() const override { return planners_; }
        bool predictsTime() const override { return task_ == PredictionTask::Regress; }
        std::vector<double> predict(const Scene &scene) const override;
        std::string singleBestPlanner() const override;
        /// Raw outputs for an already-built graph (normalises features itself). `globalInputs`
        /// (globalFeatureCount() values, not normalised) is required if the model has global
        /// features and ignored otherwise.
        void predictGraph(const WorkspaceGraph &graph, double *scores,
                          const float *globalInputs = nullptr) const;
        /// The un-normalised global inputs of `scene` (empty for GlobalFeatures::None). Throws
        /// Error if the scene does not have them (no robot, another joint count).
        std::vector<float> globalInputsOf(const Scene &scene) const;

        GnnNetwork &network() { return network_; }
        const GnnNetwork &network() const { return network_; }
        const GraphOptions &graphOptions() const { return graph_; }
        PredictionTask task() const { return task_; }
        GlobalFeatures globalFeatures() const { return global_; }

        /// Per-feature standardisation, fitted on the training split.
        Eigen::VectorXf featureMean, featureScale;
        /// The same for the global inputs (size globalFeatureCount()).
        Eigen::VectorXf globalMean, globalScale;
        /// Regression outputs are standardised log-times: log t = output * outputScale + outputOffset.
        Eigen::VectorXf outputOffset, outputScale;
        /// Free-form JSON objects stored with the model: training setup and held-out metrics.
        std::string trainingJson{"{}"};
        std::string metricsJson{"{}"};

    private:
        GnnNetwork network_;
        GraphOptions graph_;
        PredictionTask task_;
        std::vector<std::string> planners_;
        GlobalFeatures global_;
    };
} // namespace ompl_portfolio
