// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_portfolio/nn/GnnModel.h"

#include "ompl_portfolio/graph/ProblemFeatures.h"
#include "ompl_portfolio/core/Error.h"
#include "ompl_portfolio/core/FileIO.h"
#include "ModelDocument.h"
#include "ScratchPool.h"
#include "Softmax.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <optional>

namespace ompl_portfolio
{
    using nlohmann::ordered_json;

    std::string toString(GlobalFeatures features)
    {
        switch (features)
        {
        case GlobalFeatures::HandMade:
            return "hand-made";
        case GlobalFeatures::Joints:
            return "joints";
        default:
            return "none";
        }
    }

    GlobalFeatures globalFeaturesFromString(const std::string &text)
    {
        if (text == "none")
            return GlobalFeatures::None;
        if (text == "hand-made")
            return GlobalFeatures::HandMade;
        if (text == "joints")
            return GlobalFeatures::Joints;
        throw Error("unknown global features '" + text + "' (expected none, hand-made or joints)");
    }

    int globalFeatureCount(GlobalFeatures features, int groupJoints)
    {
        switch (features)
        {
        case GlobalFeatures::HandMade:
            return static_cast<int>(handMadeFeatureNames(FeatureSet::Planar).size());
        case GlobalFeatures::Joints:
            return 2 * groupJoints;
        default:
            return 0;
        }
    }

    GnnModel::GnnModel(GnnArchitecture architecture, GraphOptions graph, PredictionTask task,
                       std::vector<std::string> planners, GlobalFeatures global)
        : network_(std::move(architecture)), graph_(graph), task_(task), planners_(std::move(planners)),
          global_(global)
    {
        const GnnArchitecture &a = network_.architecture();
        if (global_ == GlobalFeatures::Joints)
        {
            if (a.globalInputs <= 0 || a.globalInputs % 2 != 0)
                throw Error(
                    "the network takes " + std::to_string(a.globalInputs) +
                    " global inputs but joint features are start and goal values (a positive even count)");
        }
        else if (a.globalInputs != globalFeatureCount(global_))
            throw Error("the network takes " + std::to_string(a.globalInputs) +
                        " global inputs but global features " + toString(global_) + " are " +
                        std::to_string(globalFeatureCount(global_)));
        if (a.nodeFeatures != featureCount(graph_.schema))
            throw Error("the network takes " + std::to_string(a.nodeFeatures) + " node features but schema " +
                        toString(graph_.schema) + " has " + std::to_string(featureCount(graph_.schema)));
        if (static_cast<int>(planners_.size()) != a.outputs)
            throw Error("the network has " + std::to_string(a.outputs) + " outputs for " +
                        std::to_string(planners_.size()) + " planners");
        featureMean = Eigen::VectorXf::Zero(a.nodeFeatures);
        featureScale = Eigen::VectorXf::Ones(a.nodeFeatures);
        globalMean = Eigen::VectorXf::Zero(a.globalInputs);
        globalScale = Eigen::VectorXf::Ones(a.globalInputs);
        outputOffset = Eigen::VectorXf::Zero(a.outputs);
        outputScale = Eigen::VectorXf::Ones(a.outputs);
    }

    std::vector<float> GnnModel::globalInputsOf(const Scene &scene) const
    {
        const int expected = network_.architecture().globalInputs;
        std::vector<float> values;
        if (global_ == GlobalFeatures::Joints)
        {
            const std::size_t joints = static_cast<std::size_t>(expected / 2);
            if (!scene.robot)
                throw Error("the model reads start and goal joint values; this scene has no robot");
            const RobotQuery &r = *scene.robot;
            if (r.start.size() != joints || r.goal.size() != joints)
                throw Error("the model reads " + std::to_string(joints) +
                            " start and goal joint values; group '" + r.group + "' of robot '" + r.robot +
                            "' has " + std::to_string(r.start.size()) + " start and " +
                            std::to_string(r.goal.size()) + " goal values");
            values.assign(r.start.begin(), r.start.end());
            values.insert(values.end(), r.goal.begin(), r.goal.end());
        }
        else if (global_ == GlobalFeatures::HandMade)
        {
            if (featureSetOf(scene) != FeatureSet::Planar)
                throw Error("the model reads planar hand-made features; this is an arm scene");
            values = handMadeFeatures(scene);
        }
        return values;
    }

