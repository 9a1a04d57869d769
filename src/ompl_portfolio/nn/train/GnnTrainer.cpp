// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_portfolio/nn/train/GnnTrainer.h"

#include "ompl_portfolio/core/Error.h"
#include "ompl_portfolio/core/SplitMix64.h"
#include "ompl_portfolio/eval/HeldOutMetrics.h"
#include "ompl_portfolio/eval/SelectionMetrics.h"

#include "../ModelDocument.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

namespace ompl_portfolio
{
    namespace
    {
        using Clock = std::chrono::steady_clock;

        /// Adam (Kingma & Ba 2015) over one flat parameter vector.
        class Adam
        {
        public:
            Adam(std::size_t size, double learningRate) : rate_(learningRate), m_(size, 0.0f), v_(size, 0.0f)
            {
            }

            void step(std::vector<float> &parameters, const std::vector<float> &gradient)
            {
                ++t_;
                const double c1 = 1.0 - std::pow(kBeta1, t_), c2 = 1.0 - std::pow(kBeta2, t_);
                for (std::size_t i = 0; i < parameters.size(); ++i)
                {
                    m_[i] = static_cast<float>(kBeta1 * m_[i] + (1.0 - kBeta1) * gradient[i]);
                    v_[i] = static_cast<float>(kBeta2 * v_[i] + (1.0 - kBeta2) * gradient[i] * gradient[i]);
                    const double mHat = m_[i] / c1, vHat = v_[i] / c2;
                    parameters[i] -= static_cast<float>(rate_ * mHat / (std::sqrt(vHat) + kEpsilon));
                }
            }

        private:
            static constexpr double kBeta1 = 0.9, kBeta2 = 0.999, kEpsilon = 1e-8;
            double rate_;
            int t_{0};
            std::vector<float> m_, v_;
        };

        /// The training examples, graphs normalised once.
        struct Examples
        {
            std::vector<WorkspaceGraph> graphs;
            Eigen::MatrixXf targets; ///< problems x planners: standardised log times
            std::vector<int> fastest;
        };

        GraphBatch batchOf(const Examples &examples, const std::vector<std::size_t> &indices,
                           std::size_t begin, std::size_t end)
        {
            GraphBatch batch;
            for (std::size_t i = begin; i < end; ++i)
                batch.add(examples.graphs[indices[i]]);
            return batch;
        }

        /// Loss of a batch's outputs and its gradient with respect to them.
        /// Loss of a batch's outputs and its gradient with respect to them. For regression, the
        /// mean squared error of the standardised log times plus `relativeWeight` times the mean
        /// squared error of the log-time residuals centred per problem: that term only sees how
        /// the planners of one problem compare, which is what the selector uses.
        double lossAndGradient(PredictionTask task, const Eigen::MatrixXf &outputs, const Examples &examples,
                               const std::vector<std::size_t> &indices, std::size_t begin,
                               Eigen::MatrixXf *gradient, double relativeWeight = 0.0,
                               const Eigen::VectorXf *outputScale = nullptr)
        {
            const int g = static_cast<int>(outputs.rows()), p = static_cast<int>(outputs.cols());
            if (gradient)
                gradient->resize(g, p);
            double loss = 0.0;
            for (int i = 0; i < g; ++i)
            {
                const std::size_t example = indices[begin + static_cast<std::size_t>(i)];
                if (task == PredictionTask::Regress)
                {
                    const Eigen::RowVectorXf diff =
                        outputs.row(i) - examples.targets.row(static_cast<long>(example));
                    loss += diff.squaredNorm() / (g * p);
                    if (gradient)
                        gradient->row(i) = 2.0f * diff / static_cast<float>(g * p);
                    if (relativeWeight > 0.0 && outputScale)
                    {
                        // Residuals in log seconds, centred over the problem's planners.
                        Eigen::RowVectorXf logResidual = diff.cwiseProduct(outputScale->transpose());
                        logResidual.array() -= logResidual.mean();
                        loss += relativeWeight * logResidual.squaredNorm() / (g * p);
                        if (gradient)
                            gradient->row(i) += static_cast<float>(2.0 * relativeWeight / (g * p)) *
                                                logResidual.cwiseProduct(outputScale->transpose());
                    }
                }
                else
                {
                    const float top = outputs.row(i).maxCoeff();
                    const Eigen::RowVectorXf e = (outputs.row(i).array() - top).exp();
                    const float sum = e.sum();
                    const int label = examples.fastest[example];
                    loss += -(outputs(i, label) - top - std::log(sum)) / g;
                    if (gradient)
                    {
                        gradient->row(i) = e / sum;
                        (*gradient)(i, label) -= 1.0f;
                        gradient->row(i) /= static_cast<float>(g);
                    }
                }
            }
            return loss;
        }
    } // namespace

