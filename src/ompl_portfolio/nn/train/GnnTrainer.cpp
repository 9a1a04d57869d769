// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_portfolio/nn/train/GnnTrainer.h"

#include "ompl_portfolio/core/Error.h"
#include "ompl_portfolio/nn/train/Augmentation.h"
#include "ompl_portfolio/nn/train/HeldOutMetrics.h"

#include "TrainingLoop.h"

#include <chrono>
#include <cmath>

namespace ompl_portfolio
{
    TrainResult trainGnn(const RuntimeDataset &dataset, const TrainOptions &options)
    {
        if (dataset.problems.empty())
            throw Error("no labelled problems to train on");
        training::checkFitOptions(options);
        const auto started = std::chrono::steady_clock::now();
        const int planners = static_cast<int>(dataset.planners.size());

        GnnArchitecture architecture;
        architecture.nodeFeatures = featureCount(options.graph.schema);
        architecture.edgeConv = options.edgeConv;
        architecture.head = options.head;
        architecture.aggregation = options.aggregation;
        architecture.readout = options.readout;
        architecture.outputs = planners;
        const Scene first = dataset.problems.front().problem->scene();
        architecture.globalInputs = globalFeatureCount(
            options.globalFeatures, first.robot ? static_cast<int>(first.robot->start.size()) : 0);
        if (options.globalFeatures == GlobalFeatures::Joints && !first.robot)
            throw Error("joint features need arm problems; problem '" +
                        dataset.problems.front().problem->id() + "' has no robot");
        if (architecture.globalInputs > 0)
        {
            if (options.globalBranch.empty())
                throw Error("global features need a global branch of at least one layer");
            architecture.globalBranch = options.globalBranch;
        }
        TrainResult result{
            GnnModel(architecture, options.graph, options.task, dataset.planners, options.globalFeatures),
            {},
            {},
            0.0,
            0.0};
        GnnModel &model = result.model;
        result.split =
            splitByProblem(dataset, options.splitSeed, options.testFraction, options.validationFraction);
        const DatasetSplit &split = result.split;
        if (split.train.empty() || split.validation.empty())
            throw Error("too few problems for a train/validation split");

        // What the network fits: the labelled problems plus, if asked, images of the training ones.
        // Original indices keep their problems, so `split` still names the validation and test sides.
        const AugmentedExamples augmented = augmentedExamples(dataset, split, options.augmentation);
        const RuntimeDataset &examples = augmented.dataset;
        const DatasetSplit &fitSplit = augmented.split;

        // Graphs, then node-feature standardisation fitted on the training split only.
        std::vector<WorkspaceGraph> graphs;
        for (const LabelledProblem &lp : examples.problems)
        {
            try
            {
                graphs.push_back(buildGraph(lp.problem->scene(), options.graph));
            }
            catch (const Error &e)
            {
                throw Error("problem '" + lp.problem->id() + "': " + e.what());
            }
        }
        const training::Targets targets = training::fitTargets(examples, fitSplit.train);
        model.outputOffset = targets.offset;
        model.outputScale = targets.scale;
        {
            const int f = architecture.nodeFeatures;
            Eigen::VectorXd sum = Eigen::VectorXd::Zero(f), squares = Eigen::VectorXd::Zero(f);
            double nodes = 0;
            for (std::size_t i : fitSplit.train)
            {
                const Eigen::MatrixXd x = graphs[i].features.cast<double>();
                sum += x.colwise().sum().transpose();
                squares += x.array().square().colwise().sum().matrix().transpose();
                nodes += static_cast<double>(x.rows());
            }
            for (int c = 0; c < f; ++c)
            {
                const double mean = sum[c] / nodes, var = squares[c] / nodes - mean * mean;
                model.featureMean[c] = static_cast<float>(mean);
                model.featureScale[c] = static_cast<float>(var > 1e-12 ? std::sqrt(var) : 1.0);
            }
            for (WorkspaceGraph &graph : graphs)
                for (int c = 0; c < f; ++c)
                    graph.features.col(c) =
                        (graph.features.col(c).array() - model.featureMean[c]) / model.featureScale[c];
        }

        // Global inputs, standardised the same way (per input, over the training problems).
        const int globalInputs = architecture.globalInputs;
        std::vector<Eigen::VectorXf> globals(examples.problems.size());
        if (globalInputs > 0)
        {
            for (std::size_t i = 0; i < examples.problems.size(); ++i)
            {
                const std::vector<float> values = model.globalInputsOf(examples.problems[i].problem->scene());
                globals[i] = Eigen::Map<const Eigen::VectorXf>(values.data(), globalInputs);
            }
            for (int c = 0; c < globalInputs; ++c)
            {
                double sum = 0.0, squares = 0.0;
                for (std::size_t i : fitSplit.train)
                {
                    sum += globals[i][c];
                    squares += static_cast<double>(globals[i][c]) * globals[i][c];
                }
                const double n = static_cast<double>(fitSplit.train.size()), mean = sum / n,
                             var = squares / n - mean * mean;
                model.globalMean[c] = static_cast<float>(mean);
                model.globalScale[c] = static_cast<float>(var > 1e-12 ? std::sqrt(var) : 1.0);
            }
            for (Eigen::VectorXf &g : globals)
                g = (g - model.globalMean).cwiseQuotient(model.globalScale);
        }

        GnnNetwork &network = model.network();
        network.initialize(options.seed);
        auto batchOf =
            [&graphs, &globals](const std::vector<std::size_t> &indices, std::size_t begin, std::size_t end)
        {
            GraphBatch batch;
            for (std::size_t i = begin; i < end; ++i)
                batch.add(graphs[indices[i]], globals[indices[i]]);
            return batch;
        };
        const training::Outcome outcome = training::fit(
            examples, fitSplit, options, targets, network.parameters(),
            [&](const std::vector<std::size_t> &indices, std::size_t begin, std::size_t end)
            { return network.forward(batchOf(indices, begin, end)); },
            [&](const std::vector<std::size_t> &indices, std::size_t begin, std::size_t end,
                const std::function<Eigen::MatrixXf(const Eigen::MatrixXf &)> &outputGradient,
                std::vector<float> &gradient)
            { network.backward(batchOf(indices, begin, end), outputGradient, gradient); });

        model.metricsJson =
            heldOutMetricsJson(dataset, split, outcome.testScores, options.task == PredictionTask::Regress);
        model.trainingJson = training::fitRecord(dataset, split, options, outcome).dump();
        result.history = outcome.history;
        result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
        result.graphsPerSecond = outcome.trainingSeconds > 0
                                     ? static_cast<double>(outcome.examplesSeen) / outcome.trainingSeconds
                                     : 0.0;
        return result;
    }
} // namespace ompl_portfolio
