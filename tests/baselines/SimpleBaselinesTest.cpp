// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_portfolio/baselines/SimpleBaselines.h"
#include "ompl_portfolio/core/Error.h"
#include "ompl_portfolio/nn/train/FitOptions.h"

#include "support/Problems.h"

#include <gtest/gtest.h>

#include <cmath>
#include <thread>

using namespace ompl_portfolio;

namespace
{
    /// Three problems with 0, 2 and 1 obstacles; planner times chosen by hand.
    RuntimeDataset handDataset()
    {
        RuntimeDataset d;
        d.planners = {"A", "B", "C"};
        d.timeoutSeconds = 1.0;
        Nav2dProblem open = test::openProblem("open");
        Nav2dProblem easy = test::easyProblem("easy");
        Nav2dProblem single = test::openProblem("single");
        single.obstacles.push_back(PlanarBox{PlanarPose{0.3, 0.5, 0.0}, 0.05, 0.2});
        const std::vector<std::vector<double>> times{{0.5, 0.2, 0.3}, {0.1, 0.6, 0.2}, {0.3, 0.3, 0.4}};
        const Nav2dProblem problems[] = {open, easy, single};
        for (int i = 0; i < 3; ++i)
        {
            LabelledProblem lp;
            lp.problem = makeNav2dFamilyProblem(problems[i]);
            lp.meanSeconds = times[static_cast<std::size_t>(i)];
            lp.solvedRuns = {1, 1, 1};
            lp.runs = {1, 1, 1};
            d.problems.push_back(lp);
        }
        return d;
    }
} // namespace

TEST(LeastObstacles, ScoresProblemsByObstacleCountAndTiesPlanners)
{
    const RuntimeDataset d = handDataset();
    const LeastObstaclesPredictor predictor(d.planners);
    EXPECT_EQ(predictor.predict(d.problems[0].problem->scene()), std::vector<double>(3, 0.0));
    EXPECT_EQ(predictor.predict(d.problems[1].problem->scene()), std::vector<double>(3, 2.0));
    EXPECT_EQ(predictor.predict(d.problems[2].problem->scene()), std::vector<double>(3, 1.0));
    const std::vector<std::size_t> planOrder{0, 1, 2};
    EXPECT_EQ(predictor.ranking(d.problems[1].problem->scene()), planOrder);
    EXPECT_FALSE(predictor.predictsTime());
}

TEST(SingleBest, RanksPlannersByTotalTrainingTime)
{
    const RuntimeDataset d = handDataset();
    // Totals over all three: A 0.9, B 1.1, C 0.9 -> A, C (tie kept in planner order), B.
    const SingleBestPredictor all = SingleBestPredictor::fromTraining(d, {0, 1, 2});
    EXPECT_EQ(all.fixedRanking(), (std::vector<std::size_t>{0, 2, 1}));
    EXPECT_EQ(all.predict(d.problems[0].problem->scene()), (std::vector<double>{0.0, 2.0, 1.0}));
    // On problem 0 alone: B 0.2, C 0.3, A 0.5.
    const SingleBestPredictor first = SingleBestPredictor::fromTraining(d, {0});
    EXPECT_EQ(first.fixedRanking(), (std::vector<std::size_t>{1, 2, 0}));
    EXPECT_EQ(first.ranking(d.problems[2].problem->scene()), first.fixedRanking());
    EXPECT_THROW(SingleBestPredictor::fromTraining(d, {}), Error);
    EXPECT_THROW(SingleBestPredictor::fromTraining(d, {3}), Error);
}

TEST(Oracle, ReturnsTheTrueLogTimesOfKnownScenesOnly)
{
    const RuntimeDataset d = handDataset();
    const OraclePredictor oracle(d);
    for (const LabelledProblem &lp : d.problems)
    {
        const std::vector<double> scores = oracle.predict(lp.problem->scene());
        ASSERT_EQ(scores.size(), 3u);
        for (std::size_t p = 0; p < 3; ++p)
            EXPECT_DOUBLE_EQ(scores[p], std::log(lp.meanSeconds[p]));
    }
    EXPECT_EQ(oracle.ranking(d.problems[1].problem->scene()), (std::vector<std::size_t>{0, 2, 1}));
    Nav2dProblem unknown = test::openProblem("unknown");
    unknown.goal.x = 0.1;
    EXPECT_THROW(oracle.predict(unknown.scene()), Error);
    // The same scene with other labels is ambiguous.
    RuntimeDataset clash = d;
    clash.problems.push_back(d.problems[0]);
    clash.problems.back().meanSeconds = {1.0, 1.0, 1.0};
    EXPECT_THROW(OraclePredictor{clash}, Error);
}

TEST(Random, IsDeterministicPerSceneAndSeedAndThreadSafe)
{
    const RuntimeDataset d = handDataset();
    const RandomPredictor random(d.planners, 5);
    const Scene scene = d.problems[1].problem->scene();
    const std::vector<double> scores = random.predict(scene);
    for (double s : scores)
    {
        EXPECT_GE(s, 0.0);
        EXPECT_LT(s, 1.0);
    }
    EXPECT_NE(scores[0], scores[1]);
    EXPECT_EQ(random.predict(d.problems[0].problem->scene()), random.predict(d.problems[0].problem->scene()));
    EXPECT_NE(random.predict(d.problems[0].problem->scene()), scores);
    EXPECT_NE(RandomPredictor(d.planners, 6).predict(scene), scores);
    std::vector<double> fromThread;
    std::thread([&] { fromThread = random.predict(scene); }).join();
    EXPECT_EQ(fromThread, scores);
}
