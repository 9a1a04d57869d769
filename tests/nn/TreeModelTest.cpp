// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_portfolio/problems/Nav2dFamily.h"
#include "ompl_portfolio/graph/ProblemFeatures.h"
#include "ompl_portfolio/nn/TreeModel.h"
#include "ompl_portfolio/nn/train/TreeTrainer.h"
#include "ompl_portfolio/core/Error.h"
#include "ompl_portfolio/core/Hash.h"
#include "ompl_portfolio/core/SplitMix64.h"
#include "ompl_portfolio/problems/Nav2dGenerator.h"

#include "support/TempDirectory.h"

#include <gtest/gtest.h>

#include <cstring>
#include <functional>

#include <nlohmann/json.hpp>

using namespace ompl_portfolio;

namespace
{
    /// Labels that depend on the narrowest crossed gap: a tree should find them.
    RuntimeDataset gapDataset(int problems)
    {
        RuntimeDataset d;
        d.planners = {"Narrow", "Wide"};
        d.timeoutSeconds = 1.0;
        d.fingerprint = "gaps";
        const Nav2dGenerator generator;
        for (int i = 0; i < problems; ++i)
        {
            LabelledProblem lp;
            lp.problem = makeNav2dFamilyProblem(generator.generate(23, static_cast<std::uint64_t>(i)));
            const double gapRatio = handMadeFeatures(lp.problem->scene())[3];
            lp.meanSeconds = {gapRatio < 2.5 ? 0.01 : 0.05, 0.03};
            lp.solvedRuns = {10, 10};
            lp.runs = {10, 10};
            d.problems.push_back(lp);
        }
        return d;
    }

    TreeOptions quick()
    {
        TreeOptions o;
        o.rounds = 40;
        return o;
    }
} // namespace

TEST(ProblemFeatures, RecoverBarriersAndGapsFromTheScene)
{
    Nav2dProblem p;
    p.id = "hand";
    p.start = {0.1, 0.0, 0.0};
    p.goal = {0.8, 0.9, M_PI / 2};
    // One barrier at x = 0.45 with a gap from y = 0.40 to 0.46 (0.06 = 2 x the block's 0.03).
    p.obstacles.push_back({{0.45, 0.165, 0.0}, 0.03, 0.47});
    p.obstacles.push_back({{0.45, 0.73, 0.0}, 0.03, 0.54});
    // One barrier outside [start x, goal x], with a wide gap.
    p.obstacles.push_back({{0.85, 0.2, 0.0}, 0.02, 0.4});
    const auto f = handMadeFeatures(p.scene());
    ASSERT_EQ(f.size(), handMadeFeatureNames(FeatureSet::Planar).size());
    EXPECT_FLOAT_EQ(f[0], 3);      // obstacles
    EXPECT_FLOAT_EQ(f[1], 2);      // barriers
    EXPECT_FLOAT_EQ(f[2], 1);      // crossed
    EXPECT_NEAR(f[3], 2.0, 1e-5);  // narrowest crossed gap / thickness
    EXPECT_NEAR(f[5], 0.03, 1e-6); // crossed thickness
    EXPECT_NEAR(f[7], 0.7, 1e-6);  // |dx|
    EXPECT_NEAR(f[8], 0.0, 1e-6);  // start horizontal
    EXPECT_NEAR(f[9], 1.0, 1e-6);  // goal vertical
}

TEST(TreeModel, LearnsAGapRuleAndReportsHeldOutMetrics)
{
    const RuntimeDataset d = gapDataset(300);
    const TreeModel model = trainTrees(d, quick());
    EXPECT_NE(model.metricsJson.find("\"test_accuracy\":1.0"), std::string::npos) << model.metricsJson;
    EXPECT_NE(model.trainingJson.find("\"data_fingerprint\":\"gaps\""), std::string::npos);
}

TEST(TreeModel, SavedAndLoadedModelPredictsBitIdentically)
{
    test::TempDirectory dir;
    const TreeModel model = trainTrees(gapDataset(80), quick());
    model.save(dir.file("trees.json"));
    const auto loaded = loadPredictor(dir.file("trees.json"));
    ASSERT_TRUE(loaded->predictsTime());
    for (std::uint64_t i = 0; i < 10; ++i)
    {
        const Scene scene = Nav2dGenerator().generate(99, i).scene();
        const auto a = model.predict(scene), b = loaded->predict(scene);
        ASSERT_EQ(a.size(), b.size());
        EXPECT_EQ(0, std::memcmp(a.data(), b.data(), a.size() * sizeof(double)));
    }
}

TEST(TreeModel, IsDeterministicGivenItsSeeds)
{
    const RuntimeDataset d = gapDataset(80);
    EXPECT_EQ(trainTrees(d, quick()).toText(), trainTrees(d, quick()).toText());
}

TEST(TreeModel, CorruptedFilesAreClearErrors)
{
    const std::string text = trainTrees(gapDataset(60), quick()).toText();
    for (std::size_t length : {std::size_t{0}, std::size_t{10}, text.size() / 2, text.size() - 3})
        EXPECT_THROW(TreeModel::fromText(text.substr(0, length), "cut.json"), Error);
    SplitMix64 rng(5);
    int rejected = 0;
    for (int trial = 0; trial < 50; ++trial)
    {
        std::string mutated = text;
        mutated[rng.next() % mutated.size()] = "0123456789x\""[rng.next() % 12];
        try
        {
            TreeModel::fromText(mutated, "mutated.json");
        }
        catch (const Error &)
        {
            ++rejected;
        }
    }
    EXPECT_GT(rejected, 40);
    EXPECT_THROW(trainTrees(RuntimeDataset{}, quick()), Error);
}

