// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_portfolio/core/Error.h"
#include "ompl_portfolio/core/FileIO.h"
#include "ompl_portfolio/dataset/RuntimeDataset.h"
#include "ompl_portfolio/graph/ProblemFeatures.h"
#include "ompl_portfolio/nn/Applicability.h"
#include "ompl_portfolio/nn/GnnModel.h"
#include "ompl_portfolio/nn/train/Calibration.h"
#include "ompl_portfolio/problems/Nav2dFamily.h"
#include "ompl_portfolio/problems/Nav2dGenerator.h"

#include "support/ErrorOf.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <limits>
#include <map>

using namespace ompl_portfolio;

namespace
{
    /// Generated nav2d problems with made-up labels (i-dependent, within (0, 1] s), split 40/10/10.
    struct Calibrated
    {
        RuntimeDataset dataset;
        DatasetSplit split;
        Applicability record;
    };

    Calibrated calibrated()
    {
        Calibrated c;
        c.dataset.planners = {"RRT", "RRTConnect"};
        c.dataset.timeoutSeconds = 1.0;
        c.dataset.fingerprint = "0123456789abcdef";
        for (std::uint64_t i = 0; i < 60; ++i)
        {
            LabelledProblem p;
            p.problem = makeNav2dFamilyProblem(Nav2dGenerator().generate(7, i));
            p.meanSeconds = {0.001 * static_cast<double>(i + 1), 1.0};
            p.solvedRuns = {1, 0};
            p.runs = {1, 1};
            c.dataset.problems.push_back(p);
            (i < 40 ? c.split.train : i < 50 ? c.split.validation : c.split.test).push_back(i);
        }
        c.record = calibrateApplicability(c.dataset, c.split);
        return c;
    }

    const Calibrated &shared()
    {
        static const Calibrated c = calibrated();
        return c;
    }

    GnnModel smallModel()
    {
        GnnArchitecture a;
        a.edgeConv = {{8}};
        a.head = {4};
        a.outputs = 2;
        GnnModel model(a, GraphOptions{}, PredictionTask::Regress, {"RRT", "RRTConnect"});
        model.network().initialize(5);
        model.trainingJson = R"({"data_fingerprint":"0123456789abcdef"})";
        return model;
    }
} // namespace

TEST(Applicability, RecordsTheTrainingSplitAndAcceptsEveryValidationProblem)
{
    const Calibrated &c = shared();
    const Applicability &a = c.record;
    EXPECT_EQ(a.sceneKinds, std::vector<std::string>{"planar"});
    EXPECT_EQ(a.stateSpace, "SE2");
    EXPECT_EQ(a.featureNames, handMadeFeatureNames(FeatureSet::Planar));
    EXPECT_EQ(a.trainProblems, 40u);
    EXPECT_EQ(a.validationProblems, 10u);
    EXPECT_EQ(a.dataFingerprint, "0123456789abcdef");
    EXPECT_DOUBLE_EQ(a.labelMinSeconds, 0.001); // the smallest training label
    EXPECT_DOUBLE_EQ(a.labelMaxSeconds, 1.0);   // the labelling limit
    for (std::size_t i : c.split.train)
    {
        const std::vector<float> f = handMadeFeatures(c.dataset.problems[i].problem->scene());
        for (std::size_t k = 0; k < f.size(); ++k)
        {
            EXPECT_GE(f[k], a.featureMin[k]);
            EXPECT_LE(f[k], a.featureMax[k]);
        }
    }
    for (std::size_t i : c.split.validation)
        EXPECT_EQ(a.outsideReason(c.dataset.problems[i].problem->scene(), "SE2"), "") << i;
    EXPECT_GT(a.distanceThreshold, 0.0);
}

TEST(Applicability, SaysWhyAProblemIsOutside)
{
    const Applicability &a = shared().record;
    const Nav2dProblem inside = Nav2dGenerator().generate(7, 0);

    Scene spatial = inside.scene();
    spatial.dimension = 3;
    EXPECT_NE(a.outsideReason(spatial, "SE2").find("trained on planar scenes, this problem's scene is spatial"),
              std::string::npos);
    EXPECT_NE(
        a.outsideReason(inside.scene(), "SE3").find("trained in SE2 state spaces, this problem's is SE3"),
        std::string::npos);

    Nav2dProblem crowded = inside;
    crowded.obstacles.clear();
    for (int i = 0; i < 12; ++i)
        crowded.obstacles.push_back(PlanarBox{PlanarPose{0.05 + 0.07 * i, 0.2, 0.0}, 0.02, 0.3});
    EXPECT_NE(a.outsideReason(crowded.scene(), "SE2")
                  .find("feature 'obstacles' = 12 is outside the training range"),
              std::string::npos)
        << a.outsideReason(crowded.scene(), "SE2");

    Scene noGoal = inside.scene();
    noGoal.objects.pop_back();
    EXPECT_NE(a.outsideReason(noGoal, "SE2").find("cannot compute the hand-made features"),
              std::string::npos);
}

