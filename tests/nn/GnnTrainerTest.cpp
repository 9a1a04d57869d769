// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_portfolio/problems/Nav2dFamily.h"
#include "ompl_portfolio/core/Error.h"
#include "ompl_portfolio/dataset/SelectionMetrics.h"
#include "ompl_portfolio/nn/train/GnnTrainer.h"
#include "ompl_portfolio/problems/Nav2dGenerator.h"

#include <gtest/gtest.h>

using namespace ompl_portfolio;

namespace
{
    /// Labels a learner can find from the graph: planner "Few" is fast with few obstacles,
    /// planner "Many" is fast with many.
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

    TrainOptions quickOptions(PredictionTask task)
    {
        TrainOptions o;
        o.task = task;
        o.edgeConv = {{16, 16}, {8}};
        o.head = {16};
        o.epochs = 40;
        o.batchSize = 16;
        o.learningRate = 3e-3;
        o.patience = 40;
        return o;
    }
} // namespace

TEST(GnnTrainer, LearnsASelectionRuleFromGraphs)
{
    const RuntimeDataset d = syntheticDataset(200);
    for (const double relative : {0.0, 1.0})
        for (PredictionTask task : {PredictionTask::Regress, PredictionTask::Classify})
        {
            TrainOptions options = quickOptions(task);
            options.relativeWeight = relative;
            const TrainResult r = trainGnn(d, options);
            ASSERT_FALSE(r.history.empty());
            EXPECT_LT(r.history.back().trainLoss, r.history.front().trainLoss);
            // Held-out accuracy well above always picking the more common winner.
            std::size_t few = 0;
            for (const auto &p : d.problems)
                few += p.fastest() == 0 ? 1 : 0;
            const double majority =
                std::max(few, d.problems.size() - few) / static_cast<double>(d.problems.size());
            std::vector<std::vector<double>> scores, times;
            for (std::size_t i : r.split.test)
            {
                scores.push_back(r.model.predict(d.problems[i].problem->scene()));
                times.push_back(d.problems[i].meanSeconds);
            }
            const SelectionQuality q = selectionQuality(scores, times);
            EXPECT_GT(q.accuracy, std::min(0.97, majority + 0.1)) << toString(task);
        }
}

TEST(GnnTrainer, IsDeterministicGivenItsSeeds)
{
    const RuntimeDataset d = syntheticDataset(60);
    TrainOptions o = quickOptions(PredictionTask::Regress);
    o.epochs = 5;
    const TrainResult a = trainGnn(d, o), b = trainGnn(d, o);
    EXPECT_EQ(a.model.network().parameters(), b.model.network().parameters());
    EXPECT_EQ(a.model.toText(), b.model.toText());
    o.seed = 2;
    const TrainResult c = trainGnn(d, o);
    EXPECT_NE(a.model.network().parameters(), c.model.network().parameters());
    // The defaults are means; the paper's sums are as deterministic, and recorded in the model.
    EXPECT_EQ(c.model.network().architecture().aggregation, Aggregation::Mean);
    EXPECT_EQ(c.model.network().architecture().readout, Readout::Mean);
    o.aggregation = Aggregation::Sum;
    o.readout = Readout::Sum;
    const TrainResult m = trainGnn(d, o), n = trainGnn(d, o);
    EXPECT_EQ(m.model.toText(), n.model.toText());
    EXPECT_EQ(m.model.network().architecture().aggregation, Aggregation::Sum);
    EXPECT_EQ(m.model.network().architecture().readout, Readout::Sum);
    EXPECT_NE(m.model.network().parameters(), c.model.network().parameters());
}

TEST(GnnTrainer, RecordsSplitDataAndHeldOutMetricsInTheModel)
{
    const RuntimeDataset d = syntheticDataset(60);
    TrainOptions o = quickOptions(PredictionTask::Regress);
    o.epochs = 3;
    const TrainResult r = trainGnn(d, o);
    const std::string training = r.model.trainingJson, metrics = r.model.metricsJson;
    EXPECT_NE(training.find("\"data_fingerprint\":\"synthetic\""), std::string::npos) << training;
    EXPECT_NE(training.find("\"split_seed\":1"), std::string::npos) << training;
    EXPECT_NE(metrics.find("test_spearman"), std::string::npos) << metrics;
    EXPECT_EQ(r.split.train.size() + r.split.validation.size() + r.split.test.size(), d.problems.size());
}

TEST(GnnTrainer, SplitIsByProblemAndStableWhenProblemsAreAdded)
{
    const RuntimeDataset small = syntheticDataset(100), large = syntheticDataset(300);
    const DatasetSplit a = splitByProblem(small, 4), b = splitByProblem(large, 4);
    for (std::size_t i : a.test)
        EXPECT_NE(std::find(b.test.begin(), b.test.end(), i), b.test.end());
    const double fraction = static_cast<double>(b.test.size()) / 300.0;
    EXPECT_GT(fraction, 0.12);
    EXPECT_LT(fraction, 0.28);
}

TEST(GnnTrainer, RejectsEmptyDataAndBadOptions)
{
    EXPECT_THROW(trainGnn(RuntimeDataset{}, quickOptions(PredictionTask::Regress)), Error);
    TrainOptions o = quickOptions(PredictionTask::Regress);
    o.learningRate = 0;
    EXPECT_THROW(trainGnn(syntheticDataset(20), o), Error);
}

TEST(SelectionMetrics, SpearmanAndSelectionQualityOnHandComputedCases)
{
    EXPECT_NEAR(spearman({1, 2, 3, 4}, {10, 20, 30, 40}), 1.0, 1e-12);
    EXPECT_NEAR(spearman({1, 2, 3, 4}, {4, 3, 2, 1}), -1.0, 1e-12);
    // Ties take average ranks: a = {1, 2, 2, 3} has ranks {0, 1.5, 1.5, 3}.
    EXPECT_NEAR(spearman({1, 2, 2, 3}, {1, 2, 3, 4}), 0.9486832980505138, 1e-9);
    const SelectionQuality q =
        selectionQuality({{0.1, 0.2}, {0.5, 0.4}, {0.3, 0.3}}, {{1, 2}, {3, 4}, {5, 6}});
    EXPECT_DOUBLE_EQ(q.selectedSeconds, 1 + 4 + 5);
    EXPECT_DOUBLE_EQ(q.oracleSeconds, 1 + 3 + 5);
    EXPECT_NEAR(q.accuracy, 2.0 / 3.0, 1e-12);
}

TEST(GnnTrainer, LearnsWithHandMadeGlobalFeatures)
{
    const RuntimeDataset d = syntheticDataset(200);
    TrainOptions options = quickOptions(PredictionTask::Regress);
    options.globalFeatures = GlobalFeatures::HandMade;
    options.globalBranch = {8};
    const TrainResult r = trainGnn(d, options);
    EXPECT_EQ(r.model.globalFeatures(), GlobalFeatures::HandMade);
    EXPECT_EQ(r.model.network().architecture().globalBranch, std::vector<int>{8});
    // Standardisation fitted on the training split: the obstacle count (feature 0) varies.
    EXPECT_NE(r.model.globalScale[0], 1.0f);
    EXPECT_LT(r.history.back().trainLoss, r.history.front().trainLoss);
    std::vector<std::vector<double>> scores, times;
    for (std::size_t i : r.split.test)
    {
        scores.push_back(r.model.predict(d.problems[i].problem->scene()));
        times.push_back(d.problems[i].meanSeconds);
    }
    EXPECT_GT(selectionQuality(scores, times).accuracy, 0.9);

    options.globalBranch.clear();
    EXPECT_THROW(trainGnn(d, options), Error);
}
