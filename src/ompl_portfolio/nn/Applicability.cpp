// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_portfolio/nn/Applicability.h"

#include "ompl_portfolio/core/Error.h"
#include "ompl_portfolio/graph/ProblemFeatures.h"
#include "ompl_portfolio/robot/GroupStateSpace.h"
#include "ModelDocument.h"

#include <ompl/base/StateSpaceTypes.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace ompl_portfolio
{
    using nlohmann::ordered_json;

    namespace
    {
        std::string number(double value)
        {
            std::ostringstream out;
            out.precision(4);
            out << value;
            return out.str();
        }

        /// "planar scenes", "arm scenes of robot 'fetch'", ... for messages.
        std::string describeKind(const std::string &kind)
        {
            if (kind.rfind("arm:", 0) == 0)
                return "arm scenes of robot '" + kind.substr(4) + "'";
            return kind + " scenes";
        }

        std::string describeKinds(const std::vector<std::string> &kinds)
        {
            std::string text;
            for (const std::string &kind : kinds)
                text += (text.empty() ? "" : " and ") + describeKind(kind);
            return text;
        }

        /// Tolerance around [lo, hi]: a fraction of the span, never below a relative epsilon
        /// (a feature constant on the training split must still match exactly up to rounding).
        double toleranceOf(double lo, double hi, double fraction)
        {
            const double magnitude = std::max({1.0, std::abs(lo), std::abs(hi)});
            return std::max(fraction * (hi - lo), 1e-6 * magnitude);
        }

        /// Checked reading of the section; errors are "model 'ORIGIN': field 'applicability.x' ...".
        class SectionReader
        {
        public:
            explicit SectionReader(std::string origin) : origin_(std::move(origin)) {}

            [[noreturn]] void fail(const std::string &field, const std::string &what) const
            {
                throw Error("model '" + origin_ + "': field 'applicability" +
                            (field.empty() ? "" : "." + field) + "' " + what);
            }
            const ordered_json &at(const ordered_json &j, const std::string &path, const char *key) const
            {
                if (!j.is_object() || !j.contains(key))
                    fail(path + key, "is missing");
                return j.at(key);
            }
            double real(const ordered_json &j, const std::string &path, const char *key, double lo,
                        double hi) const
            {
                const ordered_json &v = at(j, path, key);
                if (!v.is_number() || !std::isfinite(v.get<double>()) || v.get<double>() < lo ||
                    v.get<double>() > hi)
                    fail(path + key, "must be a finite number in [" + number(lo) + ", " + number(hi) + "]");
                return v.get<double>();
            }
            std::size_t count(const ordered_json &j, const std::string &path, const char *key) const
            {
                const ordered_json &v = at(j, path, key);
                if (!v.is_number_unsigned() || v.get<unsigned long long>() > (1ULL << 40))
                    fail(path + key, "must be a non-negative integer");
                return static_cast<std::size_t>(v.get<unsigned long long>());
            }
            std::string text(const ordered_json &j, const std::string &path, const char *key) const
            {
                const ordered_json &v = at(j, path, key);
                if (!v.is_string())
                    fail(path + key, "must be a string");
                return v.get<std::string>();
            }
            std::vector<double> reals(const ordered_json &j, const std::string &path, const char *key,
                                      std::size_t size, bool positive) const
            {
                const ordered_json &v = at(j, path, key);
                if (!v.is_array() || v.size() != size)
                    fail(path + key, "must hold " + std::to_string(size) + " numbers");
                std::vector<double> values;
                for (const ordered_json &x : v)
                {
                    if (!x.is_number() || !std::isfinite(x.get<double>()) ||
                        (positive && !(x.get<double>() > 0.0)))
                        fail(path + key,
                             positive ? "must hold positive finite numbers" : "must hold finite numbers");
                    values.push_back(x.get<double>());
                }
                return values;
            }

        private:
            std::string origin_;
        };
    } // namespace

    std::string switchMarginText(double margin)
    {
        return std::isinf(margin) ? std::string("never") : number(margin);
    }

    std::string stateSpaceName(const ompl::base::StateSpace &space)
    {
        if (dynamic_cast<const robot::GroupStateSpace *>(&space))
            return "JointGroup";
        return stateSpaceTypeName(space.getType());
    }

    std::string stateSpaceTypeName(int type)
    {
        switch (type)
        {
        case ompl::base::STATE_SPACE_REAL_VECTOR:
            return "RealVector";
        case ompl::base::STATE_SPACE_SO2:
            return "SO2";
        case ompl::base::STATE_SPACE_SO3:
            return "SO3";
        case ompl::base::STATE_SPACE_SE2:
            return "SE2";
        case ompl::base::STATE_SPACE_SE3:
            return "SE3";
        case ompl::base::STATE_SPACE_TIME:
            return "Time";
        case ompl::base::STATE_SPACE_DISCRETE:
            return "Discrete";
        default:
            return "type " + std::to_string(type);
        }
    }

    double Applicability::distance(const std::vector<float> &features) const
    {
        const Eigen::Index n = static_cast<Eigen::Index>(featureMean.size());
        Eigen::VectorXd z(n);
        for (Eigen::Index i = 0; i < n; ++i)
        {
            const std::size_t k = static_cast<std::size_t>(i);
            z[i] = (static_cast<double>(features[k]) - featureMean[k]) / featureScale[k];
        }
        return std::sqrt(std::max(0.0, z.dot(precision * z)));
    }

    std::string Applicability::outsideReason(const Scene &scene, const std::string &space) const
    {
        const std::string kind = sceneKind(scene);
        if (std::find(sceneKinds.begin(), sceneKinds.end(), kind) == sceneKinds.end())
            return "the model was trained on " + describeKinds(sceneKinds) + ", this problem's scene is " +
                   (kind.rfind("arm:", 0) == 0
                        ? "of robot '" + kind.substr(4) + "', which no training problem had"
                        : kind);
        if (space != stateSpace)
            return "the model was trained in " + stateSpace + " state spaces, this problem's is " + space;
        std::vector<float> features;
        try
        {
            features = handMadeFeatures(scene);
        }
        catch (const std::exception &e)
        {
            return std::string("cannot compute the hand-made features (") + e.what() + ")";
        }
        for (std::size_t i = 0; i < featureNames.size(); ++i)
        {
            const double v = features[i], lo = featureMin[i], hi = featureMax[i];
            const double tolerance = toleranceOf(lo, hi, rangeTolerance);
            if (!std::isfinite(v) || v < lo - tolerance || v > hi + tolerance)
                return "feature '" + featureNames[i] + "' = " + number(v) +
                       " is outside the training range [" + number(lo) + ", " + number(hi) + "]";
        }
        const double d = distance(features);
        if (!(d <= distanceThreshold))
            return "Mahalanobis distance " + number(d) +
                   " of the hand-made features to the training set is above " + number(distanceThreshold) +
                   " (" + number(thresholdMargin) + " x the validation maximum)";
        return {};
    }

    std::string Applicability::clampLogSeconds(std::vector<double> &logSeconds,
                                               const std::vector<std::string> &planners) const
    {
        const double lo = std::log(labelMinSeconds), hi = std::log(labelMaxSeconds);
        const double absurd = std::log(absurdFactor), clamp = std::log(clampMargin);
        for (std::size_t i = 0; i < logSeconds.size(); ++i)
        {
            double &s = logSeconds[i];
            const std::string &name = i < planners.size() ? planners[i] : std::to_string(i);
            if (!std::isfinite(s))
                return "the model predicted a non-finite time for " + name;
            if (s > hi + absurd || s < lo - absurd)
                return "the model predicted " + number(std::exp(s)) + " s for " + name + ", more than " +
                       number(absurdFactor) + " x outside the label range [" + number(labelMinSeconds) +
                       ", " + number(labelMaxSeconds) + "] s";
            s = std::clamp(s, lo - clamp, hi + clamp);
        }
        return {};
    }

    void Applicability::rankingScores(std::vector<double> &scores, const std::vector<std::string> &planners,
                                      bool predictsTime) const
    {
        if (preferredPlanner.empty() || scores.size() != planners.size())
            return;
        if (predictsTime)
            for (std::size_t i = 0; i < scores.size(); ++i)
            {
                const auto fraction = unsolvedRunFraction.find(planners[i]);
                if (fraction != unsolvedRunFraction.end())
                    scores[i] = std::log(std::exp(scores[i]) + fraction->second * labelMaxSeconds);
            }
        const auto preferred = std::find(planners.begin(), planners.end(), preferredPlanner);
        if (preferred == planners.end())
            return;
        const auto index = static_cast<std::size_t>(preferred - planners.begin());
        const double lowest = *std::min_element(scores.begin(), scores.end());
        // Comparing the difference with log(margin) keeps an infinite margin exact and the
        // scores finite (Table II compares them across problems).
        if (scores[index] - lowest <= std::log(switchMargin))
            scores[index] = lowest - 1e-9 * std::max(1.0, std::abs(lowest));
    }

    std::string Applicability::toJsonText() const
    {
        ordered_json j;
        j["format"] = kFormat;
        const bool arm = !sceneKinds.empty() && sceneKinds.front().rfind("arm:", 0) == 0;
        j["scene"] = arm ? std::string("arm") : sceneKinds.front();
        if (arm)
        {
            std::vector<std::string> robots;
            for (const std::string &kind : sceneKinds)
                robots.push_back(kind.substr(4));
            j["robots"] = robots;
        }
        j["state_space"] = stateSpace;
        j["data_fingerprint"] = dataFingerprint;
        j["train_problems"] = trainProblems;
        j["validation_problems"] = validationProblems;
        j["features"] = {{"source", "hand-made"},
                         {"names", featureNames},
                         {"min", featureMin},
                         {"max", featureMax},
                         {"range_tolerance", rangeTolerance},
                         {"mean", featureMean},
                         {"scale", featureScale}};
        std::vector<double> flat(precision.data(), precision.data() + precision.size());
        j["distance"] = {{"kind", "mahalanobis"},
                         {"shrinkage", shrinkage},
                         {"precision", flat},
                         {"threshold", distanceThreshold},
                         {"threshold_margin", thresholdMargin}};
        j["labels"] = {{"min_s", labelMinSeconds},
                       {"max_s", labelMaxSeconds},
                       {"clamp_margin", clampMargin},
                       {"absurd_factor", absurdFactor}};
        if (!preferredPlanner.empty())
        {
            // JSON has no infinity: a margin that never switches is the word "never".
            const auto margin = [](double m) { return std::isinf(m) ? ordered_json("never") : ordered_json(m); };
            ordered_json tried = ordered_json::array();
            for (std::size_t i = 0; i < switchMarginsTried.size() && i < switchMarginTotals.size() &&
                                    i < switchMarginConfidence.size();
                 ++i)
                tried.push_back({{"margin", margin(switchMarginsTried[i])},
                                 {"validation_total_s", switchMarginTotals[i]},
                                 {"beats_never", switchMarginConfidence[i]}});
            j["switch"] = {{"preferred_planner", preferredPlanner},
                           {"margin", margin(switchMargin)},
                           {"unsolved_run_fraction", unsolvedRunFraction},
                           {"chosen_on", "validation"},
                           {"tried", tried}};
        }
        return j.dump();
    }

    Applicability Applicability::fromJsonText(const std::string &text, const std::string &origin)
    {
        const SectionReader r(origin);
        const ordered_json j = ordered_json::parse(text, nullptr, false);
        if (!j.is_object())
            r.fail("", "must be a JSON object");
        Applicability a;
        const std::string format = r.text(j, "", "format");
        if (format != kFormat)
            r.fail("format", "is '" + format + "', this program reads '" + std::string(kFormat) + "'");
        const std::string scene = r.text(j, "", "scene");
        if (scene != "planar" && scene != "spatial" && scene != "arm")
            r.fail("scene", "must be \"planar\", \"spatial\" or \"arm\"");
        a.sceneKinds.clear();
        if (scene == "arm")
        {
            const ordered_json &robots = r.at(j, "", "robots");
            if (!robots.is_array() || robots.empty())
                r.fail("robots", "must be a non-empty array of robot names");
            for (const ordered_json &robot : robots)
            {
                if (!robot.is_string() || robot.get<std::string>().empty())
                    r.fail("robots", "must hold robot names (non-empty strings)");
                a.sceneKinds.push_back("arm:" + robot.get<std::string>());
            }
        }
        else
            a.sceneKinds.push_back(scene);
        const FeatureSet set = scene == "arm" ? FeatureSet::Arm : FeatureSet::Planar;
        const std::vector<std::string> &expected = handMadeFeatureNames(set);
        a.stateSpace = r.text(j, "", "state_space");
        a.dataFingerprint = r.text(j, "", "data_fingerprint");
        a.trainProblems = r.count(j, "", "train_problems");
        a.validationProblems = r.count(j, "", "validation_problems");

        const ordered_json &f = r.at(j, "", "features");
        if (r.text(f, "features.", "source") != "hand-made")
            r.fail("features.source", "must be \"hand-made\"");
        const ordered_json &names = r.at(f, "features.", "names");
        if (!names.is_array() || names.size() != expected.size())
            r.fail("features.names", "must list the " + std::to_string(expected.size()) + " " +
                                         toString(set) + " hand-made features");
        for (std::size_t i = 0; i < names.size(); ++i)
        {
            if (!names[i].is_string() || names[i].get<std::string>() != expected[i])
                r.fail("features.names", std::string("must be the ") + toString(set) +
                                             " hand-made features of this program, in order (" +
                                             std::to_string(i) + ": expected '" + expected[i] + "')");
            a.featureNames.push_back(names[i].get<std::string>());
        }
        const std::size_t n = a.featureNames.size();
        a.featureMin = r.reals(f, "features.", "min", n, false);
        a.featureMax = r.reals(f, "features.", "max", n, false);
        for (std::size_t i = 0; i < n; ++i)
            if (a.featureMin[i] > a.featureMax[i])
                r.fail("features.min", "is above features.max for '" + a.featureNames[i] + "'");
        a.rangeTolerance = r.real(f, "features.", "range_tolerance", 0.0, 100.0);
        a.featureMean = r.reals(f, "features.", "mean", n, false);
        a.featureScale = r.reals(f, "features.", "scale", n, true);

        const ordered_json &d = r.at(j, "", "distance");
        if (r.text(d, "distance.", "kind") != "mahalanobis")
            r.fail("distance.kind", "must be \"mahalanobis\"");
        a.shrinkage = r.real(d, "distance.", "shrinkage", 0.0, 1.0);
        const std::vector<double> flat = r.reals(d, "distance.", "precision", n * n, false);
        a.precision = Eigen::Map<const Eigen::MatrixXd>(flat.data(), static_cast<Eigen::Index>(n),
                                                        static_cast<Eigen::Index>(n));
        a.distanceThreshold = r.real(d, "distance.", "threshold", 0.0, 1e12);
        a.thresholdMargin = r.real(d, "distance.", "threshold_margin", 1.0, 1e6);

        const ordered_json &l = r.at(j, "", "labels");
        a.labelMinSeconds = r.real(l, "labels.", "min_s", 1e-12, 1e9);
        a.labelMaxSeconds = r.real(l, "labels.", "max_s", a.labelMinSeconds, 1e9);
        a.clampMargin = r.real(l, "labels.", "clamp_margin", 1.0, 1e6);
        a.absurdFactor = r.real(l, "labels.", "absurd_factor", 1.0, 1e12);

        // Optional (records made before it existed take every prediction as it is).
        if (j.contains("switch"))
        {
            const ordered_json &s = r.at(j, "", "switch");
            a.preferredPlanner = r.text(s, "switch.", "preferred_planner");
            if (a.preferredPlanner.empty())
                r.fail("switch.preferred_planner", "must name a planner");
            const auto margin = [&](const ordered_json &v, const std::string &field)
            {
                if (v.is_string() && v.get<std::string>() == "never")
                    return std::numeric_limits<double>::infinity();
                if (!v.is_number() || !std::isfinite(v.get<double>()) || v.get<double>() < 1.0)
                    r.fail(field, "must be a number >= 1 or \"never\"");
                return v.get<double>();
            };
            a.switchMargin = margin(r.at(s, "switch.", "margin"), "switch.margin");
            const ordered_json &unsolved = r.at(s, "switch.", "unsolved_run_fraction");
            if (!unsolved.is_object())
                r.fail("switch.unsolved_run_fraction", "must be an object of planner: fraction");
            for (const auto &[planner, fraction] : unsolved.items())
            {
                if (!fraction.is_number() || !(fraction.get<double>() >= 0.0 && fraction.get<double>() <= 1.0))
                    r.fail("switch.unsolved_run_fraction", "must hold fractions in [0, 1] ('" + planner + "')");
                a.unsolvedRunFraction[planner] = fraction.get<double>();
            }
            const ordered_json &tried = r.at(s, "switch.", "tried");
            if (!tried.is_array())
                r.fail("switch.tried", "must be an array");
            for (const ordered_json &t : tried)
            {
                a.switchMarginsTried.push_back(margin(r.at(t, "switch.tried.", "margin"), "switch.tried.margin"));
                a.switchMarginTotals.push_back(r.real(t, "switch.tried.", "validation_total_s", 0.0, 1e12));
                a.switchMarginConfidence.push_back(r.real(t, "switch.tried.", "beats_never", 0.0, 1.0));
            }
        }
        return a;
    }

    std::string withApplicability(const std::string &modelText, const Applicability &record,
                                  const std::string &origin)
    {
        ordered_json j = ordered_json::parse(modelText, nullptr, false);
        if (!j.is_object() || !j.contains("fnv1a64") || !j["fnv1a64"].is_string())
            throw Error("model '" + origin + "': not a model document (a JSON object with field 'fnv1a64')");
        if (j["fnv1a64"].get<std::string>() != modelDocumentChecksum(j))
            throw Error("model '" + origin + "': checksum mismatch: the file is corrupted or was edited");
        j.erase("fnv1a64");
        j.erase("applicability");
        j["applicability"] = ordered_json::parse(record.toJsonText());
        return sealedModelText(j);
    }

    bool applicabilityOfModel(const std::string &modelText, const std::string &origin, Applicability &record)
    {
        const ordered_json j = ordered_json::parse(modelText, nullptr, false);
        if (!j.is_object() || !j.contains("applicability"))
            return false;
        record = Applicability::fromJsonText(j["applicability"].dump(), origin);
        return true;
    }
} // namespace ompl_portfolio
