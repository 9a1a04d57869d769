// SPDX-License-Identifier: BSD-3-Clause
#include "TrainingLoop.h"

#include "ompl_portfolio/core/Error.h"
#include "ompl_portfolio/core/SplitMix64.h"
#include "ompl_portfolio/dataset/SelectionMetrics.h"

#include "TrainingRecord.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

namespace ompl_portfolio
{
    double logTimeTarget(double meanSeconds)
    {
        return std::log(std::max(meanSeconds, 1e-5));
    }
} // namespace ompl_portfolio

namespace ompl_portfolio::training
{
    namespace
    {
        using Clock = std::chrono::steady_clock;

        /// Loss of a batch's outputs and its gradient with respect to them. For regression, the
        /// mean squared error of the standardised log times plus `relativeWeight` times the mean
        /// squared error of the log-time residuals centred per problem: that term only sees how
        /// the planners of one problem compare, which is what the selector uses.
        double lossAndGradient(PredictionTask task, const Eigen::MatrixXf &outputs, const Targets &targets,
                               const std::vector<std::size_t> &indices, std::size_t begin,
                               Eigen::MatrixXf *gradient, double relativeWeight)
        {
            const Eigen::VectorXf &outputScale = targets.scale;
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
                        outputs.row(i) - targets.standardised.row(static_cast<long>(example));
                    loss += diff.squaredNorm() / (g * p);
                    if (gradient)
                        gradient->row(i) = 2.0f * diff / static_cast<float>(g * p);
                    if (relativeWeight > 0.0)
                    {
                        // Residuals in log seconds, centred over the problem's planners.
                        Eigen::RowVectorXf logResidual = diff.cwiseProduct(outputScale.transpose());
                        logResidual.array() -= logResidual.mean();
                        loss += relativeWeight * logResidual.squaredNorm() / (g * p);
                        if (gradient)
                            gradient->row(i) += static_cast<float>(2.0 * relativeWeight / (g * p)) *
                                                logResidual.cwiseProduct(outputScale.transpose());
                    }
                }
                else
                {
                    const float top = outputs.row(i).maxCoeff();
                    const Eigen::RowVectorXf e = (outputs.row(i).array() - top).exp();
                    const float sum = e.sum();
                    const int label = targets.fastest[example];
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

    Adam::Adam(std::size_t size, double learningRate) : rate_(learningRate), m_(size, 0.0f), v_(size, 0.0f) {}

    void Adam::step(std::vector<float> &parameters, const std::vector<float> &gradient)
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

    Targets fitTargets(const RuntimeDataset &dataset, const std::vector<std::size_t> &train)
    {
        const int planners = static_cast<int>(dataset.planners.size());
        Targets targets;
        targets.standardised.resize(static_cast<long>(dataset.problems.size()), planners);
        for (std::size_t i = 0; i < dataset.problems.size(); ++i)
        {
            const LabelledProblem &lp = dataset.problems[i];
            for (int p = 0; p < planners; ++p)
                targets.standardised(static_cast<long>(i), p) =
                    static_cast<float>(logTimeTarget(lp.meanSeconds[static_cast<std::size_t>(p)]));
            targets.fastest.push_back(static_cast<int>(lp.fastest()));
        }
        Eigen::VectorXd sum = Eigen::VectorXd::Zero(planners), squares = Eigen::VectorXd::Zero(planners);
        for (std::size_t i : train)
        {
            const Eigen::VectorXd t =
                targets.standardised.row(static_cast<long>(i)).transpose().cast<double>();
            sum += t;
            squares += t.array().square().matrix();
        }
        const double n = static_cast<double>(train.size());
        targets.offset.resize(planners);
        targets.scale.resize(planners);
        for (int p = 0; p < planners; ++p)
        {
            const double mean = sum[p] / n, var = squares[p] / n - mean * mean;
            targets.offset[p] = static_cast<float>(mean);
            targets.scale[p] = static_cast<float>(var > 1e-12 ? std::sqrt(var) : 1.0);
        }
        for (int p = 0; p < planners; ++p)
            targets.standardised.col(p) =
                (targets.standardised.col(p).array() - targets.offset[p]) / targets.scale[p];
        return targets;
    }

    void checkFitOptions(const FitOptions &options)
    {
        if (options.epochs < 1 || options.batchSize < 1 || !(options.learningRate > 0) ||
            options.patience < 1)
            throw Error("training options: epochs, batch size, learning rate and patience must be positive");
    }

    Outcome fit(const RuntimeDataset &dataset, const DatasetSplit &split, const FitOptions &options,
                const Targets &targets, std::vector<float> &parameters, const ForwardRange &forward,
                const BackwardRange &backward)
    {
        checkFitOptions(options);
        if (split.train.empty() || split.validation.empty())
            throw Error("too few problems for a train/validation split");
        const int planners = static_cast<int>(dataset.planners.size());
        Adam adam(parameters.size(), options.learningRate);
        std::vector<float> gradient(parameters.size());
        std::vector<float> best = parameters;
        Outcome outcome;
        double bestLoss = std::numeric_limits<double>::infinity();
        int sinceBest = 0;

        // Scores of a set of problems in "lower is faster" form, for selection metrics.
        auto evaluate = [&](const std::vector<std::size_t> &indices, double *loss)
        {
            std::vector<std::vector<double>> scores, times;
            double total = 0.0;
            for (std::size_t begin = 0; begin < indices.size(); begin += 256)
            {
                const std::size_t end = std::min(indices.size(), begin + 256);
                const Eigen::MatrixXf out = forward(indices, begin, end);
                total += lossAndGradient(options.task, out, targets, indices, begin, nullptr,
                                         options.relativeWeight) *
                         static_cast<double>(end - begin);
                for (int i = 0; i < out.rows(); ++i)
                {
                    std::vector<double> s(static_cast<std::size_t>(planners));
                    for (int p = 0; p < planners; ++p)
                        s[static_cast<std::size_t>(p)] =
                            options.task == PredictionTask::Regress
                                ? out(i, p) * targets.scale[p] + targets.offset[p]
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
        outcome.trainExamples = order.size();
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
                std::fill(gradient.begin(), gradient.end(), 0.0f);
                double batchLoss = 0.0;
                backward(
                    order, begin, end,
                    [&](const Eigen::MatrixXf &outputs)
                    {
                        Eigen::MatrixXf d;
                        batchLoss = lossAndGradient(options.task, outputs, targets, order, begin, &d,
                                                    options.relativeWeight);
                        return d;
                    },
                    gradient);
                adam.step(parameters, gradient);
                trainLoss += batchLoss * static_cast<double>(end - begin);
                outcome.examplesSeen += end - begin;
            }
            outcome.trainingSeconds += std::chrono::duration<double>(Clock::now() - epochStart).count();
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
                best = parameters;
                sinceBest = 0;
            }
            else
                ++sinceBest;
            outcome.history.push_back(report);
            if (options.onEpoch)
                options.onEpoch(report);
            if (sinceBest >= options.patience)
                break;
        }
        parameters = best;
        outcome.bestValidationLoss = bestLoss;
        outcome.testScores = evaluate(split.test, nullptr).second;
        return outcome;
    }

    nlohmann::ordered_json fitRecord(const RuntimeDataset &dataset, const DatasetSplit &split,
                                     const FitOptions &options, const Outcome &outcome)
    {
        nlohmann::ordered_json training = trainingRecord(dataset, split, options.splitSeed,
                                                         options.testFraction, options.validationFraction);
        training["seed"] = options.seed;
        training["epochs_run"] = outcome.history.size();
        training["batch_size"] = options.batchSize;
        training["learning_rate"] = options.learningRate;
        training["relative_weight"] = options.relativeWeight;
        training["best_validation_loss"] = outcome.bestValidationLoss;
        // Only when used, so a model trained without augmentation keeps the bytes it had before.
        if (options.augmentation != Augmentation::None)
        {
            training["augment"] = toString(options.augmentation);
            training["augmented_train_examples"] = outcome.trainExamples;
        }
        return training;
    }
} // namespace ompl_portfolio::training
