// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_portfolio/eval/EvaluationPlots.h"
#include "ompl_portfolio/core/Error.h"

#include "support/Problems.h"
#include "support/XmlCheck.h"

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

using namespace ompl_portfolio;
using test::occurrences;
using test::xmlProblem;

namespace
{
    /// Planners A and B, timeout 1 s. Test problems 0-3, training problems 4-5 (SBS = A).
    ///   p0: A 0.2, B 0.1 (best B)    p1: A 0.3, B 0.6 (best A)    p2: A 1.0 (never solved), B 0.4
    ///   p3: neither ever solves it (not solvable: left out of Table I and its plots)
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
            lp.problem = makeNav2dFamilyProblem(test::easyProblem("p" + std::to_string(i)));
            lp.meanSeconds = times[i];
            lp.solvedRuns = solved[i];
            lp.runs = {10, 10};
            d.problems.push_back(lp);
        }
        return d;
    }

    MethodScores model(const std::string &name, const std::string &task,
                       std::vector<std::vector<double>> scores)
    {
        MethodScores m;
        m.name = name;
        m.kind = "gnn";
        m.task = task;
        m.source = name + ".json";
        m.ranksProblems = task == "regress";
        m.overheadSeconds.assign(scores.size(), 1e-4);
        m.scores = std::move(scores);
        return m;
    }

    /// The regressor picks B everywhere: right on p0 (saves 0.1 s against the SBS) and p2 (saves
    /// 0.6 s), wrong on p1 (regret 0.3 s). The classifier, listed first, always picks A.
    /// `families` empty: the nav2d problems as they are; else problem i's line names scene family
    /// families[i] (as arm problem lines do).
    EvaluationReport handReport(const std::vector<std::string> &families = {})
    {
        RuntimeDataset d = handDataset();
        for (std::size_t i = 0; i < families.size(); ++i)
            d.problems[i].problem = std::make_shared<test::InSceneFamily>(d.problems[i].problem, families[i]);
        DatasetSplit split;
        split.train = {4, 5};
        split.test = {0, 1, 2, 3};
        std::vector<MethodScores> methods;
        methods.push_back(model("classifier", "classify", std::vector<std::vector<double>>(4, {0.1, 2.0})));
        methods.push_back(oracleScores(d, split.test));
        methods.push_back(model("gnn", "regress",
                                {{std::log(0.3), std::log(0.2)},
                                 {std::log(0.5), std::log(0.4)},
                                 {std::log(0.9), std::log(0.5)},
                                 {std::log(0.9), std::log(0.8)}}));
        EvaluationSetup setup;
        setup.testProblems = split.test.size();
        EvaluationOptions options;
        options.table3Planner = "A"; // Table III sums one planner's times; this dataset has A and B
        options.bootstrapResamples = 20;
        options.table2Iterations = 10;
        return evaluatePortfolio(d, split, std::move(methods), setup, options);
    }

    const EvaluationPlot &plotNamed(const std::vector<EvaluationPlot> &plots, const std::string &file)
    {
        for (const EvaluationPlot &p : plots)
            if (p.file == file)
                return p;
        throw Error("no plot " + file);
    }
} // namespace

TEST(EvaluationReportForPlots, KeepsPicksSolvableProblemsAndHeldOutLabels)
{
    const EvaluationReport r = handReport();
    EXPECT_EQ(r.table1.solvable, (std::vector<std::size_t>{0, 1, 2}));
    ASSERT_EQ(r.heldOut.size(), 4U);
    EXPECT_EQ(r.heldOut[3].problem->id(), "p3");
    EXPECT_EQ(r.table1.rows[2].picks, (std::vector<std::size_t>{1, 1, 1}));
    EXPECT_EQ(r.table1.rows[1].picks, (std::vector<std::size_t>{1, 0, 1})) << "the oracle picks the fastest";
}

TEST(IllustrativeProblems, RightWithLargestSavingThenWrongWithLargestRegret)
{
    const EvaluationReport r = handReport();
    ASSERT_EQ(illustratedMethod(r), std::optional<std::size_t>(2)) << "the GNN regressor, not the classifier";
    const std::vector<IllustrativeProblem> chosen = illustrativeProblems(r, 2);
    ASSERT_EQ(chosen.size(), 3U) << "two right, only one wrong";
    EXPECT_EQ(chosen[0].solvable, 2U); // p2: saves 0.6 s
    EXPECT_TRUE(chosen[0].right);
    EXPECT_EQ(chosen[1].solvable, 0U); // p0: saves 0.1 s
    EXPECT_TRUE(chosen[1].right);
    EXPECT_EQ(chosen[2].solvable, 1U); // p1: regret 0.3 s
    EXPECT_FALSE(chosen[2].right);
    const std::vector<IllustrativeProblem> one = illustrativeProblems(r, 2, 1);
    ASSERT_EQ(one.size(), 2U);
    EXPECT_EQ(one[0].solvable, 2U);
    EXPECT_EQ(one[1].solvable, 1U);
    EXPECT_THROW(illustrativeProblems(r, 9), Error);
}

