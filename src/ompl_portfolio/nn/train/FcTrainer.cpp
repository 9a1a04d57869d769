// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_portfolio/nn/train/FcTrainer.h"

#include "ompl_portfolio/core/Error.h"
#include "ompl_portfolio/nn/train/Augmentation.h"
#include "ompl_portfolio/nn/train/HeldOutMetrics.h"
#include "ompl_portfolio/scene/OccupancyGrid.h"

#include "TrainingLoop.h"

#include <chrono>

namespace ompl_portfolio
{
    FcTrainResult trainFc(const RuntimeDataset &dataset, const FcTrainOptions &options)
    {
        if (dataset.problems.empty())
            throw Error("no labelled problems to train on");
        training::checkFitOptions(options);
        if (options.grid.resolution < 1 || options.grid.resolution > 1024 || options.grid.samples < 1 ||
            options.grid.samples > 64)
            throw Error(
                "training options: the grid needs 1 to 1024 cells a side and 1 to 64 samples per cell");
        const auto started = std::chrono::steady_clock::now();

        FcArchitecture architecture;
        architecture.gridInputs = options.grid.resolution * options.grid.resolution;
        architecture.gridBranch = options.gridBranch;
        architecture.poseBranch = options.poseBranch;
        architecture.trunk = options.trunk;
        architecture.outputs = static_cast<int>(dataset.planners.size());
        FcTrainResult result{
            FcModel(architecture, options.grid, options.task, dataset.planners), {}, {}, 0.0, 0.0};
        FcModel &model = result.model;
        result.split =
            splitByProblem(dataset, options.splitSeed, options.testFraction, options.validationFraction);
        const DatasetSplit &split = result.split;

        // What the network fits: the labelled problems plus, if asked, images of the training ones.
        // Original indices keep their problems, so `split` still names the validation and test sides.
        const AugmentedExamples augmented = augmentedExamples(dataset, split, options.augmentation);
        const RuntimeDataset &examples = augmented.dataset;
        const DatasetSplit &fitSplit = augmented.split;

        // Inputs of every problem, computed once; one row per problem.
        const long problems = static_cast<long>(examples.problems.size());
        Eigen::MatrixXf grids(problems, architecture.gridInputs), poses(problems, 6);
        for (long i = 0; i < problems; ++i)
        {
            const Scene scene = examples.problems[static_cast<std::size_t>(i)].problem->scene();
            const std::vector<float> grid = occupancyGrid(scene, options.grid);
            grids.row(i) = Eigen::Map<const Eigen::RowVectorXf>(grid.data(), architecture.gridInputs);
            poses.row(i) = Eigen::Map<const Eigen::RowVectorXf>(normalisedStartGoal(scene).data(), 6);
        }
        const training::Targets targets = training::fitTargets(examples, fitSplit.train);
        model.outputOffset = targets.offset;
        model.outputScale = targets.scale;

        FcNetwork &network = model.network();
        network.initialize(options.seed);
        auto rows = [](const Eigen::MatrixXf &all, const std::vector<std::size_t> &indices, std::size_t begin,
                       std::size_t end)
        {
            Eigen::MatrixXf picked(static_cast<long>(end - begin), all.cols());
            for (std::size_t k = begin; k < end; ++k)
                picked.row(static_cast<long>(k - begin)) = all.row(static_cast<long>(indices[k]));
            return picked;
        };
        const training::Outcome outcome = training::fit(
            examples, fitSplit, options, targets, network.parameters(),
            [&](const std::vector<std::size_t> &indices, std::size_t begin, std::size_t end)
            { return network.forward(rows(grids, indices, begin, end), rows(poses, indices, begin, end)); },
            [&](const std::vector<std::size_t> &indices, std::size_t begin, std::size_t end,
                const std::function<Eigen::MatrixXf(const Eigen::MatrixXf &)> &outputGradient,
                std::vector<float> &gradient)
            {
                network.backward(rows(grids, indices, begin, end), rows(poses, indices, begin, end),
                                 outputGradient, gradient);
            });

        model.metricsJson =
            heldOutMetricsJson(dataset, split, outcome.testScores, options.task == PredictionTask::Regress);
        nlohmann::ordered_json training = training::fitRecord(dataset, split, options, outcome);
        model.trainingJson = training.dump();
        result.history = outcome.history;
        result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
        result.examplesPerSecond = outcome.trainingSeconds > 0
                                       ? static_cast<double>(outcome.examplesSeen) / outcome.trainingSeconds
                                       : 0.0;
        return result;
    }
} // namespace ompl_portfolio