namespace
{
    /// A trees model text with booster 0's JSON edited by `edit`, checksum recomputed.
    std::string withBooster(const std::string &text,
                            const std::function<void(nlohmann::ordered_json &)> &edit)
    {
        nlohmann::ordered_json j = nlohmann::ordered_json::parse(text);
        nlohmann::ordered_json booster = nlohmann::ordered_json::parse(j["boosters"][0].get<std::string>());
        edit(booster);
        j["boosters"][0] = booster.dump();
        j.erase("fnv1a64");
        j["fnv1a64"] = toHex(fnv1a64(j.dump()));
        return j.dump();
    }

    std::string treeLoadError(const std::string &text)
    {
        try
        {
            TreeModel::fromText(text, "t.json");
        }
        catch (const Error &e)
        {
            return e.what();
        }
        return "no error";
    }

    const std::string &trainedTreesText()
    {
        static const std::string text = trainTrees(gapDataset(40), quick()).toText();
        return text;
    }
} // namespace

TEST(TreeModel, BoosterIsValidatedBeforeXGBoostSeesIt)
{
    const std::string &text = trainedTreesText();
    const std::string tree0 = "learner.gradient_booster.model.trees[0].";
    EXPECT_EQ(treeLoadError(withBooster(text, [](auto &) {})), "no error");
    // Was a SIGSEGV inside XGBoost.
    EXPECT_EQ(
        treeLoadError(withBooster(
            text, [](auto &b)
            { b["learner"]["gradient_booster"]["model"]["trees"][0]["split_indices"][0] = 1000000000; })),
        "model 't.json': field 'boosters': booster 0: field '" + tree0 +
            "split_indices[0]' must be a feature index in [0, 10), found 1000000000");
    EXPECT_EQ(
        treeLoadError(withBooster(
            text, [](auto &b)
            { b["learner"]["gradient_booster"]["model"]["trees"][0]["left_children"][0] = 7777; })),
        "model 't.json': field 'boosters': booster 0: field '" + tree0 +
            "left_children[0]' must be -1 for a leaf or an unused node id in (0, " +
            [&]
            {
                const auto b =
                    nlohmann::json::parse(nlohmann::json::parse(text)["boosters"][0].get<std::string>());
                return std::to_string(
                    b["learner"]["gradient_booster"]["model"]["trees"][0]["left_children"].size());
            }() +
            "), found 7777");
    const std::string shortened = treeLoadError(
        withBooster(text, [](auto &b)
                    { b["learner"]["gradient_booster"]["model"]["trees"][0]["split_conditions"].erase(0); }));
    EXPECT_NE(shortened.find("field '" + tree0 + "split_conditions' must be an array of "), std::string::npos)
        << shortened;
    const std::string trees = treeLoadError(
        withBooster(text, [](auto &b)
                    { b["learner"]["gradient_booster"]["model"]["gbtree_model_param"]["num_trees"] = "3"; }));
    EXPECT_NE(trees.find("num_trees' must be"), std::string::npos) << trees;
    const std::string features = treeLoadError(
        withBooster(text, [](auto &b) { b["learner"]["learner_model_param"]["num_feature"] = "11"; }));
    EXPECT_NE(features.find("learner.learner_model_param.num_feature' must be \"10\""), std::string::npos)
        << features;
}

TEST(TreeModel, MutatedBoostersNeverCrashAndErrorsAreOneLine)
{
    const std::string &text = trainedTreesText();
    SplitMix64 rng(99);
    const char *arrays[] = {"left_children", "right_children", "parents",
                            "split_indices", "split_type",     "default_left"};
    for (int trial = 0; trial < 60; ++trial)
    {
        const char *key = arrays[rng.next() % 6];
        const std::size_t tree = rng.next() % 40;
        const std::int64_t values[] = {-2, -1, 0, 1, 5, 9, 10, 2147483647, 1000000000};
        const std::int64_t value = values[rng.next() % 9];
        const std::uint64_t node = rng.next();
        const std::string message =
            treeLoadError(withBooster(text,
                                      [&](auto &b)
                                      {
                                          auto &list =
                                              b["learner"]["gradient_booster"]["model"]["trees"][tree][key];
                                          list[node % list.size()] = value;
                                      }));
        EXPECT_EQ(message.find('\n'), std::string::npos) << message;
    }
}

TEST(TreeModel, DuplicatePlannersAndDeepNestingAreErrors)
{
    nlohmann::ordered_json j = nlohmann::ordered_json::parse(trainedTreesText());
    j["planners"][1] = j["planners"][0];
    j.erase("fnv1a64");
    j["fnv1a64"] = toHex(fnv1a64(j.dump()));
    EXPECT_EQ(treeLoadError(j.dump()), "model 't.json': field 'planners' names 'Narrow' twice");
    std::string deep = trainedTreesText();
    deep.insert(1, "\"x\":" + std::string(100000, '[') + std::string(100000, ']') + ",");
    EXPECT_EQ(treeLoadError(deep).rfind("model 't.json': JSON nested deeper than 64 levels", 0), 0U);
}
