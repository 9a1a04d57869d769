// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_portfolio/eval/PortfolioEvaluation.h"
#include "ompl_portfolio/core/Error.h"

#include "support/Problems.h"

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <map>
#include <memory>

using namespace ompl_portfolio;

namespace
{
    /// Planners A and B, timeout 1 s, 10 runs each. Test problems 0-3, training problems 4-5.
    ///   p0: A 0.2, B 0.1     p1: A 0.3, B 0.6     p2: A never solved (1.0), B 0.4
    ///   p3: neither planner ever solves it       p4, p5 (train): A 0.1, B 0.5 -> SBS = A
    /// Solvable test problems p0-p2: SBS 0.2 + 0.3 + 1.0 = 1.5 s, oracle 0.1 + 0.3 + 0.4 = 0.8 s.
    RuntimeDataset handDataset()
    {
        RuntimeDataset d;
        d.planners = {"A", "B"};
        d.timeoutSeconds = 1.0;
        const std::vector<std::vector<double>> times{{0.2, 0.1}, {0.3, 0.6}, {1.0, 0.4},
                                                     {1.0, 1.0}, {0.1, 0.5}, {0.1, 0.5}};
        const std::vector<std::vector<int>> solved{{10, 10}, {10, 10}, {0, 10}, {0, 0}, {10, 10}, {10, 10}};
        for (std::size_t i = 0; i < times.size(); ++i)
        {
            LabelledProblem lp;
            lp.problem = makeNav2dFamilyProblem(test::openProblem("p" + std::to_string(i)));
            lp.meanSeconds = times[i];
            lp.solvedRuns = solved[i];
            lp.runs = {10, 10};
            d.problems.push_back(lp);
        }
        return d;
    }

    DatasetSplit handSplit()
    {
        DatasetSplit s;
        s.train = {4, 5};
        s.test = {0, 1, 2, 3};
        return s;
    }

    MethodScores method(const std::string &name, std::vector<std::vector<double>> scores, double overhead,
                        bool ranksProblems)
    {
        MethodScores m;
        m.name = name;
        m.kind = "test";
        m.ranksProblems = ranksProblems;
        m.overheadSeconds.assign(scores.size(), overhead);
        m.scores = std::move(scores);
        return m;
    }

    /// Picks A on p0 (0.2 s), B on p1 (0.6 s) and B on p2 (0.4 s): 1.2 s.
    MethodScores handMethod()
    {
        return method("M", {{0.0, 1.0}, {1.0, 0.0}, {1.0, 0.0}, {5.0, 5.0}}, 0.05, true);
    }

    const SelectionRow &row(const SelectionTable &t, const std::string &name)
    {
        for (const SelectionRow &r : t.rows)
            if (r.method == name)
                return r;
        throw Error("no row " + name);
    }

    /// Scores in planner order {B, A}, a fixed value each.
    class ReversedPredictor : public RuntimePredictor
    {
    public:
        explicit ReversedPredictor(std::vector<std::string> planners) : planners_(std::move(planners)) {}
        const std::vector<std::string> &planners() const override { return planners_; }
        bool predictsTime() const override { return true; }
        std::vector<double> predict(const Scene &) const override { return {2.0, 1.0}; }

    private:
        std::vector<std::string> planners_;
    };
} // namespace