TEST(EvaluationPlots, OneScatterPerRegressorAndTheSummaryPlots)
{
    const EvaluationReport r = handReport();
    const std::vector<EvaluationPlot> plots = evaluationPlots(r);
    std::vector<std::string> files;
    for (const EvaluationPlot &p : plots)
    {
        files.push_back(p.file);
        EXPECT_EQ(xmlProblem(p.svg), "") << p.file;
        EXPECT_FALSE(p.caption.empty()) << p.file;
    }
    EXPECT_EQ(files, (std::vector<std::string>{"predicted_vs_true_gnn.svg", "cumulative_runtime.svg",
                                               "winners.svg", "problems.svg"}));

    const std::string &scatter = plotNamed(plots, "predicted_vs_true_gnn.svg").svg;
    EXPECT_EQ(occurrences(scatter, "<circle"), 4U * 2U + 2U) << "every held-out problem and planner, legend";
    EXPECT_EQ(occurrences(scatter, "stroke-dasharray=\"5 4\""), 1U) << "the diagonal";

    const std::string &cumulative = plotNamed(plots, "cumulative_runtime.svg").svg;
    EXPECT_EQ(occurrences(cumulative, "<polyline"), 3U) << "one curve per Table I method";

    const std::string &winners = plotNamed(plots, "winners.svg").svg;
    EXPECT_NE(winners.find(">fastest (labels)</text>"), std::string::npos);
    EXPECT_NE(winners.find(">gnn picks</text>"), std::string::npos);
    EXPECT_EQ(winners.find("Oracle picks"), std::string::npos) << "the same bars as 'fastest'";

    const std::string &problems = plotNamed(plots, "problems.svg").svg;
    EXPECT_NE(problems.find(">p2: right (picks B)</text>"), std::string::npos);
    EXPECT_NE(problems.find(">p1: wrong (picks B)</text>"), std::string::npos);
    EXPECT_NE(problems.find(">true mean time (s): A 0.3*, B 0.6</text>"), std::string::npos);
    EXPECT_NE(problems.find(">classifier: A 0.3 s *</text>"), std::string::npos);

    const std::vector<EvaluationPlot> again = evaluationPlots(handReport());
    for (std::size_t i = 0; i < plots.size(); ++i)
        EXPECT_EQ(again[i].svg, plots[i].svg) << "deterministic: " << plots[i].file;
}

TEST(EvaluationPlots, MarkdownLinksEveryPlot)
{
    const EvaluationReport r = handReport();
    const std::string md = evaluationMarkdown(r);
    for (const EvaluationPlot &p : evaluationPlots(r))
        EXPECT_NE(md.find("![" + p.file + "](" + p.file + ")"), std::string::npos) << p.file;
}

TEST(EvaluationPlots, RejectsInconsistentReports)
{
    EvaluationReport r = handReport();
    r.table1.rows[0].picks.pop_back();
    EXPECT_THROW(evaluationPlots(r), Error);
    EXPECT_EQ(fileNamePart("GNN #2 (a/b).json"), "GNN__2__a_b_.json");
}

TEST(EvaluationBySceneFamily, TableIPerFamilyAndOneDrawingPerFamily)
{
    // Held-out p0, p1 in "shelf", p2 in "table" (p3 unsolvable); the SBS is A for both families.
    const EvaluationReport r = handReport({"shelf", "shelf", "table", "table", "shelf", "table"});
    const std::vector<FamilySelection> families = selectionByFamily(r);
    ASSERT_EQ(families.size(), 2U);
    EXPECT_EQ(families[0].family, "shelf");
    EXPECT_EQ(families[0].problems, 2U);
    EXPECT_NEAR(families[0].sbsSeconds, 0.5, 1e-12);
    EXPECT_NEAR(families[0].oracleSeconds, 0.4, 1e-12);
    EXPECT_NEAR(families[0].totalSeconds[2], 0.7, 1e-12) << "the GNN picks B on both";
    EXPECT_NEAR(families[0].gapClosed[2], -2.0, 1e-9);
    EXPECT_EQ(families[1].family, "table");
    EXPECT_NEAR(families[1].gapClosed[2], 1.0, 1e-9);
    EXPECT_NEAR(families[1].gapClosed[1], 1.0, 1e-9) << "the oracle";

    const std::string md = evaluationMarkdown(r);
    EXPECT_NE(md.find("## Table I by scene family"), std::string::npos) << md;
    EXPECT_NE(md.find("| method | shelf | table | all |"), std::string::npos) << md;
    EXPECT_NE(md.find("| gnn | -2.000 | 1.000 | "), std::string::npos) << md;
    const auto j = nlohmann::json::parse(evaluationJson(r));
    EXPECT_NEAR(j["table1_by_scene_family"]["shelf"]["methods"]["gnn"]["gap_closed"].get<double>(), -2.0,
                1e-9);
    EXPECT_EQ(j["table1_by_scene_family"]["table"]["problems"].get<int>(), 1);

    // Per family, the problem where the GNN's pick and the SBS differ most: p1 (0.6 against 0.3,
    // a wrong pick) and p2, the table's only one.
    const std::vector<IllustrativeProblem> chosen = familyProblems(r, 2);
    ASSERT_EQ(chosen.size(), 2U);
    EXPECT_EQ(chosen[0].solvable, 1U);
    EXPECT_FALSE(chosen[0].right);
    EXPECT_EQ(chosen[1].solvable, 2U);
    EXPECT_TRUE(chosen[1].right);
    const std::vector<EvaluationPlot> plots = evaluationPlots(r);
    const std::string &drawn = plotNamed(plots, "scene_families.svg").svg;
    EXPECT_EQ(xmlProblem(drawn), "");
    EXPECT_NE(drawn.find(">p1: wrong (picks B)</text>"), std::string::npos);
    EXPECT_NE(drawn.find(">p2: right (picks B)</text>"), std::string::npos);
    EXPECT_NE(md.find("![scene_families.svg](scene_families.svg)"), std::string::npos);

    // One family (or none, nav2d): no breakdown, no drawing.
    EXPECT_TRUE(selectionByFamily(handReport({"shelf", "shelf", "shelf", "shelf"})).empty());
    EXPECT_TRUE(familyProblems(handReport(), 2).empty());
    EXPECT_EQ(evaluationMarkdown(handReport()).find("by scene family"), std::string::npos);
}
