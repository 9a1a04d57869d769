// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_portfolio/eval/MirrorSymmetry.h"

#include "ompl_portfolio/core/Error.h"
#include "ompl_portfolio/eval/PortfolioEvaluation.h"
#include "ompl_portfolio/problems/Nav2dFamily.h"
#include "ompl_portfolio/problems/Nav2dMirror.h"

#include "support/Problems.h"

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <optional>

using namespace ompl_portfolio;

namespace
{
    const WorkspaceObject &objectOfKind(const Scene &scene, ObjectKind kind)
    {
        for (const WorkspaceObject &o : scene.objects)
            if (o.kind == kind)
                return o;
        throw Error("no such object");
    }

    /// Reads only what a mirror keeps exactly: the obstacle count and the obstacles' sizes.
    class InvariantPredictor final : public RuntimePredictor
    {
    public:
        const std::vector<std::string> &planners() const override { return planners_; }
        bool predictsTime() const override { return true; }
        std::vector<double> predict(const Scene &scene) const override
        {
            double obstacles = 0.0, widths = 0.0;
            for (const WorkspaceObject &o : scene.objects)
                if (o.kind == ObjectKind::Obstacle)
                {
                    obstacles += 1.0;
                    widths += o.extents.x();
                }
            return {obstacles, widths};
        }

    private:
        std::vector<std::string> planners_{"A", "B"};
    };

    /// Planner A's score is the start's x, B's the workspace centre's (0.45 for the default
    /// bounds): A is chosen left of the centre, B right of it, A on the centre (first on ties).
    /// With `b`, B's score is that constant instead.
    class StartXPredictor final : public RuntimePredictor
    {
    public:
        explicit StartXPredictor(std::optional<double> b = std::nullopt) : b_(b) {}
        const std::vector<std::string> &planners() const override { return planners_; }
        bool predictsTime() const override { return true; }
        std::vector<double> predict(const Scene &scene) const override
        {
            const WorkspaceObject &start = objectOfKind(scene, ObjectKind::StartPose);
            return {start.pose.position.x(),
                    b_.value_or(0.5 * (scene.bounds.min().x() + scene.bounds.max().x()))};
        }

    private:
        std::vector<std::string> planners_{"A", "B"};
        std::optional<double> b_;
    };

    /// Three nav2d problems whose start x is 0.2, 0.7 and 0.45 (the centre), with obstacles.
    RuntimeDataset startXDataset()
    {
        RuntimeDataset d;
        d.planners = {"A", "B"};
        d.timeoutSeconds = 1.0;
        for (double x : {0.2, 0.7, 0.45})
        {
            Nav2dProblem problem = test::easyProblem("start" + std::to_string(d.problems.size()));
            problem.start.x = x;
            problem.start.theta = 0.3;
            LabelledProblem lp;
            lp.problem = makeNav2dFamilyProblem(problem);
            lp.meanSeconds = {0.1, 0.2};
            lp.solvedRuns = {10, 10};
            lp.runs = {10, 10};
            d.problems.push_back(lp);
        }
        return d;
    }
} // namespace

TEST(MirrorSymmetry, AMirrorInvariantPredictorNeverDisagrees)
{
    const RuntimeDataset d = startXDataset();
    const std::optional<MirrorSymmetry> s = mirrorSymmetry(InvariantPredictor(), "invariant", d, {0, 1, 2});
    ASSERT_TRUE(s);
    EXPECT_EQ(s->problems, 3U);
    EXPECT_EQ(s->choiceChanged, 0U);
    EXPECT_EQ(s->choiceChangedFraction(), 0.0);
    EXPECT_EQ(s->meanSpread, (std::vector<double>{0.0, 0.0}));
    EXPECT_EQ(s->medianSpread, (std::vector<double>{0.0, 0.0}));
    EXPECT_EQ(s->meanLargestSpread, 0.0);
    EXPECT_EQ(s->medianLargestSpread, 0.0);
}

TEST(MirrorSymmetry, APredictorReadingXDisagreesByTheKnownAmount)
{
    const RuntimeDataset d = startXDataset();
    const std::optional<MirrorSymmetry> s = mirrorSymmetry(StartXPredictor(), "x.json", d, {0, 1, 2});
    ASSERT_TRUE(s);
    EXPECT_EQ(s->source, "x.json");
    // Left and right of the centre the x mirror flips the choice; on the centre nothing moves.
    EXPECT_EQ(s->choiceChanged, 2U);
    EXPECT_NEAR(s->choiceChangedFraction(), 2.0 / 3.0, 1e-15);
    // A's score is x in two images and 0.9 - x in the other two: spreads 0.5, 0.5 and 0.
    ASSERT_EQ(s->meanSpread.size(), 2U);
    EXPECT_NEAR(s->meanSpread[0], 1.0 / 3.0, 1e-12);
    EXPECT_NEAR(s->medianSpread[0], 0.5, 1e-12);
    EXPECT_EQ(s->meanSpread[1], 0.0);
    EXPECT_NEAR(s->meanLargestSpread, 1.0 / 3.0, 1e-12);
    EXPECT_NEAR(s->medianLargestSpread, 0.5, 1e-12);
    // Only the problems asked for.
    const std::optional<MirrorSymmetry> centre = mirrorSymmetry(StartXPredictor(), "x.json", d, {2});
    ASSERT_TRUE(centre);
    EXPECT_EQ(centre->choiceChanged, 0U);
    EXPECT_NEAR(centre->meanSpread[0], 0.0, 1e-12);
}