TEST(SelectionTable, HandComputedRow)
{
    const RuntimeDataset d = handDataset();
    const std::vector<MethodScores> methods{oracleScores(d, handSplit().test), handMethod()};
    const SelectionTable t = selectionTable(d, handSplit(), methods, EvaluationOptions{});
    EXPECT_EQ(t.sbsPlanner, "A");
    EXPECT_NEAR(t.sbsSeconds, 1.5, 1e-12);
    EXPECT_NEAR(t.oracleSeconds, 0.8, 1e-12);
    EXPECT_EQ(t.solvableProblems, 3U);
    EXPECT_EQ(t.unsolved, std::vector<std::string>{"p3"});

    const SelectionRow &m = row(t, "M");
    EXPECT_NEAR(m.totalSeconds, 1.2, 1e-12);
    EXPECT_NEAR(m.overheadSeconds, 0.15, 1e-12) << "the unsolved problem's overhead is excluded too";
    EXPECT_NEAR(m.totalWithOverheadSeconds, 1.35, 1e-12);
    EXPECT_NEAR(m.gapClosed.value, 0.3 / 0.7, 1e-12);
    EXPECT_NEAR(m.gapClosedWithOverhead.value, 0.15 / 0.7, 1e-12);
    EXPECT_NEAR(m.mcpSeconds, 0.4 / 3.0, 1e-12);
    EXPECT_NEAR(m.par10Seconds, 0.4, 1e-12);
    EXPECT_NEAR(m.accuracy.value, 1.0 / 3.0, 1e-12);
    EXPECT_LE(m.gapClosed.interval.low, m.gapClosed.interval.high);
    EXPECT_GE(m.accuracy.interval.low, 0.0);
    EXPECT_LE(m.accuracy.interval.high, 1.0);

    const SelectionRow &oracle = row(t, "Oracle");
    EXPECT_NEAR(oracle.totalSeconds, 0.8, 1e-12);
    EXPECT_DOUBLE_EQ(oracle.gapClosed.value, 1.0);
    EXPECT_DOUBLE_EQ(oracle.gapClosed.interval.low, 1.0);
    EXPECT_DOUBLE_EQ(oracle.gapClosed.interval.high, 1.0);
    EXPECT_DOUBLE_EQ(oracle.accuracy.value, 1.0);
}

TEST(SelectionTable, TheCalibratedRowKeepsTheSingleBestUnlessAnotherIsClearlyFaster)
{
    const RuntimeDataset d = handDataset();
    // Log times: B predicted 1.65 x faster on p0, 20 x on p1, 1.5 x on p2.
    MethodScores model = method("M",
                                {{std::log(0.33), std::log(0.2)},
                                 {std::log(2.0), std::log(0.1)},
                                 {std::log(0.6), std::log(0.4)},
                                 {0.0, 0.0}},
                                0.05, true);
    Applicability record;
    record.preferredPlanner = "A";
    record.switchMargin = 2.0;
    record.labelMinSeconds = 0.001;
    record.labelMaxSeconds = 1.0;
    const MethodScores preferring = withCalibratedRanking(model, record, d.planners);
    EXPECT_EQ(preferring.name, "M (calibrated, margin 2)");
    EXPECT_FALSE(preferring.ranksProblems); // its scores are no longer times
    const std::vector<MethodScores> methods{oracleScores(d, handSplit().test), model, preferring};
    const SelectionTable t = selectionTable(d, handSplit(), methods, EvaluationOptions{});
    EXPECT_NEAR(row(t, "M").totalSeconds, 0.1 + 0.6 + 0.4, 1e-12);                        // B, B, B
    EXPECT_NEAR(row(t, "M (calibrated, margin 2)").totalSeconds, 0.2 + 0.6 + 1.0, 1e-12); // A, B, A
}

TEST(SelectionTable, NoiseCeilingPicksByOneHalfAndScoresOnTheOther)
{
    RuntimeDataset d = handDataset();
    // Without halves there is no ceiling, and no fraction of it.
    {
        const SelectionTable t = selectionTable(d, handSplit(), {handMethod()}, EvaluationOptions{});
        EXPECT_TRUE(std::isnan(t.noiseCeiling.value));
        EXPECT_TRUE(std::isnan(t.rows.front().fractionOfCeiling.value));
    }
    // Halves (A, B): p0 first (0.1, 0.2) -> picks A, second (0.3, 0.0); p1 first (0.3, 0.6) -> A,
    // second (0.3, 0.6); p2 first (1.0, 0.5) -> B, second (1.0, 0.3). On the second halves: SBS (A)
    // 0.3 + 0.3 + 1.0 = 1.6, oracle 0.0 + 0.3 + 0.3 = 0.6, the half-oracle 0.3 + 0.3 + 0.3 = 0.9:
    // ceiling (1.6 - 0.9) / (1.6 - 0.6) = 0.7.
    const std::vector<std::vector<double>> first{{0.1, 0.2}, {0.3, 0.6}, {1.0, 0.5}, {1.0, 1.0}};
    const std::vector<std::vector<double>> second{{0.3, 0.0}, {0.3, 0.6}, {1.0, 0.3}, {1.0, 1.0}};
    for (std::size_t i = 0; i < first.size(); ++i)
    {
        d.problems[i].firstHalfSeconds = first[i];
        d.problems[i].secondHalfSeconds = second[i];
    }
    const SelectionTable t = selectionTable(d, handSplit(), {handMethod()}, EvaluationOptions{});
    EXPECT_NEAR(t.noiseCeiling.value, 0.7, 1e-12);
    EXPECT_LE(t.noiseCeiling.interval.low, t.noiseCeiling.interval.high);
    const SelectionRow &m = t.rows.front();
    EXPECT_NEAR(m.fractionOfCeiling.value, (0.3 / 0.7) / 0.7, 1e-12);
    EXPECT_LE(m.fractionOfCeiling.interval.low, m.fractionOfCeiling.interval.high);
    // A covered problem without halves leaves the table without a ceiling.
    d.problems[1].secondHalfSeconds.clear();
    EXPECT_TRUE(
        std::isnan(selectionTable(d, handSplit(), {handMethod()}, EvaluationOptions{}).noiseCeiling.value));
}