TEST(Applicability, TheDistanceGrowsAwayFromTheTrainingMeanAndTheThresholdBitesWithinTheRanges)
{
    Applicability a = shared().record;
    std::vector<float> atMean(a.featureMean.begin(), a.featureMean.end());
    EXPECT_NEAR(a.distance(atMean), 0.0, 1e-6);
    double previous = 0.0;
    for (int k = 1; k <= 3; ++k)
    {
        std::vector<float> shifted = atMean;
        shifted[6] += static_cast<float>(k * a.featureScale[6]); // start_goal_distance
        EXPECT_GT(a.distance(shifted), previous);
        previous = a.distance(shifted);
    }
    // With a threshold of zero, every real problem is outside by distance, not by a range.
    a.distanceThreshold = 0.0;
    const std::string reason = a.outsideReason(Nav2dGenerator().generate(7, 45).scene(), "SE2");
    EXPECT_NE(reason.find("Mahalanobis distance"), std::string::npos) << reason;
}

TEST(Applicability, ClampsPredictionsToTheLabelRangeAndRefusesAbsurdOnes)
{
    const Applicability &a = shared().record;
    const std::vector<std::string> planners{"RRT", "RRTConnect"};
    std::vector<double> scores{std::log(40.0), std::log(0.01)};
    EXPECT_EQ(a.clampLogSeconds(scores, planners), "");
    EXPECT_NEAR(std::exp(scores[0]), a.labelMaxSeconds * a.clampMargin, 1e-12);
    EXPECT_NEAR(std::exp(scores[1]), 0.01, 1e-12);

    std::vector<double> tiny{std::log(1e-4), 0.0}; // 10 x below the smallest label: clamped
    EXPECT_EQ(a.clampLogSeconds(tiny, planners), "");
    EXPECT_NEAR(std::exp(tiny[0]), a.labelMinSeconds / a.clampMargin, 1e-12);

    std::vector<double> huge{std::log(1e269), 0.0};
    EXPECT_NE(a.clampLogSeconds(huge, planners).find("for RRT, more than 100 x outside the label range"),
              std::string::npos);
    std::vector<double> nan{0.0, std::numeric_limits<double>::quiet_NaN()};
    EXPECT_EQ(a.clampLogSeconds(nan, planners), "the model predicted a non-finite time for RRTConnect");
}

TEST(Applicability, TheSectionRoundTripsAndEveryBadFieldIsNamed)
{
    const Applicability &a = shared().record;
    const Applicability b = Applicability::fromJsonText(a.toJsonText(), "m.json");
    EXPECT_EQ(b.toJsonText(), a.toJsonText());
    EXPECT_TRUE(b.precision.isApprox(a.precision));

    const auto j = nlohmann::ordered_json::parse(a.toJsonText());
    auto broken = [&](auto edit)
    {
        nlohmann::ordered_json copy = j;
        edit(copy);
        return test::errorOf([&] { Applicability::fromJsonText(copy.dump(), "m.json"); });
    };
    EXPECT_EQ(
        broken([](auto &d) { d["format"] = "ompl_portfolio.applicability/9"; }),
        "model 'm.json': field 'applicability.format' is 'ompl_portfolio.applicability/9', this program "
        "reads 'ompl_portfolio.applicability/1'");
    EXPECT_EQ(broken([](auto &d) { d["labels"].erase("max_s"); }),
              "model 'm.json': field 'applicability.labels.max_s' is missing");
    EXPECT_NE(broken([](auto &d) { d["features"]["scale"][3] = 0.0; })
                  .find("field 'applicability.features.scale' must hold positive finite numbers"),
              std::string::npos);
    EXPECT_NE(broken([](auto &d) { d["distance"]["precision"].erase(0); })
                  .find("field 'applicability.distance.precision' must hold 100 numbers"),
              std::string::npos);
    EXPECT_NE(broken([](auto &d) { d["features"]["names"][0] = "boxes"; }).find("expected 'obstacles'"),
              std::string::npos);
    EXPECT_NE(broken([](auto &d) { d["scene"] = "flat"; }).find("field 'applicability.scene'"),
              std::string::npos);
}