TEST(MirrorSymmetry, IsAbsentForOtherFamiliesAndNoProblems)
{
    RuntimeDataset d = startXDataset();
    EXPECT_FALSE(mirrorSymmetry(StartXPredictor(), "x.json", d, {}));
    LabelledProblem other = d.problems.front();
    other.problem = std::make_shared<test::OtherFamilyProblem>("other");
    d.problems.push_back(other);
    EXPECT_FALSE(mirrorSymmetry(StartXPredictor(), "x.json", d, {0, 3}));
    EXPECT_TRUE(mirrorSymmetry(StartXPredictor(), "x.json", d, {0, 1}));
}

TEST(MirrorSymmetry, APlannerMismatchNamesTheModel)
{
    RuntimeDataset d = startXDataset();
    d.planners = {"A", "C"};
    try
    {
        mirrorSymmetry(StartXPredictor(), "x.json", d, {0});
        FAIL() << "a planner mismatch must throw";
    }
    catch (const Error &e)
    {
        EXPECT_NE(std::string(e.what()).find("x.json"), std::string::npos) << e.what();
    }
}

TEST(MirrorSymmetry, ReportSectionsAppearOnlyWithRows)
{
    const RuntimeDataset d = startXDataset();
    DatasetSplit split;
    split.train = {0};
    split.test = {1, 2};
    EvaluationOptions options;
    options.table2Iterations = 10;
    options.table3Planner = "A";
    options.bootstrapResamples = 10;
    EvaluationSetup setup;
    setup.planners = d.planners;
    MethodScores x = scoreWithPredictor(StartXPredictor(), "x.json", d, split.test, 1);
    x.name = "x";
    x.kind = "test";
    EvaluationReport report = evaluatePortfolio(d, split, {oracleScores(d, split.test), x}, setup, options);
    EXPECT_FALSE(nlohmann::json::parse(evaluationJson(report)).contains("symmetry"));
    EXPECT_EQ(evaluationMarkdown(report).find("Mirror symmetry"), std::string::npos);

    std::optional<MirrorSymmetry> s = mirrorSymmetry(StartXPredictor(), "x.json", d, split.test);
    ASSERT_TRUE(s);
    s->method = "x";
    report.symmetry.push_back(*s);
    const auto j = nlohmann::json::parse(evaluationJson(report));
    ASSERT_TRUE(j.contains("symmetry"));
    EXPECT_EQ(j["symmetry"]["x"]["problems"].get<int>(), 2);
    EXPECT_EQ(j["symmetry"]["x"]["choice_changed"].get<int>(), 1);
    EXPECT_NEAR(j["symmetry"]["x"]["choice_changed_fraction"].get<double>(), 0.5, 1e-15);
    EXPECT_NEAR(j["symmetry"]["x"]["spread"]["A"]["mean"].get<double>(), 0.25, 1e-12);
    EXPECT_NEAR(j["symmetry"]["x"]["spread"]["B"]["median"].get<double>(), 0.0, 1e-12);
    EXPECT_TRUE(j.contains("symmetry_setup"));
    const std::string md = evaluationMarkdown(report);
    EXPECT_NE(md.find("## Mirror symmetry"), std::string::npos);
    EXPECT_NE(md.find("| x | 2 | 0.500 (1) |"), std::string::npos) << md;
}

TEST(MirrorAveragedPredictor, IsMirrorInvariantByConstruction)
{
    const RuntimeDataset d = startXDataset();
    // B's 0.4 beats the mean of A's x and 0.9 - x (0.45) everywhere, though A wins left of 0.4.
    const StartXPredictor x(0.4);
    const MirrorAveragedPredictor averaged(x);
    EXPECT_EQ(averaged.planners(), x.planners());
    EXPECT_TRUE(averaged.predictsTime());
    // The mean of x and 0.9 - x over the four images is the centre.
    const std::vector<double> scores = averaged.predict(d.problems[0].problem->scene());
    ASSERT_EQ(scores.size(), 2U);
    EXPECT_NEAR(scores[0], 0.45, 1e-12);
    EXPECT_NEAR(scores[1], 0.4, 1e-12);
    ASSERT_EQ(mirrorSymmetry(x, "x.json", d, {0, 1, 2})->choiceChanged, 2U);
    const std::optional<MirrorSymmetry> s = mirrorSymmetry(averaged, "x.json", d, {0, 1, 2});
    ASSERT_TRUE(s);
    EXPECT_EQ(s->choiceChanged, 0U);
    EXPECT_NEAR(s->meanLargestSpread, 0.0, 1e-12);
    // Not planar: an error, not a guess.
    Scene spatial = d.problems[0].problem->scene();
    spatial.dimension = 3;
    EXPECT_THROW(averaged.predict(spatial), Error);
}
