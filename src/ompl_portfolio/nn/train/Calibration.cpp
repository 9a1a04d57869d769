// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_portfolio/nn/train/Calibration.h"

#include "ompl_portfolio/core/Error.h"
#include "ompl_portfolio/dataset/Bootstrap.h"
#include "ompl_portfolio/dataset/LabelDatabase.h"
#include "ompl_portfolio/dataset/RuntimeDataset.h"
#include "ompl_portfolio/graph/ProblemFeatures.h"
#include "ompl_portfolio/nn/RuntimePredictor.h"
#include "ompl_portfolio/problems/Problem.h"
#include "../ModelDocument.h"

#include <nlohmann/json.hpp>
#include <Eigen/Cholesky>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace ompl_portfolio
{
    using nlohmann::ordered_json;

    namespace
    {
        std::vector<double> featuresOf(const Scene &scene)
        {
            const std::vector<float> f = handMadeFeatures(scene);
            return std::vector<double>(f.begin(), f.end());
        }
    } // namespace

    Applicability calibrateApplicability(const RuntimeDataset &dataset, const DatasetSplit &split,
                                         const std::string &stateSpace)
    {
        if (split.train.empty() || split.validation.empty())
            throw Error("calibration needs problems on the training and the validation split (train " +
                        std::to_string(split.train.size()) + ", validation " +
                        std::to_string(split.validation.size()) + ")");
        if (!(dataset.timeoutSeconds > 0.0))
            throw Error("the label database records no timeout_s; the label range is unknown");
        Applicability a;
        a.stateSpace = stateSpace;
        const FeatureSet set = featureSetOf(dataset.problems[split.train.front()].problem->scene());
        a.featureNames = handMadeFeatureNames(set);
        a.dataFingerprint = dataset.fingerprint;
        a.trainProblems = split.train.size();
        a.validationProblems = split.validation.size();
        const std::size_t n = a.featureNames.size();

        std::vector<std::vector<double>> train;
        a.sceneKinds.clear();
        a.labelMinSeconds = dataset.timeoutSeconds;
        for (std::size_t index : split.train)
        {
            const LabelledProblem &p = dataset.problems[index];
            const Scene scene = p.problem->scene();
            const std::string kind = sceneKind(scene);
            if (featureSetOf(scene) != set ||
                (set == FeatureSet::Planar && !a.sceneKinds.empty() && a.sceneKinds.front() != kind))
                throw Error("the training split mixes " + kind + " scenes with " + a.sceneKinds.front() +
                            " ones");
            if (std::find(a.sceneKinds.begin(), a.sceneKinds.end(), kind) == a.sceneKinds.end())
                a.sceneKinds.push_back(kind);
            train.push_back(featuresOf(scene));
            for (double t : p.meanSeconds)
                if (t > 0.0)
                    a.labelMinSeconds = std::min(a.labelMinSeconds, t);
        }
        std::sort(a.sceneKinds.begin(), a.sceneKinds.end());
        a.labelMaxSeconds = dataset.timeoutSeconds;

        a.featureMin.assign(n, std::numeric_limits<double>::infinity());
        a.featureMax.assign(n, -std::numeric_limits<double>::infinity());
        a.featureMean.assign(n, 0.0);
        for (const auto &x : train)
            for (std::size_t i = 0; i < n; ++i)
            {
                a.featureMin[i] = std::min(a.featureMin[i], x[i]);
                a.featureMax[i] = std::max(a.featureMax[i], x[i]);
                a.featureMean[i] += x[i] / static_cast<double>(train.size());
            }
        a.featureScale.assign(n, 1.0);
        for (std::size_t i = 0; i < n; ++i)
        {
            double variance = 0.0;
            for (const auto &x : train)
                variance += (x[i] - a.featureMean[i]) * (x[i] - a.featureMean[i]);
            variance /= static_cast<double>(std::max<std::size_t>(1, train.size() - 1));
            // A constant feature keeps scale 1: the range check already pins it.
            if (std::sqrt(variance) > 1e-9 * std::max(1.0, std::abs(a.featureMean[i])))
                a.featureScale[i] = std::sqrt(variance);
        }
        const Eigen::Index m = static_cast<Eigen::Index>(n);
        Eigen::MatrixXd covariance = Eigen::MatrixXd::Zero(m, m);
        for (const auto &x : train)
        {
            Eigen::VectorXd z(m);
            for (Eigen::Index i = 0; i < m; ++i)
                z[i] = (x[static_cast<std::size_t>(i)] - a.featureMean[static_cast<std::size_t>(i)]) /
                       a.featureScale[static_cast<std::size_t>(i)];
            covariance += z * z.transpose();
        }
        covariance /= static_cast<double>(std::max<std::size_t>(1, train.size() - 1));
        const Eigen::MatrixXd shrunk =
            (1.0 - a.shrinkage) * covariance + a.shrinkage * Eigen::MatrixXd::Identity(m, m);
        a.precision = shrunk.ldlt().solve(Eigen::MatrixXd::Identity(m, m));
        a.precision = 0.5 * (a.precision + a.precision.transpose()).eval();

        // Both thresholds from the validation split: no validation problem is outside, with the
        // same margin on the distance and on how far a feature may leave its training range.
        double largest = 0.0, needed = 0.0;
        for (std::size_t index : split.validation)
        {
            const std::vector<float> f = handMadeFeatures(dataset.problems[index].problem->scene());
            largest = std::max(largest, a.distance(f));
            for (std::size_t i = 0; i < n; ++i)
            {
                const double span = a.featureMax[i] - a.featureMin[i];
                const double outside = std::max({0.0, a.featureMin[i] - f[i], f[i] - a.featureMax[i]});
                if (outside > 0.0 && span > 0.0)
                    needed = std::max(needed, outside / span);
            }
        }
        a.distanceThreshold = a.thresholdMargin * largest;
        a.rangeTolerance = std::max(a.rangeTolerance, a.thresholdMargin * needed);
        return a;
    }

    AugmentedExamples calibrationExamples(const RuntimeDataset &dataset, const DatasetSplit &split,
                                          Augmentation augmentation)
    {
        AugmentedExamples examples = augmentedExamples(dataset, split, augmentation);
        examples.split.test.clear();
        if (augmentation == Augmentation::None)
            return examples;
        // The validation problems' copies: made as training copies of a split whose training side
        // is the validation side, then appended after the training copies.
        DatasetSplit validationAsTrain;
        validationAsTrain.train = split.validation;
        const AugmentedExamples copies = augmentedExamples(dataset, validationAsTrain, augmentation);
        for (std::size_t k = split.validation.size(); k < copies.split.train.size(); ++k)
        {
            examples.split.validation.push_back(examples.dataset.problems.size());
            examples.dataset.problems.push_back(copies.dataset.problems[copies.split.train[k]]);
        }
        return examples;
    }

    const std::vector<double> &switchMarginCandidates()
    {
        static const std::vector<double> margins{1.0, 1.25, 1.5, 2.0, 3.0, 5.0, 10.0,
                                                 std::numeric_limits<double>::infinity()};
        return margins;
    }

    void chooseSwitchMargin(const RuntimePredictor &predictor, const RuntimeDataset &dataset,
                            const DatasetSplit &split, Applicability &record)
    {
        if (split.train.empty() || split.validation.empty())
            throw Error("choosing the switch margin needs problems on the training and the validation split");
        const std::vector<std::string> &own = predictor.planners();
        record.preferredPlanner = dataset.planners.at(singleBestRanking(dataset, split.train).front());
        record.unsolvedRunFraction.clear();
        for (std::size_t d = 0; d < dataset.planners.size(); ++d)
        {
            double runs = 0.0, unsolved = 0.0;
            for (std::size_t index : split.train)
            {
                runs += dataset.problems[index].runs[d];
                unsolved += dataset.problems[index].runs[d] - dataset.problems[index].solvedRuns[d];
            }
            record.unsolvedRunFraction[dataset.planners[d]] = runs > 0.0 ? unsolved / runs : 0.0;
        }
        std::vector<std::size_t> column; // predictor score index -> dataset planner
        for (const std::string &name : own)
        {
            const auto it = std::find(dataset.planners.begin(), dataset.planners.end(), name);
            if (it == dataset.planners.end())
                throw Error("the model predicts planner '" + name + "', which the label data does not have");
            column.push_back(static_cast<std::size_t>(it - dataset.planners.begin()));
        }
        std::vector<std::vector<double>> predictions; // [validation problem][own planner]
        for (std::size_t index : split.validation)
        {
            std::vector<double> scores = predictor.predict(dataset.problems[index].problem->scene());
            if (predictor.predictsTime() && !record.clampLogSeconds(scores, own).empty())
                scores.clear(); // the planner would not use it: counts as the preferred planner
            predictions.push_back(std::move(scores));
        }
        const std::size_t preferred = static_cast<std::size_t>(
            std::find(dataset.planners.begin(), dataset.planners.end(), record.preferredPlanner) -
            dataset.planners.begin());
        record.switchMarginsTried = switchMarginCandidates();
        std::vector<std::vector<double>> picked; // [margin][validation problem]: the pick's mean time
        for (double margin : record.switchMarginsTried)
        {
            record.switchMargin = margin;
            std::vector<double> times;
            for (std::size_t k = 0; k < split.validation.size(); ++k)
            {
                std::vector<double> ranking = predictions[k];
                std::size_t pick = preferred;
                if (!ranking.empty())
                {
                    record.rankingScores(ranking, own, predictor.predictsTime());
                    pick = column[static_cast<std::size_t>(std::min_element(ranking.begin(), ranking.end()) -
                                                           ranking.begin())];
                }
                times.push_back(dataset.problems[split.validation[k]].meanSeconds[pick]);
            }
            picked.push_back(std::move(times));
        }
        // Paired resamples of the validation problems: how often each margin's total is below
        // the preferred planner's alone (the last candidate, which never switches).
        const auto resamples = bootstrapResamples(split.validation.size(), kSwitchResamples, kSwitchSeed);
        const std::vector<double> &never = picked.back();
        record.switchMarginTotals.clear();
        record.switchMarginConfidence.clear();
        for (const std::vector<double> &times : picked)
        {
            record.switchMarginTotals.push_back(std::accumulate(times.begin(), times.end(), 0.0));
            std::size_t below = 0;
            for (const std::vector<std::size_t> &draw : resamples)
            {
                double difference = 0.0;
                for (std::size_t k : draw)
                    difference += times[k] - never[k];
                below += difference < 0.0 ? 1 : 0;
            }
            record.switchMarginConfidence.push_back(static_cast<double>(below) /
                                                    static_cast<double>(resamples.size()));
        }
        // The lowest total among the margins that beat never switching with confidence; a larger
        // margin wins when its total is within 1 % of that (a switch must pay clearly).
        double lowest = record.switchMarginTotals.back();
        for (std::size_t i = 0; i < picked.size(); ++i)
            if (record.switchMarginConfidence[i] >= kSwitchConfidence)
                lowest = std::min(lowest, record.switchMarginTotals[i]);
        record.switchMargin = record.switchMarginsTried.back();
        for (std::size_t i = 0; i + 1 < picked.size(); ++i)
            if (record.switchMarginConfidence[i] >= kSwitchConfidence &&
                record.switchMarginTotals[i] <= 1.01 * lowest)
                record.switchMargin = record.switchMarginsTried[i]; // the largest such
    }

    Calibration calibrateModel(const std::string &modelText, const std::string &origin,
                               const LabelDatabase &db, const std::string &stateSpace)
    {
        const std::unique_ptr<RuntimePredictor> predictor = predictorFromText(modelText, origin); // validates
        const ordered_json j = ordered_json::parse(modelText);
        const ModelReader r(origin);
        const ordered_json &training = r.at(j, "training");
        const std::string fingerprint = r.string(training, "data_fingerprint", "training.");
        const ordered_json &seed = r.at(training, "split_seed", "training.");
        if (!seed.is_number_unsigned())
            r.fail("field 'training.split_seed' must be a non-negative integer");
        auto fraction = [&](const char *key)
        {
            const ordered_json &v = r.at(training, key, "training.");
            if (!v.is_number() || !(v.get<double>() > 0.0 && v.get<double>() < 1.0))
                r.fail(std::string("field 'training.") + key + "' must be a number in (0, 1)");
            return v.get<double>();
        };
        const double testFraction = fraction("test_fraction"),
                     validationFraction = fraction("validation_fraction");

        const RuntimeDataset dataset = loadDataset(db, predictor->planners());
        if (dataset.fingerprint != fingerprint)
            throw Error("model '" + origin + "' was trained on data " + fingerprint + ", label database '" +
                        db.path() + "' holds data " + dataset.fingerprint + " for its planners");
        const DatasetSplit split =
            splitByProblem(dataset, seed.get<std::uint64_t>(), testFraction, validationFraction);

        Calibration result;
        const std::string space =
            !stateSpace.empty() || split.train.empty()
                ? stateSpace
                : stateSpaceName(
                      *dataset.problems[split.train.front()].problem->planningContext().si->getStateSpace());
        Augmentation augmentation = Augmentation::None;
        if (training.contains("augment"))
        {
            const std::string name = r.string(training, "augment", "training.");
            try
            {
                augmentation = augmentationFromString(name);
            }
            catch (const Error &e)
            {
                r.fail(std::string("field 'training.augment': ") + e.what());
            }
        }
        const AugmentedExamples examples = calibrationExamples(dataset, split, augmentation);
        result.record = calibrateApplicability(examples.dataset, examples.split, space);
        chooseSwitchMargin(*predictor, dataset, split, result.record);
        result.modelText = withApplicability(modelText, result.record, origin);
        predictorFromText(result.modelText, origin); // the written document must load as the same model
        result.testProblems = split.test.size();
        for (std::size_t index : split.test)
        {
            const Scene scene = dataset.problems[index].problem->scene();
            if (!result.record.outsideReason(scene, space).empty())
                ++result.testOutside;
        }
        return result;
    }
} // namespace ompl_portfolio