TEST(Applicability, ThePreferredPlannerRanksFirstWithinTheSwitchMargin)
{
    Applicability a;
    const std::vector<std::string> planners{"RRT", "RRTConnect", "SBL"};
    const auto ranked = [&](double margin, std::vector<double> seconds)
    {
        a.switchMargin = margin;
        std::vector<double> scores;
        for (double t : seconds)
            scores.push_back(std::log(t));
        a.rankingScores(scores, planners, true);
        return rankingOf(scores);
    };
    using Order = std::vector<std::size_t>;
    EXPECT_EQ(ranked(3.0, {0.1, 0.02, 0.05}), (Order{1, 2, 0})); // no preferred planner: as predicted
    a.preferredPlanner = "SBL";
    EXPECT_EQ(ranked(3.0, {0.1, 0.02, 0.05}), (Order{2, 1, 0})); // 2.5 x faster: not enough
    EXPECT_EQ(ranked(2.0, {0.1, 0.02, 0.05}), (Order{1, 2, 0})); // beyond the margin
    EXPECT_EQ(ranked(1.0, {0.1, 0.05, 0.05}), (Order{2, 1, 0})); // a tie keeps the preferred one
    EXPECT_EQ(ranked(1.0, {0.1, 0.049, 0.05}), (Order{1, 2, 0}));
    EXPECT_EQ(ranked(std::numeric_limits<double>::infinity(), {0.1, 1e-6, 9.0}), (Order{2, 1, 0}));
    a.preferredPlanner = "KPIECE1"; // not among the planners: as predicted
    EXPECT_EQ(ranked(3.0, {0.1, 0.02, 0.05}), (Order{1, 2, 0}));

    // Expected timeout costs: RRTConnect fails 1 % of its runs at a 10 s limit, so 0.02 s
    // predicted ranks as 0.12 s, behind SBL and RRT; a classifier's scores get no allowance.
    a.preferredPlanner = "SBL";
    a.labelMaxSeconds = 10.0;
    a.unsolvedRunFraction = {{"RRTConnect", 0.01}, {"SBL", 0.0}};
    EXPECT_EQ(ranked(1.0, {0.1, 0.02, 0.05}), (Order{2, 0, 1}));
    std::vector<double> scores{0.0, -1.0, 1.0};
    a.rankingScores(scores, planners, false);
    EXPECT_EQ(rankingOf(scores), (Order{1, 0, 2}));
}

namespace
{
    /// Log-time predictions looked up by scene: a model whose every answer a test chooses.
    class TablePredictor : public RuntimePredictor
    {
    public:
        TablePredictor(std::vector<std::string> planners) : planners_(std::move(planners)) {}
        void set(const Scene &scene, std::vector<double> seconds)
        {
            for (double &t : seconds)
                t = std::log(t);
            table_[sceneFingerprint(scene)] = std::move(seconds);
        }
        const std::vector<std::string> &planners() const override { return planners_; }
        bool predictsTime() const override { return true; }
        std::vector<double> predict(const Scene &scene) const override { return table_.at(sceneFingerprint(scene)); }

    private:
        std::vector<std::string> planners_;
        std::map<std::uint64_t, std::vector<double>> table_;
    };
} // namespace

