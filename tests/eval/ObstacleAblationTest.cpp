// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_portfolio/eval/ObstacleAblation.h"
#include "ompl_portfolio/core/Error.h"
#include "ompl_portfolio/problems/Nav2dProblem.h"

#include "support/XmlCheck.h"

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

using namespace ompl_portfolio;
using test::occurrences;
using test::xmlProblem;

namespace
{
    /// A toy predictor that believes what one would expect: an obstacle on the straight line
    /// from start to goal slows planning down, "Fast" (ln 0.01 s, +2 per crossing obstacle) far
    /// more than "Steady" (ln 0.03 s, +0.2 per crossing obstacle); every obstacle adds 0.01.
    /// Throws if the start or goal node is missing, so the ablation must keep them.
    class LineOfSightPredictor : public RuntimePredictor
    {
    public:
        explicit LineOfSightPredictor(bool predictsTime = true) : predictsTime_(predictsTime) {}
        const std::vector<std::string> &planners() const override { return planners_; }
        bool predictsTime() const override { return predictsTime_; }
        std::vector<double> predict(const Scene &scene) const override
        {
            if (scene.count(ObjectKind::StartPose) != 1 || scene.count(ObjectKind::GoalPose) != 1)
                throw Error("toy predictor: start or goal node missing");
            Eigen::Vector3d start = Eigen::Vector3d::Zero(), goal = Eigen::Vector3d::Zero();
            for (const WorkspaceObject &o : scene.objects)
                if (o.kind == ObjectKind::StartPose)
                    start = o.pose.position;
                else if (o.kind == ObjectKind::GoalPose)
                    goal = o.pose.position;
            double crossings = 0.0, obstacles = 0.0;
            for (const WorkspaceObject &o : scene.objects)
            {
                if (o.kind != ObjectKind::Obstacle)
                    continue;
                obstacles += 1.0;
                for (int i = 0; i <= 1000; ++i) // axis-aligned boxes: sample the segment
                {
                    const Eigen::Vector3d p = start + (goal - start) * (i / 1000.0);
                    if (std::fabs(p.x() - o.pose.position.x()) <= 0.5 * o.extents.x() &&
                        std::fabs(p.y() - o.pose.position.y()) <= 0.5 * o.extents.y())
                    {
                        crossings += 1.0;
                        break;
                    }
                }
            }
            return {std::log(0.01) + 2.0 * crossings + 0.01 * obstacles,
                    std::log(0.03) + 0.2 * crossings + 0.01 * obstacles};
        }

    private:
        std::vector<std::string> planners_{"Fast", "Steady"};
        bool predictsTime_;
    };

    class NanPredictor : public RuntimePredictor
    {
    public:
        const std::vector<std::string> &planners() const override { return planners_; }
        bool predictsTime() const override { return true; }
        std::vector<double> predict(const Scene &) const override
        {
            return {std::numeric_limits<double>::quiet_NaN()};
        }

    private:
        std::vector<std::string> planners_{"A"};
    };

    /// Obstacle 0 sits in a corner away from the start-goal line; obstacle 1 is the only barrier
    /// between start (0.2, 0) and goal (0.7, 0.9).
    Nav2dProblem barrierProblem()
    {
        Nav2dProblem p;
        p.id = "barrier";
        p.start = {0.2, 0.0, 0.0};
        p.goal = {0.7, 0.9, 0.0};
        p.obstacles.push_back(PlanarBox{PlanarPose{0.85, 0.1, 0.0}, 0.05, 0.1});
        p.obstacles.push_back(PlanarBox{PlanarPose{0.45, 0.45, 0.0}, 0.04, 0.9});
        return p;
    }
} // namespace

TEST(WithoutObstacle, KeepsStartGoalAndOtherObstaclesInOrder)
{
    const Scene scene = barrierProblem().scene();
    const Scene reduced = withoutObstacle(scene, 0);
    ASSERT_EQ(reduced.objects.size(), 3U);
    EXPECT_EQ(reduced.objects[0].kind, ObjectKind::StartPose);
    EXPECT_EQ(reduced.objects[1].name, "obstacle1");
    EXPECT_EQ(reduced.objects[2].kind, ObjectKind::GoalPose);
    EXPECT_EQ(withoutObstacle(scene, 1).objects[1].name, "obstacle0");
    EXPECT_THROW(withoutObstacle(scene, 2), Error);
}

