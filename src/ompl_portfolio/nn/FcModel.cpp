// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_portfolio/nn/FcModel.h"

#include "ompl_portfolio/core/Error.h"
#include "ompl_portfolio/core/FileIO.h"
#include "ompl_portfolio/scene/OccupancyGrid.h"
#include "ModelDocument.h"
#include "Softmax.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <optional>

namespace ompl_portfolio
{
    using nlohmann::ordered_json;

    FcModel::FcModel(FcArchitecture architecture, GridOptions grid, PredictionTask task,
                     std::vector<std::string> planners)
        : network_(std::move(architecture)), grid_(grid), task_(task), planners_(std::move(planners))
    {
        const FcArchitecture &a = network_.architecture();
        if (grid_.resolution < 1 || grid_.samples < 1 || a.gridInputs != grid_.resolution * grid_.resolution)
            throw Error("the network takes " + std::to_string(a.gridInputs) + " grid cells, a " +
                        std::to_string(grid_.resolution) + " x " + std::to_string(grid_.resolution) +
                        " grid has " + std::to_string(grid_.resolution * grid_.resolution) +
                        " (and at least one sample per cell)");
        if (a.poseInputs != 6)
            throw Error("the network takes " + std::to_string(a.poseInputs) +
                        " start/goal inputs, the model provides 6 (x, y, theta of each)");
        if (static_cast<int>(planners_.size()) != a.outputs)
            throw Error("the network has " + std::to_string(a.outputs) + " outputs for " +
                        std::to_string(planners_.size()) + " planners");
        outputOffset = Eigen::VectorXf::Zero(a.outputs);
        outputScale = Eigen::VectorXf::Ones(a.outputs);
    }

    std::vector<double> FcModel::scoresFromOutputs(const Eigen::VectorXf &outputs) const
    {
        std::vector<double> scores(planners_.size());
        if (task_ == PredictionTask::Regress)
        {
            for (int p = 0; p < outputs.size(); ++p)
                scores[static_cast<std::size_t>(p)] =
                    static_cast<double>(outputs[p]) * outputScale[p] + outputOffset[p];
            return scores;
        }
        negativeLogSoftmax(outputs.data(), static_cast<int>(outputs.size()), scores.data());
        return scores;
    }

    std::string FcModel::singleBestPlanner() const
    {
        return singleBestFromMetrics(metricsJson, planners_);
    }

    std::vector<double> FcModel::predict(const Scene &scene) const
    {
        const std::vector<float> grid = occupancyGrid(scene, grid_);
        const std::array<float, 6> poses = normalisedStartGoal(scene);
        const Eigen::MatrixXf gridRow =
            Eigen::Map<const Eigen::RowVectorXf>(grid.data(), static_cast<long>(grid.size()));
        const Eigen::MatrixXf poseRow = Eigen::Map<const Eigen::RowVectorXf>(poses.data(), 6);
        return scoresFromOutputs(network_.forward(gridRow, poseRow).row(0).transpose());
    }

    std::string FcModel::toText() const
    {
        const FcArchitecture &a = network_.architecture();
        ordered_json j;
        j["format"] = kFormat;
        j["kind"] = "fc";
        j["task"] = toString(task_);
        j["planners"] = planners_;
        j["inputs"] = {{"grid_resolution", grid_.resolution},
                       {"grid_samples", grid_.samples},
                       {"start_goal", "xy_unit_theta_over_pi"}};
        j["architecture"] = {{"grid_inputs", a.gridInputs},
                             {"grid_branch", a.gridBranch},
                             {"pose_inputs", a.poseInputs},
                             {"pose_branch", a.poseBranch},
                             {"trunk", a.trunk},
                             {"outputs", a.outputs}};
        j["normalisation"] = {{"output_offset", vectorToJson(outputOffset)},
                              {"output_scale", vectorToJson(outputScale)}};
        j["training"] = ordered_json::parse(trainingJson);
        j["metrics"] = ordered_json::parse(metricsJson);
        const std::vector<float> &values = network_.parameters();
        j["parameters"] = {{"count", values.size()}, {"float32_le_base64", floatsToBase64(values)}};
        return sealedModelText(j);
    }

    FcModel FcModel::fromText(const std::string &text, const std::string &origin)
    {
        return fromDocument(parseModelDocument(text, origin));
    }

    FcModel FcModel::fromDocument(const ModelDocument &document)
    {
        const ModelReader r(document.origin);
        const ordered_json &j = document.json;
        r.requireKind(j, "fc");
        const PredictionTask task = r.task(j);
        const std::vector<std::string> planners = r.planners(j);
        const ordered_json &inputs = r.at(j, "inputs");
        GridOptions grid;
        grid.resolution = r.integer(inputs, "grid_resolution", 1, 1024, "inputs.");
        grid.samples = r.integer(inputs, "grid_samples", 1, 64, "inputs.");
        if (r.string(inputs, "start_goal", "inputs.") != "xy_unit_theta_over_pi")
            r.fail("field 'inputs.start_goal' must be \"xy_unit_theta_over_pi\"");

        const ordered_json &aj = r.at(j, "architecture");
        FcArchitecture a;
        a.gridInputs = r.integer(aj, "grid_inputs", 1, 1 << 20, "architecture.");
        a.gridBranch = r.widths(r.at(aj, "grid_branch", "architecture."), "architecture.grid_branch");
        a.poseInputs = r.integer(aj, "pose_inputs", 1, 1024, "architecture.");
        a.poseBranch = r.widths(r.at(aj, "pose_branch", "architecture."), "architecture.pose_branch");
        a.trunk = r.widths(r.at(aj, "trunk", "architecture."), "architecture.trunk");
        a.outputs = r.integer(aj, "outputs", 1, 1024, "architecture.");

        std::vector<int> gridChain{a.gridInputs}, poseChain{a.poseInputs}, trunkChain = a.trunk;
        gridChain.insert(gridChain.end(), a.gridBranch.begin(), a.gridBranch.end());
        poseChain.insert(poseChain.end(), a.poseBranch.begin(), a.poseBranch.end());
        trunkChain.push_back(a.outputs);
        r.requireAffordable({gridChain, poseChain, trunkChain});

        std::optional<FcModel> model;
        try
        {
            model.emplace(a, grid, task, planners);
        }
        catch (const Error &e)
        {
            r.fail(e.what());
        }
        const ordered_json &n = r.at(j, "normalisation");
        model->outputOffset = r.vector(n, "output_offset", a.outputs, false, "normalisation.");
        model->outputScale = r.vector(n, "output_scale", a.outputs, true, "normalisation.");
        model->trainingJson = r.object(j, "training");
        model->metricsJson = r.object(j, "metrics");

        const ordered_json &p = r.at(j, "parameters");
        std::vector<float> &values = model->network_.parameters();
        r.requireParameterCount(p, values.size());
        values = r.base64Floats(p, "float32_le_base64", values.size(), "parameters.");
        return std::move(*model);
    }

    FcModel FcModel::load(const std::string &path)
    {
        return fromText(readFile(path, "model"), path);
    }

    void FcModel::save(const std::string &path) const
    {
        writeFileAtomically(path, toText(), "model");
    }
} // namespace ompl_portfolio