TEST(Applicability, TheSwitchMarginIsChosenOnValidationAndOnlyWhereSwitchingClearlyPays)
{
    // RRT is the single best on the training split (RRTConnect's runs there take 1 s, solved).
    Calibrated c = shared();
    for (std::size_t i : c.split.train)
        c.dataset.problems[i].solvedRuns[1] = 1;
    TablePredictor model(c.dataset.planners);
    for (std::size_t i : c.split.validation)
        model.set(c.dataset.problems[i].problem->scene(), {0.02, 0.04}); // RRT 2 x faster
    for (std::size_t i = 40; i < 45; ++i) // RRTConnect predicted 4 x faster, and wrongly
        model.set(c.dataset.problems[i].problem->scene(), {0.02, 0.005});
    chooseSwitchMargin(model, c.dataset, c.split, c.record);
    EXPECT_EQ(c.record.preferredPlanner, "RRT");
    EXPECT_EQ(c.record.unsolvedRunFraction, (std::map<std::string, double>{{"RRT", 0.0}, {"RRTConnect", 0.0}}));
    EXPECT_EQ(c.record.switchMarginsTried, switchMarginCandidates());
    ASSERT_EQ(c.record.switchMarginTotals.size(), switchMarginCandidates().size());
    EXPECT_TRUE(std::isinf(c.record.switchMargin)); // 5 and 10 never switch either: no gain
    EXPECT_NEAR(c.record.switchMarginTotals.front() - c.record.switchMarginTotals.back(),
                5.0 - (0.041 + 0.042 + 0.043 + 0.044 + 0.045), 1e-9);
    EXPECT_EQ(c.record.switchMarginConfidence.front(), 0.0);

    // Now RRTConnect really is fast on those five problems: switching at up to 4 x pays.
    for (std::size_t i = 40; i < 45; ++i)
        c.dataset.problems[i].meanSeconds[1] = 1e-4;
    chooseSwitchMargin(model, c.dataset, c.split, c.record);
    EXPECT_EQ(c.record.switchMargin, 3.0); // 1 .. 3 tie: the largest of them
    EXPECT_EQ(switchMarginText(c.record.switchMargin), "3");
    EXPECT_GE(c.record.switchMarginConfidence[4], kSwitchConfidence); // margin 3
    EXPECT_EQ(c.record.switchMarginConfidence[5], 0.0);               // margin 5: the same picks as never

    // A lower total that rests on one problem is luck, not evidence: RRTConnect is fast on
    // problem 40 only and a little slower than RRT on 41 .. 44; the total is still lower.
    {
        Calibrated lucky = c;
        for (std::size_t i = 41; i < 45; ++i)
            lucky.dataset.problems[i].meanSeconds[1] = 0.05;
        chooseSwitchMargin(model, lucky.dataset, lucky.split, lucky.record);
        EXPECT_LT(lucky.record.switchMarginTotals.front(), lucky.record.switchMarginTotals.back());
        EXPECT_LT(lucky.record.switchMarginConfidence.front(), kSwitchConfidence);
        EXPECT_TRUE(std::isinf(lucky.record.switchMargin));
    }
    // A planner that timed out in half its training runs carries 0.5 x 1 s of expected timeout
    // cost: predicted 4 x faster is not fast enough, so no margin switches and none is chosen.
    {
        Calibrated risky = c;
        for (std::size_t i = 0; i < 40; i += 2)
            risky.dataset.problems[i].solvedRuns[1] = 0;
        chooseSwitchMargin(model, risky.dataset, risky.split, risky.record);
        EXPECT_EQ(risky.record.unsolvedRunFraction.at("RRTConnect"), 0.5);
        EXPECT_EQ(risky.record.switchMarginTotals.front(), risky.record.switchMarginTotals.back());
        EXPECT_TRUE(std::isinf(risky.record.switchMargin));
    }

    // The choice is part of the section and survives a round trip ("never" for infinity).
    const Applicability read = Applicability::fromJsonText(c.record.toJsonText(), "m.json");
    EXPECT_EQ(read.preferredPlanner, "RRT");
    EXPECT_EQ(read.switchMargin, 3.0);
    EXPECT_EQ(read.switchMarginsTried, switchMarginCandidates());
    EXPECT_EQ(read.switchMarginTotals, c.record.switchMarginTotals);
    EXPECT_EQ(read.switchMarginConfidence, c.record.switchMarginConfidence);
    EXPECT_EQ(read.unsolvedRunFraction, c.record.unsolvedRunFraction);
    EXPECT_NE(c.record.toJsonText().find("\"margin\":\"never\""), std::string::npos);
    auto j = nlohmann::ordered_json::parse(c.record.toJsonText());
    j["switch"]["margin"] = 0.5;
    EXPECT_EQ(test::errorOf([&] { Applicability::fromJsonText(j.dump(), "m.json"); }),
              "model 'm.json': field 'applicability.switch.margin' must be a number >= 1 or \"never\"");
    j["switch"]["margin"] = 3;
    j["switch"]["unsolved_run_fraction"]["RRT"] = 1.5;
    EXPECT_EQ(test::errorOf([&] { Applicability::fromJsonText(j.dump(), "m.json"); }),
              "model 'm.json': field 'applicability.switch.unsolved_run_fraction' must hold fractions in [0, 1] "
              "('RRT')");
    j.erase("switch"); // records made before the margin existed take every prediction as it is
    EXPECT_EQ(Applicability::fromJsonText(j.dump(), "m.json").switchMargin, 1.0);
}