TEST(ObstacleAblation, RemovingTheOnlyBarrierMakesPlanningPredictedFaster)
{
    const LineOfSightPredictor predictor;
    const ObstacleAblation a = ablateObstacles(predictor, barrierProblem().scene());
    ASSERT_EQ(a.effects.size(), 2U);
    EXPECT_EQ(a.planners[a.chosen], "Steady")
        << "with the barrier, Steady (0.03 e^0.22 s) beats Fast (0.01 e^2.02 s)";
    const ObstacleEffect &barrier = a.effects[0];
    EXPECT_EQ(barrier.obstacle, 1U) << "the barrier has the largest effect, so it comes first";
    EXPECT_NEAR(barrier.scoreChange[0], -2.01, 1e-12);
    EXPECT_NEAR(barrier.scoreChange[1], -0.21, 1e-12);
    EXPECT_EQ(a.planners[barrier.choice], "Fast") << "without the barrier Fast is predicted fastest";
    EXPECT_NEAR(barrier.object.pose.position.x(), 0.45, 1e-12);
    const ObstacleEffect &corner = a.effects[1];
    EXPECT_EQ(corner.obstacle, 0U);
    EXPECT_NEAR(corner.scoreChange[1], -0.01, 1e-12);
    EXPECT_EQ(corner.choice, a.chosen);
}

TEST(ObstacleAblation, TableJsonAndPicture)
{
    const LineOfSightPredictor predictor;
    const Scene scene = barrierProblem().scene();
    const ObstacleAblation a = ablateObstacles(predictor, scene);
    const AblationSubject subject{"barrier", "toy.json", "out/explain-barrier.svg"};

    const std::string table = obstacleAblationTable(a, subject);
    EXPECT_NE(table.find("Steady 0.03738 s (chosen)"), std::string::npos) << table;
    EXPECT_NE(table.find("   0.811   -0.210 |    0.134   -2.010 | Fast (changed)"), std::string::npos)
        << table;
    EXPECT_LT(table.find("Fast (changed)"), table.find("| Steady\n")) << "the barrier's row comes first";

    const auto j = nlohmann::json::parse(obstacleAblationJson(a, subject));
    EXPECT_EQ(j["format"], "ompl_portfolio.explain/1");
    EXPECT_EQ(j["problem"], "barrier");
    EXPECT_EQ(j["svg"], "out/explain-barrier.svg");
    EXPECT_EQ(j["chosen"], "Steady");
    EXPECT_NEAR(j["predicted_s"]["Fast"].get<double>(), 0.01 * std::exp(2.02), 1e-12);
    ASSERT_EQ(j["obstacles"].size(), 2U);
    EXPECT_EQ(j["obstacles"][0]["obstacle"], 1);
    EXPECT_EQ(j["obstacles"][0]["pick_without"], "Fast");
    EXPECT_NEAR(j["obstacles"][0]["planners"]["Steady"]["ratio"].get<double>(), std::exp(-0.21), 1e-12);
    EXPECT_NEAR(j["obstacles"][0]["planners"]["Fast"]["log_change"].get<double>(), -2.01, 1e-12);
    EXPECT_NEAR(j["obstacles"][0]["planners"]["Fast"]["predicted_s"].get<double>(), 0.01 * std::exp(0.01),
                1e-12);

    const std::string svg = obstacleAblationSvg(scene, a, subject);
    EXPECT_EQ(xmlProblem(svg), "") << svg;
    EXPECT_EQ(occurrences(svg, "<polygon"), 4U) << "start, two obstacles, goal";
    // The barrier has the largest effect, so it gets the end of the scale: blue, faster.
    EXPECT_EQ(occurrences(svg, "<polygon points=") - occurrences(svg, "fill=\"#2166ac\" stroke"), 3U);
    for (const char *text : {">0</text>", ">1</text>", ">start</text>", ">goal</text>", ">0.811x</text>",
                             ">1x</text>", ">1.23x</text>"})
        EXPECT_EQ(occurrences(svg, text), 1U) << text;
}

TEST(ObstacleAblation, ClassifierScoresReadAsProbabilities)
{
    const LineOfSightPredictor classifier(false);
    const ObstacleAblation a = ablateObstacles(classifier, barrierProblem().scene());
    const auto j = nlohmann::json::parse(obstacleAblationJson(a, AblationSubject{"barrier", "toy.json", ""}));
    EXPECT_FALSE(j.contains("predicted_s"));
    EXPECT_FALSE(j.contains("svg"));
    EXPECT_NEAR(j["probability"]["Steady"].get<double>(), std::exp(-(std::log(0.03) + 0.22)), 1e-12);
    EXPECT_NE(obstacleAblationTable(a, AblationSubject{"barrier", "toy.json", ""}).find("P="),
              std::string::npos);
}

TEST(ObstacleAblation, RejectsSceneWithoutObstaclesAndNonFinitePredictions)
{
    Nav2dProblem empty = barrierProblem();
    empty.obstacles.clear();
    try
    {
        ablateObstacles(LineOfSightPredictor(), empty.scene());
        FAIL() << "no obstacles";
    }
    catch (const Error &e)
    {
        EXPECT_NE(std::string(e.what()).find("no obstacles"), std::string::npos) << e.what();
    }
    EXPECT_THROW(ablateObstacles(NanPredictor(), barrierProblem().scene()), Error);
}