    void GnnModel::predictGraph(const WorkspaceGraph &graph, double *scores, const float *globalInputs) const
    {
        const GnnArchitecture &a = network_.architecture();
        if (graph.features.cols() != a.nodeFeatures)
            throw Error("graph has " + std::to_string(graph.features.cols()) +
                        " features per node, the model expects " + std::to_string(a.nodeFeatures));
        if (a.globalInputs > 0 && globalInputs == nullptr)
            throw Error("the model needs " + toString(global_) + " global inputs beside the graph");
        struct Scratch
        {
            std::vector<float> normalised, outputs, global;
        };
        static ScratchPool<Scratch> pool; // shared by all threads, see ScratchPool.h
        const auto scratch = pool.take();
        std::vector<float> &normalised = scratch->normalised, &outputs = scratch->outputs,
                           &global = scratch->global;
        if (global.size() < static_cast<std::size_t>(a.globalInputs))
            global.resize(static_cast<std::size_t>(a.globalInputs));
        for (int i = 0; i < a.globalInputs; ++i)
            global[static_cast<std::size_t>(i)] = (globalInputs[i] - globalMean[i]) / globalScale[i];
        const std::size_t size = static_cast<std::size_t>(graph.features.size());
        if (normalised.size() < size)
            normalised.resize(size);
        if (outputs.size() < static_cast<std::size_t>(a.outputs))
            outputs.resize(static_cast<std::size_t>(a.outputs));
        Eigen::Map<Eigen::MatrixXf> x(normalised.data(), graph.features.rows(), graph.features.cols());
        for (int c = 0; c < x.cols(); ++c)
            for (int r = 0; r < x.rows(); ++r)
                x(r, c) = (graph.features(r, c) - featureMean[c]) / featureScale[c];
        network_.forward(normalised.data(), graph.nodes(), graph.source.data(), graph.target.data(),
                         graph.edges(), a.globalInputs > 0 ? global.data() : nullptr, outputs.data());
        if (task_ == PredictionTask::Regress)
        {
            for (int p = 0; p < a.outputs; ++p)
                scores[p] = static_cast<double>(outputs[static_cast<std::size_t>(p)]) * outputScale[p] +
                            outputOffset[p];
            return;
        }
        negativeLogSoftmax(outputs.data(), a.outputs, scores);
    }

    std::string GnnModel::singleBestPlanner() const
    {
        return singleBestFromMetrics(metricsJson, planners_);
    }

    std::vector<double> GnnModel::predict(const Scene &scene) const
    {
        std::vector<double> scores(planners_.size());
        const std::vector<float> global = globalInputsOf(scene);
        predictGraph(buildGraph(scene, graph_), scores.data(), global.data());
        return scores;
    }

    std::string GnnModel::toText() const
    {
        const GnnArchitecture &a = network_.architecture();
        ordered_json j;
        j["format"] = kFormat;
        j["kind"] = "gnn";
        j["task"] = toString(task_);
        j["planners"] = planners_;
        j["graph"] = {{"schema", toString(graph_.schema)}, {"k", graph_.k}};
        if (global_ != GlobalFeatures::None)
            j["global_features"] = toString(global_);
        j["architecture"] = {{"node_features", a.nodeFeatures},
                             {"edge_conv", a.edgeConv},
                             {"global_inputs", a.globalInputs},
                             {"global_branch", a.globalBranch},
                             {"head", a.head},
                             {"outputs", a.outputs},
                             {"aggregation", toString(a.aggregation)},
                             {"readout", toString(a.readout)}};
        j["normalisation"] = {{"feature_mean", vectorToJson(featureMean)},
                              {"feature_scale", vectorToJson(featureScale)},
                              {"output_offset", vectorToJson(outputOffset)},
                              {"output_scale", vectorToJson(outputScale)}};
        if (global_ != GlobalFeatures::None)
        {
            j["normalisation"]["global_mean"] = vectorToJson(globalMean);
            j["normalisation"]["global_scale"] = vectorToJson(globalScale);
        }
        j["training"] = ordered_json::parse(trainingJson);
        j["metrics"] = ordered_json::parse(metricsJson);
        const std::vector<float> &values = network_.parameters();
        j["parameters"] = {{"count", values.size()}, {"values", values}};
        return sealedModelText(j);
    }

    GnnModel GnnModel::fromText(const std::string &text, const std::string &origin)
    {
        return fromDocument(parseModelDocument(text, origin));
    }