TEST(SelectionTable, SingleBestClosesNothingAndPaysPar10ForItsTimeouts)
{
    const RuntimeDataset d = handDataset();
    const std::vector<MethodScores> methods{
        method("always A", std::vector<std::vector<double>>(4, {0.0, 1.0}), 0.0, false)};
    const SelectionRow r = selectionTable(d, handSplit(), methods, EvaluationOptions{}).rows.front();
    EXPECT_DOUBLE_EQ(r.gapClosed.value, 0.0);
    EXPECT_DOUBLE_EQ(r.gapClosed.interval.low, 0.0);
    EXPECT_DOUBLE_EQ(r.gapClosed.interval.high, 0.0);
    EXPECT_NEAR(r.par10Seconds, (0.2 + 0.3 + 10.0) / 3.0, 1e-12);
}

TEST(SelectionTable, RejectsIncompleteMethodsAndAllUnsolved)
{
    const RuntimeDataset d = handDataset();
    const std::vector<MethodScores> short_{method("short", {{0.0, 1.0}}, 0.0, true)};
    EXPECT_THROW(selectionTable(d, handSplit(), short_, EvaluationOptions{}), Error);
    DatasetSplit onlyUnsolved = handSplit();
    onlyUnsolved.test = {3};
    EXPECT_THROW(selectionTable(d, onlyUnsolved, {}, EvaluationOptions{}), Error);
}

TEST(EasiestProblemTable, HandComputedTotalsAndRandomTies)
{
    const RuntimeDataset d = handDataset();
    const std::vector<std::size_t> test = handSplit().test;
    EvaluationOptions options;
    options.table2Iterations = 100;
    options.table2MinProblems = 10; // capped at the 4 held-out problems: every draw is all of them
    options.table2MaxProblems = 10;
    const std::vector<MethodScores> methods{
        oracleScores(d, test), handMethod(),
        method("classifier", std::vector<std::vector<double>>(4, {0.0, 1.0}), 0.0, false)};
    const EasiestProblemTable t = easiestProblemTable(d, test, methods, options);
    EXPECT_EQ(t.minProblems, 4U);
    EXPECT_EQ(t.maxProblems, 4U);
    ASSERT_EQ(t.methods, (std::vector<std::string>{"Oracle", "M"}));
    ASSERT_EQ(t.skipped.size(), 1U);
    EXPECT_NE(t.skipped[0].find("classifier"), std::string::npos);
    // Planner A: the easiest is p0 (0.2 s); M also scores p0 lowest for A.
    EXPECT_NEAR(t.totals[0][0], 20.0, 1e-9);
    EXPECT_NEAR(t.totals[0][1], 20.0, 1e-9);
    // Planner B: the easiest is p0 (0.1 s); M ties p1 (0.6 s) and p2 (0.4 s) and must pick both.
    EXPECT_NEAR(t.totals[1][0], 10.0, 1e-9);
    EXPECT_GT(t.totals[1][1], 40.0 + 1e-9);
    EXPECT_LT(t.totals[1][1], 60.0 - 1e-9);
}

