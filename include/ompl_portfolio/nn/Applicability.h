// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include "ompl_portfolio/scene/Scene.h"

#include <Eigen/Core>

#include <ompl/base/StateSpace.h>

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace ompl_portfolio
{
    /// What a model was trained on, so a problem unlike its training data gets the fallback
    /// instead of a guess: the scene kind (planar or spatial), the state space, the range of
    /// every hand-made feature (graph/ProblemFeatures.h) on the training split, a
    /// Mahalanobis distance of those features to the training split with a threshold chosen on
    /// the validation split, and the range the labels (mean seconds) can take. Stored as the
    /// `applicability` section of a model file (docs/formats.md); `ompl_portfolio calibrate`
    /// adds it to a trained model without changing its weights
    /// (calibrateModel(), nn/train/Calibration.h).
    struct Applicability
    {
        static constexpr const char *kFormat = "ompl_portfolio.applicability/1";

        /// The scene kinds (sceneKind()) of the training split: {"planar"}, {"spatial"}, or one
        /// "arm:ROBOT" per robot. A scene of another kind is outside.
        std::vector<std::string> sceneKinds{"planar"};
        /// The state space the labels were made in: "SE2", "SE3", "JointGroup" (stateSpaceName()).
        std::string stateSpace{"SE2"};
        /// handMadeFeatureNames() of the scenes' feature set when the record was made; a reader
        /// checks they are still this program's.
        std::vector<std::string> featureNames;
        /// Per feature, the smallest and largest value on the training split.
        std::vector<double> featureMin, featureMax;
        /// A value further than rangeTolerance x (max - min) outside [min, max] is outside.
        double rangeTolerance{0.1};
        /// Standardisation of the features for the distance: z = (x - mean) / scale.
        std::vector<double> featureMean, featureScale;
        /// Inverse of the (shrunk) covariance of z on the training split, features x features.
        Eigen::MatrixXd precision;
        /// Shrinkage towards the identity used for the covariance (makes it invertible when a
        /// feature is constant or two are collinear).
        double shrinkage{0.05};
        /// A Mahalanobis distance above this is outside: thresholdMargin x the largest distance
        /// of a validation problem.
        double distanceThreshold{0.0};
        double thresholdMargin{1.25};
        /// Smallest label (mean seconds) on the training split and the labelling time limit.
        double labelMinSeconds{0.0};
        double labelMaxSeconds{0.0};
        /// Predicted seconds are clamped to [labelMin / clampMargin, labelMax x clampMargin].
        double clampMargin{1.5};
        /// A prediction more than absurdFactor x outside the label range is a fallback, not a choice.
        double absurdFactor{100.0};
        /// The planner to run unless the model predicts another one clearly faster: the single
        /// best planner of the training split. Empty: every prediction is taken as it is.
        std::string preferredPlanner;
        /// Another planner is chosen only if preferredPlanner's predicted time is more than
        /// switchMargin x that planner's; 1 takes every prediction as it is, infinity never
        /// switches. Chosen on the validation split by calibrateModel(): where runtimes are
        /// heavy-tailed (arms), a confident wrong switch costs seconds and a right one saves
        /// milliseconds.
        double switchMargin{1.0};
        /// Per planner, the fraction of its runs on the training split that were not solved
        /// within the labelling limit (labelMaxSeconds). A log-time regressor predicts a problem's
        /// typical time and cannot foresee rare timeouts, yet on easy problems (arms: medians of
        /// milliseconds, 10 s limit) they make most of a planner's mean time; rankingScores() adds
        /// each planner's expected timeout cost, fraction x labelMaxSeconds, to its predicted time.
        /// Empty (no `switch` section): no allowance.
        std::map<std::string, double> unsolvedRunFraction;
        /// The margins calibrateModel() tried, the validation total (sum of the picks' mean
        /// seconds) of each, and the fraction of bootstrap resamples in which it beats never
        /// switching (chooseSwitchMargin(), nn/train/Calibration.h), for the report.
        std::vector<double> switchMarginsTried, switchMarginTotals, switchMarginConfidence;
        /// The training data's fingerprint (as in the model's training record) and split sizes.
        std::string dataFingerprint;
        std::size_t trainProblems{0}, validationProblems{0};

        /// Why a problem with this scene, planned in a space of type `stateSpace`, is outside
        /// the record; empty if it is inside. Cheap: the hand-made features and one
        /// matrix-vector product.
        std::string outsideReason(const Scene &scene, const std::string &stateSpace) const;
        /// Mahalanobis distance of hand-made features to the training split.
        double distance(const std::vector<float> &features) const;
        /// Checks predicted log seconds and clamps them into the label range. Returns why the
        /// prediction cannot be used (a non-finite or absurd value), empty if it can.
        std::string clampLogSeconds(std::vector<double> &logSeconds,
                                    const std::vector<std::string> &planners) const;

        /// What the PortfolioPlanner ranks by, from a model's (clamped) scores, one per entry of
        /// `planners`, lower = faster: a time predictor's log seconds become the log of the
        /// predicted time plus the planner's expected timeout cost (unsolvedRunFraction); then
        /// preferredPlanner's score becomes the lowest if it is within log(switchMargin) of the
        /// lowest. Without a `switch` section the scores stay as they are.
        void rankingScores(std::vector<double> &scores, const std::vector<std::string> &planners,
                           bool predictsTime) const;

        /// The section as compact JSON text (an object).
        std::string toJsonText() const;
        /// Reads the section; throws Error "model 'ORIGIN': field 'applicability.x' ...".
        static Applicability fromJsonText(const std::string &text, const std::string &origin);
    };

    /// A switch margin as a reader sees it: "3", "1.25", or "never" for infinity.
    std::string switchMarginText(double margin);

    /// "SE2", "SE3", "RealVector", ... for an OMPL state space type (ompl::base::StateSpaceType).
    std::string stateSpaceTypeName(int type);
    /// stateSpaceTypeName() of the space's type, or "JointGroup" for an arm's joint space
    /// (robot::GroupStateSpace, a compound space of type unknown to OMPL).
    std::string stateSpaceName(const ompl::base::StateSpace &space);

    /// The model document `modelText` with `record` as its `applicability` section (replacing
    /// one already there) and its checksum recomputed; every other byte of meaning unchanged.
    std::string withApplicability(const std::string &modelText, const Applicability &record,
                                  const std::string &origin);

    /// The `applicability` section of a model document, if it has one (checked as fromJsonText).
    /// Throws Error naming `origin` for a malformed section.
    bool applicabilityOfModel(const std::string &modelText, const std::string &origin, Applicability &record);
} // namespace ompl_portfolio