    GnnModel GnnModel::fromDocument(const ModelDocument &document)
    {
        const ModelReader r(document.origin);
        const ordered_json &j = document.json;
        r.requireKind(j, "gnn");
        const PredictionTask task = r.task(j);
        const std::vector<std::string> planners = r.planners(j);

        const ordered_json &g = r.at(j, "graph");
        GraphOptions graph;
        try
        {
            graph.schema = featureSchemaFromString(r.string(g, "schema", "graph."));
        }
        catch (const Error &e)
        {
            r.fail(e.what());
        }
        graph.k = r.integer(g, "k", 1, 64, "graph.");

        const ordered_json &aj = r.at(j, "architecture");
        GnnArchitecture a;
        a.nodeFeatures = r.integer(aj, "node_features", 1, 1024, "architecture.");
        const ordered_json &ec = r.at(aj, "edge_conv", "architecture.");
        if (!ec.is_array() || ec.empty() || ec.size() > 16)
            r.fail("field 'architecture.edge_conv' must list 1 to 16 layers");
        a.edgeConv.clear();
        for (const auto &layer : ec)
        {
            a.edgeConv.push_back(r.widths(layer, "architecture.edge_conv"));
            if (a.edgeConv.back().empty())
                r.fail("field 'architecture.edge_conv' has an empty layer");
        }
        a.globalInputs = r.integer(aj, "global_inputs", 0, 65536, "architecture.");
        a.globalBranch = r.widths(r.at(aj, "global_branch", "architecture."), "architecture.global_branch");
        a.head = r.widths(r.at(aj, "head", "architecture."), "architecture.head");
        a.outputs = r.integer(aj, "outputs", 1, 1024, "architecture.");
        // Files written before these fields existed hold sum aggregation and sum readout.
        if (aj.contains("aggregation"))
        {
            const std::string text = r.string(aj, "aggregation", "architecture.");
            try
            {
                a.aggregation = aggregationFromString(text);
            }
            catch (const Error &e)
            {
                r.fail(std::string("field 'architecture.aggregation': ") + e.what());
            }
        }
        if (aj.contains("readout"))
        {
            const std::string text = r.string(aj, "readout", "architecture.");
            try
            {
                a.readout = readoutFromString(text);
            }
            catch (const Error &e)
            {
                r.fail(std::string("field 'architecture.readout': ") + e.what());
            }
        }

        // Files written before global features existed have none.
        GlobalFeatures global = GlobalFeatures::None;
        if (j.contains("global_features"))
        {
            try
            {
                global = globalFeaturesFromString(r.string(j, "global_features"));
            }
            catch (const Error &e)
            {
                r.fail(std::string("field 'global_features': ") + e.what());
            }
        }

        std::vector<int> edgeChain{a.nodeFeatures};
        for (const auto &layer : a.edgeConv)
            edgeChain.insert(edgeChain.end(), layer.begin(), layer.end());
        std::vector<int> globalChain{a.globalInputs};
        globalChain.insert(globalChain.end(), a.globalBranch.begin(), a.globalBranch.end());
        std::vector<int> headChain = a.head;
        headChain.push_back(a.outputs);
        r.requireAffordable({edgeChain, globalChain, headChain});

        std::optional<GnnModel> model;
        try
        {
            model.emplace(a, graph, task, planners, global);
        }
        catch (const Error &e)
        {
            r.fail(e.what());
        }

        const ordered_json &n = r.at(j, "normalisation");
        model->featureMean = r.vector(n, "feature_mean", a.nodeFeatures, false, "normalisation.");
        model->featureScale = r.vector(n, "feature_scale", a.nodeFeatures, true, "normalisation.");
        if (a.globalInputs > 0)
        {
            model->globalMean = r.vector(n, "global_mean", a.globalInputs, false, "normalisation.");
            model->globalScale = r.vector(n, "global_scale", a.globalInputs, true, "normalisation.");
        }
        model->outputOffset = r.vector(n, "output_offset", a.outputs, false, "normalisation.");
        model->outputScale = r.vector(n, "output_scale", a.outputs, true, "normalisation.");
        model->trainingJson = r.object(j, "training");
        model->metricsJson = r.object(j, "metrics");

        const ordered_json &p = r.at(j, "parameters");
        std::vector<float> &values = model->network_.parameters();
        r.requireParameterCount(p, values.size());
        const ordered_json &list = r.at(p, "values", "parameters.");
        if (!list.is_array() || list.size() != values.size())
            r.fail("field 'parameters.values' must hold " + std::to_string(values.size()) + " numbers");
        for (std::size_t i = 0; i < values.size(); ++i)
        {
            values[i] = r.float32(list[i], "parameters.values[" + std::to_string(i) + "]");
        }
        return std::move(*model);
    }

    GnnModel GnnModel::load(const std::string &path)
    {
        return fromText(readFile(path, "model"), path);
    }

    void GnnModel::save(const std::string &path) const
    {
        writeFileAtomically(path, toText(), "model");
    }
} // namespace ompl_portfolio