TEST(EasiestProblemTable, DrawsBetweenMinAndMaxProblems)
{
    const RuntimeDataset d = handDataset();
    const std::vector<std::size_t> test = handSplit().test;
    EvaluationOptions options;
    options.table2Iterations = 400;
    // Draws of 2..4 of {p0..p3} for planner A with the oracle: p0 (0.2 s) is in a draw of n with
    // probability n / 4, otherwise p1 (0.3 s) is there or only {p2, p3} (1 s) are. The total must
    // lie strictly between all-easiest (80 s) and always the full draw's easiest.
    const std::vector<MethodScores> methods{oracleScores(d, test)};
    const EasiestProblemTable t = easiestProblemTable(d, test, methods, options);
    EXPECT_EQ(t.minProblems, 2U);
    EXPECT_EQ(t.maxProblems, 4U);
    EXPECT_GT(t.totals[0][0], 80.0 + 1.0);
    EXPECT_LT(t.totals[0][0], 400 * 0.3);
    EXPECT_EQ(easiestProblemTable(d, test, methods, options).totals, t.totals) << "seeded";
}

TEST(EasiestProblemTable, NoiseCeilingIsOneWhenBothHalvesAgreeAndAboveOneWhenNot)
{
    RuntimeDataset d = handDataset();
    const std::vector<std::size_t> test = handSplit().test;
    const std::vector<MethodScores> methods{oracleScores(d, test)};
    EXPECT_TRUE(easiestProblemTable(d, test, methods, EvaluationOptions{}).noiseCeilingRatio.empty());
    for (LabelledProblem &lp : d.problems)
        lp.firstHalfSeconds = lp.secondHalfSeconds = lp.meanSeconds;
    const EasiestProblemTable agree = easiestProblemTable(d, test, methods, EvaluationOptions{});
    ASSERT_EQ(agree.noiseCeilingRatio.size(), 2u);
    for (double r : agree.noiseCeilingRatio)
        EXPECT_DOUBLE_EQ(r, 1.0);
    // For A the first half ranks p1 (0.3 s) easiest of all, but on the second half p1 is the
    // slowest solvable one: whenever p1 is drawn the ceiling pays for it.
    d.problems[1].firstHalfSeconds = {0.01, 0.6};
    d.problems[1].secondHalfSeconds = {0.9, 0.6};
    const EasiestProblemTable noisy = easiestProblemTable(d, test, methods, EvaluationOptions{});
    EXPECT_GT(noisy.noiseCeilingRatio[0], 1.05);
    EXPECT_DOUBLE_EQ(noisy.noiseCeilingRatio[1], 1.0);
    EXPECT_EQ(noisy.totals, agree.totals) << "the methods' own totals use the full means";
}

TEST(ScoreWithPredictor, MapsPlannerOrderAndMeasuresOverhead)
{
    const RuntimeDataset d = handDataset();
    const ReversedPredictor reversed({"B", "A"});
    const MethodScores m = scoreWithPredictor(reversed, "reversed.json", d, {0, 1}, 3);
    ASSERT_EQ(m.scores.size(), 2U);
    EXPECT_EQ(m.scores[0], (std::vector<double>{1.0, 2.0}));
    EXPECT_TRUE(m.ranksProblems);
    ASSERT_EQ(m.overheadSeconds.size(), 2U);
    EXPECT_GE(m.overheadSeconds[0], 0.0);
    const ReversedPredictor other({"A", "C"});
    try
    {
        scoreWithPredictor(other, "other.json", d, {0}, 1);
        FAIL() << "a planner mismatch must throw";
    }
    catch (const Error &e)
    {
        EXPECT_NE(std::string(e.what()).find("other.json"), std::string::npos) << e.what();
    }
}

