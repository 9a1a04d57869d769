// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_portfolio/core/Error.h"
#include "ompl_portfolio/core/Hash.h"
#include "ompl_portfolio/core/SplitMix64.h"
#include "ompl_portfolio/nn/GnnModel.h"
#include "ompl_portfolio/nn/RuntimePredictor.h"
#include "ompl_portfolio/problems/Nav2dGenerator.h"

#include "support/TempDirectory.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cstring>
#include <functional>

using namespace ompl_portfolio;

namespace
{
    GnnModel smallModel(PredictionTask task, Aggregation aggregation = Aggregation::Sum,
                        Readout readout = Readout::Sum)
    {
        GnnArchitecture a;
        a.nodeFeatures = 8;
        a.edgeConv = {{8, 8}, {4}};
        a.head = {6};
        a.outputs = 4;
        a.aggregation = aggregation;
        a.readout = readout;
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

TEST(GnnModel, AggregationAndReadoutAreSavedAndLoaded)
{
    test::TempDirectory dir;
    for (const auto &[aggregation, readout] :
         {std::pair{Aggregation::Mean, Readout::Mean}, std::pair{Aggregation::Mean, Readout::Sqrt},
          std::pair{Aggregation::Sum, Readout::Mean}})
    {
        const GnnModel model = smallModel(PredictionTask::Regress, aggregation, readout);
        model.save(dir.file("m.json"));
        const GnnModel loaded = GnnModel::load(dir.file("m.json"));
        EXPECT_EQ(loaded.network().architecture(), model.network().architecture());
        const auto a = scoresOn(model, 10), b = scoresOn(loaded, 10);
        EXPECT_EQ(0, std::memcmp(a.data(), b.data(), a.size() * sizeof(double)));
        // The options change the function: the same weights with sums predict otherwise.
        EXPECT_NE(a, scoresOn(smallModel(PredictionTask::Regress), 10));
    }
}

TEST(GnnModel, UnknownAggregationOrReadoutIsAnError)
{
    for (const char *field : {"aggregation", "readout"})
    {
        nlohmann::ordered_json j = nlohmann::ordered_json::parse(
            smallModel(PredictionTask::Regress, Aggregation::Mean, Readout::Mean).toText());
        j["architecture"][field] = "max";
        // Re-checksum so the value itself, not the checksum, is what the loader rejects.
        j.erase("fnv1a64");
        j["fnv1a64"] = toHex(fnv1a64(j.dump()));
        try
        {
            GnnModel::fromText(j.dump(), "max.json");
            ADD_FAILURE() << field << " 'max' loaded";
        }
        catch (const Error &e)
        {
            EXPECT_NE(std::string(e.what()).find("max.json"), std::string::npos) << e.what();
            EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
        }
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

// The model shipped before the architecture had "aggregation" and "readout" fields (kept as a
// test file): it must load as sum aggregation and sum readout and predict exactly what the code
// that wrote it predicted (these bit patterns were produced by that code, before the fields existed).
TEST(GnnModel, ModelWithoutAggregationFieldsPredictsAsBefore)
{
    const GnnModel model = GnnModel::load(std::string(OMPL_PORTFOLIO_SOURCE_DIR) +
                                          "/tests/data/gnn_model_without_aggregation_fields.json");
    EXPECT_EQ(model.network().architecture().aggregation, Aggregation::Sum);
    EXPECT_EQ(model.network().architecture().readout, Readout::Sum);
    const std::vector<double> scores = scoresOn(model, 6);
    const std::vector<std::uint64_t> expected = {
        0xc0124f60360e2d38ULL, 0xc0180cd67250c8ceULL, 0xc01f43944c8a2d50ULL, 0xc014859addcedf80ULL,
        0xc016504d82a9b350ULL, 0xc01d34d4b0a19810ULL, 0xc01f9027255db310ULL, 0xc01ad0c349205d80ULL,
        0xbffaccd3316c8980ULL, 0xc00d4d17f413d3a0ULL, 0xc00e9868585b7700ULL, 0xc00dfe0fe93aac00ULL,
        0x3fbcd522e17b1800ULL, 0xc014d5fa6d0e2f70ULL, 0xc019f8dd43d1e710ULL, 0xc0127b8e2b5ad100ULL,
        0xc0269fd4ec83e020ULL, 0xc020564f07fbbc48ULL, 0xc023bc309cbb3080ULL, 0xc01d015440a22e80ULL,
        0xc008d9b62eacf490ULL, 0xc01576a0151371ccULL, 0xc01dddfc6363fa58ULL, 0xc0142e8663ccd100ULL};
    ASSERT_EQ(scores.size(), expected.size());
    for (std::size_t i = 0; i < scores.size(); ++i)
    {
        std::uint64_t bits = 0;
        std::memcpy(&bits, &scores[i], sizeof bits);
        EXPECT_EQ(bits, expected[i]) << "score " << i << " = " << scores[i] << " bits 0x" << std::hex << bits;
    }
}

namespace
{
    GnnModel modelWithHandMadeFeatures()
    {
        GnnArchitecture a;
        a.nodeFeatures = 8;
        a.edgeConv = {{8}, {4}};
        a.globalInputs = globalFeatureCount(GlobalFeatures::HandMade);
        a.globalBranch = {5};
        a.head = {6};
        a.outputs = 2;
        a.aggregation = Aggregation::Mean;
        a.readout = Readout::Sqrt;
        GnnModel model(a, GraphOptions{}, PredictionTask::Regress, {"RRT", "RRTConnect"}, GlobalFeatures::HandMade);
        model.network().initialize(5);
        for (int i = 0; i < a.globalInputs; ++i)
        {
            model.globalMean[i] = 0.2f * static_cast<float>(i);
            model.globalScale[i] = 1.0f + 0.3f * static_cast<float>(i);
        }
        return model;
    }
} // namespace

TEST(GnnModel, GlobalFeaturesAreSavedLoadedAndUsed)
{
    test::TempDirectory dir;
    const GnnModel model = modelWithHandMadeFeatures();
    model.save(dir.file("g.json"));
    const GnnModel loaded = GnnModel::load(dir.file("g.json"));
    EXPECT_EQ(loaded.globalFeatures(), GlobalFeatures::HandMade);
    EXPECT_EQ(loaded.toText(), model.toText());
    const auto a = scoresOn(model, 10), b = scoresOn(loaded, 10);
    EXPECT_EQ(0, std::memcmp(a.data(), b.data(), a.size() * sizeof(double)));

    // The branch's inputs reach the output: other normalisation, other predictions.
    GnnModel shifted = model;
    shifted.globalMean.array() += 1.0f;
    EXPECT_NE(scoresOn(shifted, 10), a);

    // A model with global inputs cannot silently run on a graph alone.
    const Nav2dProblem problem = Nav2dGenerator().generate(3, 0);
    double scores[2];
    EXPECT_THROW(model.predictGraph(buildGraph(problem.scene(), model.graphOptions()), scores), Error);
    const std::vector<float> global = model.globalInputsOf(problem.scene());
    model.predictGraph(buildGraph(problem.scene(), model.graphOptions()), scores, global.data());
    const std::vector<double> viaScene = model.predict(problem.scene());
    EXPECT_EQ(scores[0], viaScene[0]);
    EXPECT_EQ(scores[1], viaScene[1]);
}

TEST(GnnModel, GlobalFeaturesMustMatchTheArchitecture)
{
    GnnArchitecture a;
    a.globalInputs = 3;
    a.globalBranch = {4};
    a.outputs = 1;
    EXPECT_THROW(GnnModel(a, GraphOptions{}, PredictionTask::Regress, {"RRT"}, GlobalFeatures::HandMade), Error);
    EXPECT_THROW(GnnModel(a, GraphOptions{}, PredictionTask::Regress, {"RRT"}, GlobalFeatures::None), Error);

    nlohmann::ordered_json j = nlohmann::ordered_json::parse(modelWithHandMadeFeatures().toText());
    for (const char *bad : {"hand", "none"})
    {
        j["global_features"] = bad;
        j.erase("fnv1a64");
        j["fnv1a64"] = toHex(fnv1a64(j.dump()));
        try
        {
            GnnModel::fromText(j.dump(), "global.json");
            ADD_FAILURE() << "global_features '" << bad << "' loaded";
        }
        catch (const Error &e)
        {
            EXPECT_NE(std::string(e.what()).find("global.json"), std::string::npos) << e.what();
            EXPECT_NE(std::string(e.what()).find("global"), std::string::npos) << e.what();
        }
    }
    EXPECT_THROW(globalFeaturesFromString("all"), Error);
}

namespace
{
    /// `text` after `edit` on its JSON, with the checksum recomputed (a deliberate, not a damaged, edit).
    std::string edited(const std::string &text, const std::function<void(nlohmann::ordered_json &)> &edit)
    {
        nlohmann::ordered_json j = nlohmann::ordered_json::parse(text);
        edit(j);
        j.erase("fnv1a64");
        j["fnv1a64"] = toHex(fnv1a64(j.dump()));
        return j.dump();
    }

    std::string loadError(const std::string &text)
    {
        try
        {
            GnnModel::fromText(text, "m.json");
        }
        catch (const Error &e)
        {
            return e.what();
        }
        return "no error";
    }
} // namespace

TEST(GnnModel, AWeightBeyondFloatRangeIsRejectedAtLoad)
{
    const std::string text = smallModel(PredictionTask::Regress).toText();
    // 1e300 is a finite double but infinity as a float32: every prediction was NaN.
    EXPECT_EQ(loadError(edited(text, [](auto &j) { j["parameters"]["values"][5] = 1e300; })),
              "model 'm.json': field 'parameters.values[5]' must be a finite float32 number, found 1e+300");
    EXPECT_EQ(loadError(edited(text, [](auto &j) { j["normalisation"]["output_scale"][1] = -1e39; })),
              "model 'm.json': field 'normalisation.output_scale[1]' must be a finite float32 number, found -1e+39");
    EXPECT_EQ(loadError(edited(text, [](auto &j) { j["normalisation"]["feature_scale"][0] = 0.0; })),
              "model 'm.json': field 'normalisation.feature_scale[0]' must be a positive number");
    EXPECT_EQ(loadError(edited(text, [](auto &) {})), "no error");
}

TEST(GnnModel, AnInconsistentArchitectureNamesTheFileAndItsFields)
{
    // The issue's audit saw "inconsistent network architecture" alone: which file, which fields?
    const std::string text = smallModel(PredictionTask::Regress).toText();
    const std::string e = loadError(edited(text, [](auto &j) { j["architecture"]["global_inputs"] = 3; }));
    EXPECT_EQ(e.rfind("model 'm.json': inconsistent network architecture: ", 0), 0u) << e;
    EXPECT_NE(e.find("global_inputs (3) must be 0 exactly when global_branch (0 layers) is empty"),
              std::string::npos)
        << e;
    EXPECT_EQ(e.find('\n'), std::string::npos) << e;
}

TEST(GnnModel, DuplicatePlannerNamesAreRejected)
{
    const std::string text = smallModel(PredictionTask::Regress).toText();
    EXPECT_EQ(loadError(edited(text, [](auto &j) { j["planners"][2] = "RRT"; })),
              "model 'm.json': field 'planners' names 'RRT' twice");
}

TEST(GnnModel, DeeplyNestedFileIsAnErrorNotAStackOverflow)
{
    std::string text = smallModel(PredictionTask::Regress).toText();
    text.insert(1, "\"deep\":" + std::string(100000, '[') + std::string(100000, ']') + ",");
    EXPECT_EQ(loadError(text).rfind("model 'm.json': JSON nested deeper than 64 levels (at byte ", 0), 0U)
        << loadError(text);
    // Through the kind dispatch too (predict, explain, evaluate load that way).
    try
    {
        predictorFromText(text, "m.json");
        FAIL() << "loaded";
    }
    catch (const Error &e)
    {
        EXPECT_EQ(std::string(e.what()).rfind("model 'm.json': JSON nested deeper than 64 levels", 0), 0U) << e.what();
    }
}