    double logTimeTarget(double meanSeconds)
    {
        return std::log(std::max(meanSeconds, 1e-5));
    }

    TrainResult trainGnn(const RuntimeDataset &dataset, const TrainOptions &options)
    {
        if (dataset.problems.empty())
            throw Error("no labelled problems to train on");
        if (options.epochs < 1 || options.batchSize < 1 || !(options.learningRate > 0) ||
            options.patience < 1)
            throw Error("training options: epochs, batch size, learning rate and patience must be positive");
        const auto started = Clock::now();
        const int planners = static_cast<int>(dataset.planners.size());

        GnnArchitecture architecture;
        architecture.nodeFeatures = featureCount(options.graph.schema);
        architecture.edgeConv = options.edgeConv;
        architecture.head = options.head;
        architecture.outputs = planners;
        TrainResult result{
            GnnModel(architecture, options.graph, options.task, dataset.planners), {}, {}, 0.0, 0.0};
        GnnModel &model = result.model;
        result.split =
            splitByProblem(dataset, options.splitSeed, options.testFraction, options.validationFraction);
        const DatasetSplit &split = result.split;
        if (split.train.empty() || split.validation.empty())
            throw Error("too few problems for a train/validation split");

        // Graphs, then standardisation fitted on the training split only.
        Examples examples;
        examples.targets.resize(static_cast<long>(dataset.problems.size()), planners);
        for (std::size_t i = 0; i < dataset.problems.size(); ++i)
        {
            const LabelledProblem &lp = dataset.problems[i];
            examples.graphs.push_back(buildGraph(lp.problem.scene(), options.graph));
            for (int p = 0; p < planners; ++p)
                examples.targets(static_cast<long>(i), p) =
                    static_cast<float>(logTimeTarget(lp.meanSeconds[static_cast<std::size_t>(p)]));
            examples.fastest.push_back(static_cast<int>(lp.fastest()));
        }
        {
            const int f = architecture.nodeFeatures;
            Eigen::VectorXd sum = Eigen::VectorXd::Zero(f), squares = Eigen::VectorXd::Zero(f);
            double nodes = 0;
            Eigen::VectorXd tSum = Eigen::VectorXd::Zero(planners),
                            tSquares = Eigen::VectorXd::Zero(planners);
            for (std::size_t i : split.train)
            {
                const Eigen::MatrixXd x = examples.graphs[i].features.cast<double>();
                sum += x.colwise().sum().transpose();
                squares += x.array().square().colwise().sum().matrix().transpose();
                nodes += static_cast<double>(x.rows());
                const Eigen::VectorXd t =
                    examples.targets.row(static_cast<long>(i)).transpose().cast<double>();
                tSum += t;
                tSquares += t.array().square().matrix();
            }
            const double n = static_cast<double>(split.train.size());
            for (int c = 0; c < f; ++c)
            {
                const double mean = sum[c] / nodes, var = squares[c] / nodes - mean * mean;
                model.featureMean[c] = static_cast<float>(mean);
                model.featureScale[c] = static_cast<float>(var > 1e-12 ? std::sqrt(var) : 1.0);
            }
            for (int p = 0; p < planners; ++p)
            {
                const double mean = tSum[p] / n, var = tSquares[p] / n - mean * mean;
                model.outputOffset[p] = static_cast<float>(mean);
                model.outputScale[p] = static_cast<float>(var > 1e-12 ? std::sqrt(var) : 1.0);
            }
            for (WorkspaceGraph &graph : examples.graphs)
                for (int c = 0; c < f; ++c)
                    graph.features.col(c) =
                        (graph.features.col(c).array() - model.featureMean[c]) / model.featureScale[c];
            for (int p = 0; p < planners; ++p)
                examples.targets.col(p) =
                    (examples.targets.col(p).array() - model.outputOffset[p]) / model.outputScale[p];
        }

        GnnNetwork &network = model.network();
        network.initialize(options.seed);
        Adam adam(network.parameters().size(), options.learningRate);
        std::vector<float> gradient(network.parameters().size());
        std::vector<float> best = network.parameters();
        double bestLoss = std::numeric_limits<double>::infinity();
        int sinceBest = 0;
        std::size_t graphsSeen = 0;
        double trainingSeconds = 0.0;

        // Scores of a set of problems in "lower is faster" form, for selection metrics.
        auto evaluate = [&](const std::vector<std::size_t> &indices, double *loss)
        {
            std::vector<std::vector<double>> scores, times;
            double total = 0.0;
            for (std::size_t begin = 0; begin < indices.size(); begin += 256)
            {
                const std::size_t end = std::min(indices.size(), begin + 256);
                const GraphBatch batch = batchOf(examples, indices, begin, end);
                const Eigen::MatrixXf out = network.forward(batch);
                total += lossAndGradient(options.task, out, examples, indices, begin, nullptr,
                                         options.relativeWeight, &model.outputScale) *
                         static_cast<double>(end - begin);
                for (int i = 0; i < out.rows(); ++i)
                {
                    std::vector<double> s(static_cast<std::size_t>(planners));
                    for (int p = 0; p < planners; ++p)
                        s[static_cast<std::size_t>(p)] =
                            options.task == PredictionTask::Regress
                                ? out(i, p) * model.outputScale[p] + model.outputOffset[p]
                                : -out(i, p);
                    scores.push_back(std::move(s));
                    times.push_back(
                        dataset.problems[indices[begin + static_cast<std::size_t>(i)]].meanSeconds);
                }
            }
            if (loss)
                *loss = total / static_cast<double>(indices.size());
            return std::make_pair(selectionQuality(scores, times), scores);
        };

        std::vector<std::size_t> order = split.train;
        for (int epoch = 1; epoch <= options.epochs; ++epoch)
        {
            const auto epochStart = Clock::now();
            SplitMix64 shuffle(options.seed * 0x9e3779b97f4a7c15ULL + static_cast<std::uint64_t>(epoch));
            for (std::size_t i = order.size(); i > 1; --i)
                std::swap(order[i - 1], order[shuffle.next() % i]);
            double trainLoss = 0.0;
            for (std::size_t begin = 0; begin < order.size();
                 begin += static_cast<std::size_t>(options.batchSize))
            {
                const std::size_t end =
                    std::min(order.size(), begin + static_cast<std::size_t>(options.batchSize));
                const GraphBatch batch = batchOf(examples, order, begin, end);
                std::fill(gradient.begin(), gradient.end(), 0.0f);
                double batchLoss = 0.0;
                network.backward(
                    batch,
                    [&](const Eigen::MatrixXf &outputs)
                    {
                        Eigen::MatrixXf d;
                        batchLoss = lossAndGradient(options.task, outputs, examples, order, begin, &d,
                                                    options.relativeWeight, &model.outputScale);
                        return d;
                    },
                    gradient);
                adam.step(network.parameters(), gradient);
                trainLoss += batchLoss * static_cast<double>(end - begin);
                graphsSeen += end - begin;
            }
            trainingSeconds += std::chrono::duration<double>(Clock::now() - epochStart).count();
            EpochReport report;
            report.epoch = epoch;
            report.trainLoss = trainLoss / static_cast<double>(order.size());
            const auto [quality, scores] = evaluate(split.validation, &report.validationLoss);
            report.validationSelectedSeconds = quality.selectedSeconds;
            report.validationAccuracy = quality.accuracy;
            report.seconds = std::chrono::duration<double>(Clock::now() - epochStart).count();
            report.improved = report.validationLoss < bestLoss;
            if (!std::isfinite(report.trainLoss))
                throw Error("training diverged (non-finite loss) at epoch " + std::to_string(epoch) +
                            "; lower the learning rate");
            if (report.improved)
            {
                bestLoss = report.validationLoss;
                best = network.parameters();
                sinceBest = 0;
            }
            else
                ++sinceBest;
            result.history.push_back(report);
            if (options.onEpoch)
                options.onEpoch(report);
            if (sinceBest >= options.patience)
                break;
        }
        network.parameters() = best;

        // Held-out metrics, stored in the model.
        {
            const auto scores = evaluate(split.test, nullptr).second;
            model.metricsJson =
                heldOutMetricsJson(dataset, split, scores, options.task == PredictionTask::Regress);
        }
        nlohmann::ordered_json training = trainingRecord(dataset, split, options.splitSeed,
                                                         options.testFraction, options.validationFraction);
        training["seed"] = options.seed;
        training["epochs_run"] = result.history.size();
        training["batch_size"] = options.batchSize;
        training["learning_rate"] = options.learningRate;
        training["relative_weight"] = options.relativeWeight;
        training["best_validation_loss"] = bestLoss;
        model.trainingJson = training.dump();

        result.seconds = std::chrono::duration<double>(Clock::now() - started).count();
        result.graphsPerSecond =
            trainingSeconds > 0 ? static_cast<double>(graphsSeen) / trainingSeconds : 0.0;
        return result;
    }
} // namespace ompl_portfolio
