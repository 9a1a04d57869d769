// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_portfolio/problems/Nav2dFamily.h"
#include "ompl_portfolio/core/Error.h"
#include "ompl_portfolio/core/SplitMix64.h"
#include "ompl_portfolio/dataset/SelectionMetrics.h"
#include "ompl_portfolio/nn/FcModel.h"
#include "ompl_portfolio/nn/train/FcTrainer.h"
#include "ompl_portfolio/problems/Nav2dGenerator.h"

#include "support/TempDirectory.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace ompl_portfolio;

namespace
{
    FcModel smallModel(PredictionTask task)
    {
        FcArchitecture a;
        a.gridInputs = 36;
        a.gridBranch = {8, 4};
        a.poseBranch = {5};
        a.trunk = {6};
        a.outputs = 4;
        FcModel model(a, GridOptions{6, 2}, task, {"RRT", "RRTConnect", "TRRT", "LazyRRT"});
        model.network().initialize(21);
        model.outputOffset.setConstant(-3.0f);
        model.outputScale.setConstant(1.5f);
        model.metricsJson = R"({"test_accuracy":0.5})";
        return model;
    }

    std::vector<double> scoresOn(const RuntimePredictor &model, int problems)
    {
        std::vector<double> all;
        for (int i = 0; i < problems; ++i)
        {
            const auto s = model.predict(Nav2dGenerator().generate(3, static_cast<std::uint64_t>(i)).scene());
            all.insert(all.end(), s.begin(), s.end());
        }
        return all;
    }

    /// Planner "Few" is fast with few obstacles, "Many" with many (as in GnnTrainerTest).
    RuntimeDataset syntheticDataset(int problems)
    {
        RuntimeDataset d;
        d.planners = {"Few", "Many"};
        d.timeoutSeconds = 1.0;
        d.fingerprint = "synthetic";
        const Nav2dGenerator generator;
        for (int i = 0; i < problems; ++i)
        {
            LabelledProblem lp;
            const Nav2dProblem problem = generator.generate(17, static_cast<std::uint64_t>(i));
            lp.problem = makeNav2dFamilyProblem(problem);
            const double n = static_cast<double>(problem.obstacles.size());
            lp.meanSeconds = {0.002 * n * n, 0.02};
            lp.solvedRuns = {10, 10};
            lp.runs = {10, 10};
            d.problems.push_back(lp);
        }
        return d;
    }

    FcTrainOptions quickOptions()
    {
        FcTrainOptions o;
        o.grid = GridOptions{12, 2};
        o.gridBranch = {16, 8};
        o.poseBranch = {8};
        o.trunk = {16};
        o.epochs = 40;
        o.batchSize = 16;
        o.learningRate = 3e-3;
        return o;
    }
} // namespace

TEST(FcModel, SavedAndLoadedModelPredictsBitIdentically)
{
    for (PredictionTask task : {PredictionTask::Regress, PredictionTask::Classify})
    {
        const FcModel model = smallModel(task);
        test::TempDirectory dir;
        model.save(dir.file("fc.json"));
        const FcModel loaded = FcModel::load(dir.file("fc.json"));
        EXPECT_EQ(loaded.network().parameters(), model.network().parameters());
        EXPECT_EQ(scoresOn(loaded, 4), scoresOn(model, 4));
        EXPECT_EQ(loaded.toText(), model.toText());
        const auto any = loadPredictor(dir.file("fc.json"));
        EXPECT_EQ(scoresOn(*any, 4), scoresOn(model, 4));
        EXPECT_EQ(any->predictsTime(), task == PredictionTask::Regress);
    }
}

TEST(FcModel, ClassifierScoresAreNegativeLogProbabilities)
{
    const auto scores = smallModel(PredictionTask::Classify).predict(Nav2dGenerator().generate(3, 1).scene());
    double total = 0.0;
    for (double s : scores)
        total += std::exp(-s);
    EXPECT_NEAR(total, 1.0, 1e-6);
}