TEST(EvaluationJson, HasTablesWithHandValues)
{
    const RuntimeDataset d = handDataset();
    EvaluationOptions options;
    options.table2Iterations = 100;
    options.table2MinProblems = 4;
    options.table2MaxProblems = 4;
    options.table3Planner = "B";
    EvaluationSetup setup;
    setup.command = "ompl_portfolio evaluate ...";
    const EvaluationReport report =
        evaluatePortfolio(d, handSplit(), {oracleScores(d, handSplit().test), handMethod()}, setup, options);
    const auto j = nlohmann::json::parse(evaluationJson(report));
    EXPECT_NEAR(j["table1"]["M"]["total_s"].get<double>(), 1.2, 1e-12);
    EXPECT_NEAR(j["table1"]["M"]["total_with_overhead_s"].get<double>(), 1.35, 1e-12);
    EXPECT_NEAR(j["table1"]["M"]["gap_closed"].get<double>(), 0.3 / 0.7, 1e-12);
    EXPECT_NEAR(j["table1"]["M"]["par10"].get<double>(), 0.4, 1e-12);
    EXPECT_NEAR(j["table1"]["M"]["accuracy"].get<double>(), 1.0 / 3.0, 1e-12);
    EXPECT_NEAR(j["table2"]["A"]["Oracle"]["total_s"].get<double>(), 20.0, 1e-9);
    EXPECT_NEAR(j["table2"]["A"]["M"]["ratio_to_oracle"].get<double>(), 1.0, 1e-9);
    EXPECT_EQ(j["unsolved"]["count"].get<int>(), 1);
    EXPECT_NEAR(j["sbs_oracle_ratio"].get<double>(), 1.5 / 0.8, 1e-12);
    const std::string md = evaluationMarkdown(report);
    EXPECT_NE(md.find("ompl_portfolio evaluate ..."), std::string::npos);
    EXPECT_NE(md.find("| M |"), std::string::npos);
    const MethodScores twin = handMethod();
    EXPECT_THROW(evaluatePortfolio(d, handSplit(), {twin, twin}, setup, options), Error);
}

namespace
{
    /// Planners A and B; the cell of a pose is (x segment, theta quadrant), theta 0 -> quadrant 0,
    /// theta 2 -> quadrant 1. Two disjoint triples from (segment 0, q0) to (segment 3, q0):
    ///   path 1: p0 (0->1), p1 (1->2), p2 (2->3), all in q0; B's true times 0.2 each (0.6 s)
    ///   path 2: p3, p4, p5 through q1;                       B's true times 0.5 each (1.5 s)
    /// p6 starts at x = 0.95, in no cell. A's times are 1.0 everywhere (not used).
    RuntimeDataset tampDataset()
    {
        RuntimeDataset d;
        d.planners = {"A", "B"};
        d.timeoutSeconds = 1.0;
        struct Row
        {
            double startX, startTheta, goalX, goalTheta, bSeconds;
        };
        const std::vector<Row> rows{{0.05, 0.0, 0.15, 0.0, 0.2}, {0.15, 0.0, 0.25, 0.0, 0.2},
                                    {0.25, 0.0, 0.35, 0.0, 0.2}, {0.05, 0.0, 0.15, 2.0, 0.5},
                                    {0.15, 2.0, 0.25, 2.0, 0.5}, {0.25, 2.0, 0.35, 0.0, 0.5},
                                    {0.95, 0.0, 0.35, 0.0, 0.1}};
        for (std::size_t i = 0; i < rows.size(); ++i)
        {
            LabelledProblem lp;
            Nav2dProblem problem = test::openProblem("p" + std::to_string(i));
            problem.start = PlanarPose{rows[i].startX, 0.0, rows[i].startTheta};
            problem.goal = PlanarPose{rows[i].goalX, 0.9, rows[i].goalTheta};
            lp.problem = makeNav2dFamilyProblem(problem);
            lp.meanSeconds = {1.0, rows[i].bSeconds};
            lp.solvedRuns = {10, 10};
            lp.runs = {10, 10};
            d.problems.push_back(lp);
        }
        return d;
    }

    const std::vector<std::size_t> kTampTest{0, 1, 2, 3, 4, 5, 6};

    /// A regressor whose predicted times for B are path 1: 0.1, 0.1, 1.0 (sum 1.2) and path 2:
    /// 0.3 each (sum 0.9). Summed as times it picks path 2 (true 1.5 s); summing its log scores
    /// instead would pick path 1 (log 0.01 < log 0.027).
    MethodScores tampRegressor()
    {
        std::vector<std::vector<double>> scores;
        for (double t : {0.1, 0.1, 1.0, 0.3, 0.3, 0.3, 0.01})
            scores.push_back({0.0, std::log(t)});
        MethodScores m = method("regressor", scores, 0.0, true);
        m.task = "regress";
        return m;
    }
} // namespace

