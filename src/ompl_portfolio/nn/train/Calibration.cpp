// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_portfolio/nn/train/Calibration.h"

#include "ompl_portfolio/core/Error.h"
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
        result.record = calibrateApplicability(dataset, split, space);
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