TEST(FcModel, EveryTruncationIsAClearError)
{
    const std::string text = smallModel(PredictionTask::Regress).toText();
    for (std::size_t length = 0; length + 1 < text.size();
         length += std::max<std::size_t>(1, text.size() / 300))
    {
        try
        {
            FcModel::fromText(text.substr(0, length), "cut.json");
            ADD_FAILURE() << "a model cut at " << length << " of " << text.size() << " bytes loaded";
        }
        catch (const Error &e)
        {
            EXPECT_NE(std::string(e.what()).find("cut.json"), std::string::npos) << e.what();
        }
    }
}

// Seeded byte mutations, the base64 weights included: each fails with an Error or (a change
// JSON ignores) loads a model that predicts exactly what the original does.
TEST(FcModel, MutatedFilesNeverLoadAsADifferentModel)
{
    const FcModel original = smallModel(PredictionTask::Regress);
    const std::string text = original.toText();
    const auto expected = scoresOn(original, 3);
    SplitMix64 rng(77);
    const char replacements[] = "0123456789.-eE+,:[]{}\" aZ/=\n";
    int rejected = 0;
    for (int trial = 0; trial < 300; ++trial)
    {
        std::string mutated = text;
        const int edits = 1 + static_cast<int>(rng.next() % 3);
        for (int e = 0; e < edits; ++e)
            mutated[rng.next() % mutated.size()] = replacements[rng.next() % (sizeof replacements - 1)];
        try
        {
            const FcModel loaded = FcModel::fromText(mutated, "mutated.json");
            EXPECT_EQ(scoresOn(loaded, 3), expected) << "trial " << trial << " loaded a different model";
        }
        catch (const Error &)
        {
            ++rejected;
        }
    }
    EXPECT_GT(rejected, 250);
}

TEST(FcModel, ForeignKindsAndBadShapesAreRejected)
{
    const std::string text = smallModel(PredictionTask::Regress).toText();
    std::string gnn = text;
    gnn.replace(gnn.find("\"kind\":\"fc\""), 11, "\"kind\":\"gn\"");
    try
    {
        FcModel::fromText(gnn, "other.json");
        FAIL() << "a model of another kind loaded";
    }
    catch (const Error &e)
    {
        EXPECT_NE(std::string(e.what()).find("other.json"), std::string::npos) << e.what();
    }
    FcArchitecture a;
    a.gridInputs = 30; // not a square of the resolution
    EXPECT_THROW(FcModel(a, GridOptions{6, 1}, PredictionTask::Regress, {"A", "B", "C", "D"}), Error);
    a.gridInputs = 36;
    EXPECT_THROW(FcModel(a, GridOptions{6, 1}, PredictionTask::Regress, {"A", "B"}), Error);
}

TEST(FcTrainer, LearnsASelectionRuleAndIsDeterministic)
{
    const RuntimeDataset d = syntheticDataset(200);
    const FcTrainOptions o = quickOptions();
    const FcTrainResult r = trainFc(d, o);
    ASSERT_FALSE(r.history.empty());
    EXPECT_LT(r.history.back().trainLoss, r.history.front().trainLoss);
    std::size_t few = 0;
    for (const auto &p : d.problems)
        few += p.fastest() == 0 ? 1 : 0;
    const double majority = std::max(few, d.problems.size() - few) / static_cast<double>(d.problems.size());
    std::vector<std::vector<double>> scores, times;
    for (std::size_t i : r.split.test)
    {
        scores.push_back(r.model.predict(d.problems[i].problem->scene()));
        times.push_back(d.problems[i].meanSeconds);
    }
    EXPECT_GT(selectionQuality(scores, times).accuracy, std::min(0.97, majority + 0.1));
    EXPECT_NE(r.model.metricsJson.find("test_gap_closed"), std::string::npos) << r.model.metricsJson;

    FcTrainOptions shorter = o;
    shorter.epochs = 3;
    const std::string once = trainFc(d, shorter).model.toText();
    EXPECT_EQ(trainFc(d, shorter).model.toText(), once);
    shorter.seed = 2;
    EXPECT_NE(trainFc(d, shorter).model.toText(), once);
}

TEST(FcTrainer, RejectsEmptyDataAndBadOptions)
{
    EXPECT_THROW(trainFc(RuntimeDataset{}, quickOptions()), Error);
    FcTrainOptions o = quickOptions();
    o.grid.resolution = 0;
    EXPECT_THROW(trainFc(syntheticDataset(20), o), Error);
}