TEST(TampTable, HandTriplesWithPredictedTimesSummedAsTimes)
{
    const RuntimeDataset d = tampDataset();
    EvaluationOptions options;
    options.table3Planner = "B";
    MethodScores counts = method("obstacles", std::vector<std::vector<double>>(7, {3.0, 3.0}), 0.0, true);
    counts.scores[3] = counts.scores[4] = counts.scores[5] = {1.0, 1.0}; // prefers path 2: 3 obstacles to 9
    MethodScores classifier =
        method("classifier", std::vector<std::vector<double>>(7, {0.0, 1.0}), 0.0, false);
    classifier.table2Note = "a classifier";
    const std::vector<MethodScores> methods{oracleScores(d, kTampTest), tampRegressor(), counts, classifier};
    const TampTable t = tampTable(d, kTampTest, methods, options);
    EXPECT_EQ(t.planner, "B");
    EXPECT_EQ(t.heldOutProblems, 7U);
    EXPECT_EQ(t.problemsWithoutCell, std::vector<std::string>{"p6"});
    ASSERT_EQ(t.skipped.size(), 1U);
    EXPECT_EQ(t.skipped[0], "classifier: a classifier");
    const SequenceTable &triples = t.triples;
    EXPECT_EQ(triples.possibleConditions, kPoseCells * kPoseCells);
    EXPECT_EQ(triples.feasibleConditions, 1U);
    ASSERT_EQ(triples.conditions.size(), 1U);
    EXPECT_EQ(triples.conditions[0], (InitialCondition{0, 3 * kThetaQuadrants}));
    EXPECT_EQ(triples.candidates, std::vector<std::uint64_t>{2});
    ASSERT_EQ(triples.methods, (std::vector<std::string>{"Oracle", "regressor", "obstacles"}));
    EXPECT_NEAR(triples.totalSeconds[0], 0.6, 1e-12);
    EXPECT_NEAR(triples.totalSeconds[1], 1.5, 1e-12);
    EXPECT_NEAR(triples.totalSeconds[2], 1.5, 1e-12);
    ASSERT_EQ(t.shortestPaths.size(), 2U);
    EXPECT_EQ(t.shortestPaths[0].length, 3U);
    EXPECT_EQ(t.shortestPaths[0].totalSeconds, triples.totalSeconds);
    EXPECT_EQ(t.shortestPathMatchesTriples, true);
    EXPECT_EQ(t.shortestPaths[1].length, 5U);
    EXPECT_EQ(t.shortestPaths[1].feasibleConditions, 0U) << "no 5 consecutive moves exist";
    EXPECT_TRUE(t.shortestPaths[1].conditions.empty());
}

TEST(TampTable, UnknownPlannerAndIncompleteMethodsAreErrors)
{
    const RuntimeDataset d = tampDataset();
    EvaluationOptions options; // RRTConnect: not in this dataset
    try
    {
        tampTable(d, kTampTest, {oracleScores(d, kTampTest)}, options);
        FAIL() << "an unknown planner must throw";
    }
    catch (const Error &e)
    {
        EXPECT_NE(std::string(e.what()).find("'RRTConnect'"), std::string::npos) << e.what();
    }
    options.table3Planner = "B";
    EXPECT_THROW(tampTable(d, kTampTest, {method("short", {{0.0, 1.0}}, 0.0, true)}, options), Error);
    RuntimeDataset bad = d;
    Nav2dProblem broken = *asNav2d(*bad.problems[2].problem);
    broken.goal.theta = std::numeric_limits<double>::quiet_NaN();
    bad.problems[2].problem = makeNav2dFamilyProblem(broken);
    try
    {
        tampTable(bad, kTampTest, {oracleScores(bad, kTampTest)}, options);
        FAIL() << "a non-finite angle must throw";
    }
    catch (const Error &e)
    {
        EXPECT_NE(std::string(e.what()).find("'p2'"), std::string::npos) << e.what();
    }
}

