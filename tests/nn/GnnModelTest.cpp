// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_portfolio/core/Error.h"
#include "ompl_portfolio/core/SplitMix64.h"
#include "ompl_portfolio/nn/GnnModel.h"
#include "ompl_portfolio/problems/Nav2dGenerator.h"

#include "support/TempDirectory.h"

#include <gtest/gtest.h>

#include <cstring>

using namespace ompl_portfolio;

namespace
{
    GnnModel smallModel(PredictionTask task)
    {
        GnnArchitecture a;
        a.nodeFeatures = 8;
        a.edgeConv = {{8, 8}, {4}};
        a.head = {6};
        a.outputs = 4;
        GnnModel model(a, GraphOptions{}, task, {"RRT", "RRTConnect", "TRRT", "LazyRRT"});
        model.network().initialize(21);
        for (int i = 0; i < 8; ++i)
        {
            model.featureMean[i] = 0.1f * static_cast<float>(i);
            model.featureScale[i] = 0.5f + 0.1f * static_cast<float>(i);
        }
        model.outputOffset.setConstant(-3.0f);
        model.outputScale.setConstant(1.5f);
        model.metricsJson = R"({"test_accuracy":0.5})";
        return model;
    }

    std::vector<double> scoresOn(const GnnModel &model, int problems)
    {
        std::vector<double> all;
        for (int i = 0; i < problems; ++i)
        {
            const auto s = model.predict(Nav2dGenerator().generate(3, static_cast<std::uint64_t>(i)).scene());
            all.insert(all.end(), s.begin(), s.end());
        }
        return all;
    }
} // namespace

TEST(GnnModel, SavedAndLoadedModelPredictsBitIdentically)
{
    test::TempDirectory dir;
    for (PredictionTask task : {PredictionTask::Regress, PredictionTask::Classify})
    {
        const GnnModel model = smallModel(task);
        model.save(dir.file("m.json"));
        const GnnModel loaded = GnnModel::load(dir.file("m.json"));
        const auto a = scoresOn(model, 20), b = scoresOn(loaded, 20);
        ASSERT_EQ(a.size(), b.size());
        EXPECT_EQ(0, std::memcmp(a.data(), b.data(), a.size() * sizeof(double)));
        EXPECT_EQ(loaded.toText(), model.toText());
        EXPECT_EQ(loaded.task(), task);
        EXPECT_EQ(loaded.planners(), model.planners());
    }
}

TEST(GnnModel, ClassifierScoresAreNegativeLogProbabilities)
{
    const GnnModel model = smallModel(PredictionTask::Classify);
    const auto scores = model.predict(Nav2dGenerator().generate(3, 1).scene());
    double total = 0.0;
    for (double s : scores)
        total += std::exp(-s);
    EXPECT_NEAR(total, 1.0, 1e-6);
    EXPECT_FALSE(model.predictsTime());
}

TEST(GnnModel, EveryTruncationIsAClearError)
{
    const std::string text = smallModel(PredictionTask::Regress).toText();
    for (std::size_t length = 0; length + 1 < text.size();
         length += std::max<std::size_t>(1, text.size() / 300))
    {
        try
        {
            GnnModel::fromText(text.substr(0, length), "cut.json");
            ADD_FAILURE() << "a model cut at " << length << " of " << text.size() << " bytes loaded";
        }
        catch (const Error &e)
        {
            EXPECT_NE(std::string(e.what()).find("cut.json"), std::string::npos) << e.what();
        }
    }
}

// Seeded random byte mutations: each either fails with an Error or (a change JSON ignores,
// such as whitespace) loads a model that predicts exactly what the original does.
TEST(GnnModel, MutatedFilesNeverLoadAsADifferentModel)
{
    const GnnModel original = smallModel(PredictionTask::Regress);
    const std::string text = original.toText();
    const auto expected = scoresOn(original, 3);
    SplitMix64 rng(77);
    const char replacements[] = "0123456789.-eE+,:[]{}\" aZ\n";
    int rejected = 0;
    for (int trial = 0; trial < 400; ++trial)
    {
        std::string mutated = text;
        const int edits = 1 + static_cast<int>(rng.next() % 3);
        for (int e = 0; e < edits; ++e)
            mutated[rng.next() % mutated.size()] = replacements[rng.next() % (sizeof replacements - 1)];
        try
        {
            const GnnModel loaded = GnnModel::fromText(mutated, "mutated.json");
            EXPECT_EQ(scoresOn(loaded, 3), expected) << "trial " << trial << " loaded a different model";
        }
        catch (const Error &)
        {
            ++rejected;
        }
    }
    EXPECT_GT(rejected, 300);
}

TEST(GnnModel, MismatchedOrForeignFilesAreRejectedWithTheirName)
{
    test::TempDirectory dir;
    EXPECT_THROW(GnnModel::load(dir.file("missing.json")), Error);
    test::writeBytes(dir.file("labels.db"), std::string("SQLite format 3\0garbage", 23));
    try
    {
        GnnModel::load(dir.file("labels.db"));
        FAIL() << "a non-model file loaded";
    }
    catch (const Error &e)
    {
        EXPECT_NE(std::string(e.what()).find("labels.db"), std::string::npos);
    }
    // A future format version.
    std::string text = smallModel(PredictionTask::Regress).toText();
    const std::string format = "ompl_portfolio.model/1";
    text.replace(text.find(format), format.size(), "ompl_portfolio.model/9");
    EXPECT_THROW(GnnModel::fromText(text, "v9.json"), Error);

    // Architecture and planner list that disagree.
    GnnArchitecture a;
    a.outputs = 3;
    EXPECT_THROW(GnnModel(a, GraphOptions{}, PredictionTask::Regress, {"RRT", "TRRT"}), Error);
    a.outputs = 2;
    EXPECT_THROW(
        GnnModel(a, GraphOptions{FeatureSchema::Spatial13, 4}, PredictionTask::Regress, {"RRT", "TRRT"}),
        Error);
}

TEST(GnnModel, ASceneOfAnotherSchemaIsAnErrorNotAGuess)
{
    const GnnModel model = smallModel(PredictionTask::Regress);
    Scene scene = Nav2dGenerator().generate(3, 1).scene();
    scene.objects[1].kind = ObjectKind::InactiveLink;
    EXPECT_THROW(model.predict(scene), Error);
}
