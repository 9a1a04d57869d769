// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include "ompl_portfolio/nn/FcNetwork.h"
#include "ompl_portfolio/nn/PredictionTask.h"
#include "ompl_portfolio/nn/RuntimePredictor.h"
#include "ompl_portfolio/scene/OccupancyGrid.h"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace ompl_portfolio
{
    struct ModelDocument; // src/ompl_portfolio/nn/ModelDocument.h

    /// The paper's fully-connected baseline as a trained predictor: the scene's obstacles as an
    /// occupancy grid (occupancyGrid()) and its start and goal
    /// poses (normalisedStartGoal()) into an FcNetwork; output normalisation, planner names and
    /// how it was trained. Planar scenes only (the paper: "does not scale to 3D"). Saved as one
    /// self-describing, versioned file of kind "fc" (docs/formats.md). predict() allocates.
    class FcModel : public RuntimePredictor
    {
    public:
        /// The network's gridInputs must be the grid's cell count and its outputs one per planner.
        FcModel(FcArchitecture architecture, GridOptions grid, PredictionTask task,
                std::vector<std::string> planners);

        static constexpr const char *kFormat = "ompl_portfolio.model/1";

        /// Load a model file; throws Error naming the file and what is wrong (truncated,
        /// corrupted, wrong format version or kind, inconsistent sizes, non-finite weights).
        static FcModel load(const std::string &path);
        static FcModel fromText(const std::string &text, const std::string &origin);
        /// The same for a document parsed and checked once (loadPredictor(), an ensemble's members).
        static FcModel fromDocument(const ModelDocument &document);
        /// Write atomically (temporary file + rename).
        void save(const std::string &path) const;
        std::string toText() const;

        const std::vector<std::string> &planners() const override { return planners_; }
        bool predictsTime() const override { return task_ == PredictionTask::Regress; }
        std::vector<double> predict(const Scene &scene) const override;
        std::string singleBestPlanner() const override;

        /// Scores from raw network outputs (regression: de-standardised; classification: -log softmax).
        std::vector<double> scoresFromOutputs(const Eigen::VectorXf &outputs) const;

        FcNetwork &network() { return network_; }
        const FcNetwork &network() const { return network_; }
        const GridOptions &gridOptions() const { return grid_; }
        PredictionTask task() const { return task_; }

        /// Regression outputs are standardised log-times: log t = output * outputScale + outputOffset.
        Eigen::VectorXf outputOffset, outputScale;
        /// Free-form JSON objects stored with the model: training setup and held-out metrics.
        std::string trainingJson{"{}"};
        std::string metricsJson{"{}"};

    private:
        FcNetwork network_;
        GridOptions grid_;
        PredictionTask task_;
        std::vector<std::string> planners_;
    };
} // namespace ompl_portfolio