// A model trained on sensed copies gets a record that knows sensed scenes.
TEST(Applicability, CalibrationExamplesCarryTheTrainingAugmentationToTheValidationSideToo)
{
    Calibrated c;
    for (std::size_t i = 0; i < 12; ++i)
        c.dataset.problems.push_back(shared().dataset.problems[i]);
    c.dataset.planners = shared().dataset.planners;
    c.dataset.timeoutSeconds = 1.0;
    c.split.train = {0, 1, 2, 3, 4, 5, 6, 7};
    c.split.validation = {8, 9};
    c.split.test = {10, 11};
    const AugmentedExamples plain = calibrationExamples(c.dataset, c.split, Augmentation::None);
    EXPECT_EQ(plain.split.train, c.split.train);
    EXPECT_EQ(plain.split.validation, c.split.validation);
    EXPECT_TRUE(plain.split.test.empty());

    const AugmentedExamples sensed = calibrationExamples(c.dataset, c.split, Augmentation::Sensed);
    ASSERT_EQ(sensed.split.train.size(), 16U);
    ASSERT_EQ(sensed.split.validation.size(), 4U);
    EXPECT_TRUE(sensed.split.test.empty());
    const auto &copy = sensed.dataset.problems[sensed.split.validation[2]];
    EXPECT_EQ(copy.problem->id(), c.dataset.problems[8].problem->id());
    EXPECT_NE(sceneFingerprint(copy.problem->scene()), sceneFingerprint(c.dataset.problems[8].problem->scene()));
    // Every example, sensed or not, is inside the record made from them.
    const Applicability record = calibrateApplicability(sensed.dataset, sensed.split);
    EXPECT_EQ(record.trainProblems, 16U);
    for (std::size_t i : sensed.split.validation)
        EXPECT_EQ(record.outsideReason(sensed.dataset.problems[i].problem->scene(), "SE2"), "") << i;
}

TEST(Applicability, AddedToAModelFileWithoutChangingItsPredictions)
{
    const GnnModel model = smallModel();
    const std::string text = model.toText();
    Applicability none;
    EXPECT_FALSE(applicabilityOfModel(text, "m.json", none)); // files without the section still load

    const std::string calibrated = withApplicability(text, shared().record, "m.json");
    const GnnModel reloaded = GnnModel::fromText(calibrated, "m.json"); // checksum recomputed
    const Scene scene = Nav2dGenerator().generate(7, 3).scene();
    EXPECT_EQ(reloaded.predict(scene), model.predict(scene));
    Applicability read;
    ASSERT_TRUE(applicabilityOfModel(calibrated, "m.json", read));
    EXPECT_EQ(read.toJsonText(), shared().record.toJsonText());
    // Calibrating again replaces the section instead of adding a second one.
    EXPECT_EQ(withApplicability(calibrated, shared().record, "m.json"), calibrated);

    std::string edited = text;
    edited.replace(edited.find("\"regress\""), 9, "\"classify\"");
    EXPECT_NE(test::errorOf([&] { withApplicability(edited, shared().record, "m.json"); })
                  .find("checksum mismatch"),
              std::string::npos);
}

TEST(Applicability, TheShippedModelsCarryARecordOfTheirTrainingData)
{
    for (const char *name : {"nav2d_gnn_regress.json", "nav2d_trees.json", "nav2d_gnn_trees_ensemble.json"})
    {
        const std::string path = std::string(OMPL_PORTFOLIO_SOURCE_DIR) + "/models/" + name;
        const std::string text = readFile(path, "model");
        Applicability record;
        ASSERT_TRUE(applicabilityOfModel(text, path, record)) << name;
        const auto document = nlohmann::json::parse(text);
        EXPECT_EQ(record.dataFingerprint, document["training"]["data_fingerprint"].get<std::string>())
            << name;
        EXPECT_EQ(record.labelMaxSeconds, 1.0) << name; // data/nav2d's labelling limit
        EXPECT_EQ(record.sceneKinds, std::vector<std::string>{"planar"}) << name;
        EXPECT_EQ(record.stateSpace, "SE2") << name;
    }
}