TEST(TampTable, JsonAndMarkdown)
{
    const RuntimeDataset d = tampDataset();
    EvaluationOptions options;
    options.table3Planner = "B";
    options.table2Iterations = 10;
    DatasetSplit split;
    split.train = {0, 1};
    split.test = kTampTest;
    const EvaluationReport report = evaluatePortfolio(d, split, {oracleScores(d, kTampTest), tampRegressor()},
                                                      EvaluationSetup{}, options);
    const auto j = nlohmann::json::parse(evaluationJson(report));
    EXPECT_NEAR(j["table3"]["Oracle"]["total_s"].get<double>(), 0.6, 1e-12);
    EXPECT_NEAR(j["table3"]["regressor"]["total_s"].get<double>(), 1.5, 1e-12);
    EXPECT_NEAR(j["table3"]["regressor"]["ratio_to_oracle"].get<double>(), 2.5, 1e-12);
    EXPECT_EQ(j["table3_setup"]["planner"], "B");
    EXPECT_EQ(j["table3_setup"]["feasible_conditions"].get<int>(), 1);
    EXPECT_EQ(j["table3_setup"]["problems_without_cell"]["count"].get<int>(), 1);
    EXPECT_EQ(j["table3_setup"]["candidates_per_condition"]["max"].get<double>(), 2.0);
    EXPECT_TRUE(j["sequences"]["3"]["matches_table3"].get<bool>());
    EXPECT_NEAR(j["sequences"]["3"]["methods"]["regressor"]["total_s"].get<double>(), 1.5, 1e-12);
    EXPECT_EQ(j["sequences"]["5"]["conditions"].get<int>(), 0);
    EXPECT_TRUE(j["sequences"]["5"]["methods"]["regressor"]["ratio_to_oracle"].is_null());
    const std::string md = evaluationMarkdown(report);
    EXPECT_NE(md.find("## Table III"), std::string::npos);
    EXPECT_NE(md.find("| regressor | 1.500 (2.50) |"), std::string::npos) << md;
    EXPECT_NE(md.find("p6"), std::string::npos) << "the problem in no cell is named";
}

TEST(TampTable, ProblemsOfFamiliesWithoutCellsAreCountedAndAnAllArmSplitSaysNotApplicable)
{
    RuntimeDataset d = tampDataset();
    LabelledProblem other;
    other.problem = std::make_shared<test::OtherFamilyProblem>("arm-like");
    other.meanSeconds = {1.0, 1.0};
    other.solvedRuns = {10, 10};
    other.runs = {10, 10};
    d.problems.push_back(other);
    EvaluationOptions options;
    options.table3Planner = "B";
    options.table2Iterations = 10;
    std::vector<std::size_t> test = kTampTest;
    test.push_back(7);
    const TampTable mixed = tampTable(d, test, {oracleScores(d, test)}, options);
    EXPECT_EQ(mixed.problemsWithoutCell, std::vector<std::string>{"p6"})
        << "a cell-less family is not 'no cell'";
    EXPECT_EQ(mixed.otherFamilies, (std::map<std::string, std::size_t>{{"other-family", 1}}));
    EXPECT_NEAR(mixed.triples.totalSeconds[0], 0.6, 1e-12) << "the nav2d problems still make the table";

    DatasetSplit split;
    split.train = {0, 1};
    split.test = {7};
    const EvaluationReport report =
        evaluatePortfolio(d, split, {oracleScores(d, split.test)}, EvaluationSetup{}, options);
    const auto j = nlohmann::json::parse(evaluationJson(report));
    EXPECT_EQ(j["table3_setup"]["problems_of_other_families"]["other-family"].get<int>(), 1);
    EXPECT_EQ(j["table3_setup"]["feasible_conditions"].get<int>(), 0);
    const std::string md = evaluationMarkdown(report);
    EXPECT_NE(
        md.find("Not applicable: a sequence is a chain of moves between nav2d workspace cells, and none "
                "of the 1 held-out problems is a nav2d problem (other-family 1)."),
        std::string::npos)
        << md;
    EXPECT_EQ(md.find("| length 3, triple enumeration"), std::string::npos) << "no empty tables";
}
