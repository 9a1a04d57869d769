// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_portfolio/problems/ArmFamily.h"

#include "ompl_portfolio/core/Error.h"
#include "ompl_portfolio/label/ProblemProbe.h"
#include "ompl_portfolio/planning/PlannerRegistry.h"
#include "ompl_portfolio/problems/ArmGenerator.h"
#include "ompl_portfolio/problems/ArmPicture.h"
#include "ompl_portfolio/problems/ProblemFamily.h"
#include "support/ErrorOf.h"

#include <nlohmann/json.hpp>
#include <ompl/base/ScopedState.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/base/terminationconditions/IterationTerminationCondition.h>

#include <gtest/gtest.h>

#include <set>

namespace
{
    using namespace ompl_portfolio;
    using nlohmann::ordered_json;
    using test::errorOf;

    /// One problem per robot and scene family (indices 0..15 of seed 5).
    const std::vector<ProblemPtr> &sampleProblems()
    {
        static const std::vector<ProblemPtr> problems = []
        {
            std::vector<ProblemPtr> out;
            const ProblemFamily family = problemFamilies().get("arm");
            for (std::uint64_t i = 0; i < armSceneFamilies().size() * armGeneratorRobots().size(); ++i)
                out.push_back(family.generate(5, i));
            return out;
        }();
        return problems;
    }

    const ArmFamilyProblem &asArm(const ProblemPtr &problem)
    {
        return dynamic_cast<const ArmFamilyProblem &>(*problem);
    }

    TEST(ArmFamily, GeneratorIsDeterministicPerSeedAndIndex)
    {
        const ArmGenerator generator;
        EXPECT_EQ(generator.generate(3, 1).toJsonLine(), generator.generate(3, 1).toJsonLine());
        EXPECT_NE(generator.generate(3, 1).toJsonLine(), generator.generate(3, 17).toJsonLine());
        EXPECT_NE(generator.generate(3, 1).toJsonLine(), generator.generate(4, 1).toJsonLine());
        EXPECT_EQ(generator.generate(3, 1).id(), "arm-panda-table_pick-s3-000001");
        EXPECT_EQ(generator.generate(3, 14).id(), "arm-fetch-house-s3-000014");
    }

    TEST(ArmFamily, MixesEveryRobotAndSceneFamilyByIndex)
    {
        std::set<std::pair<std::string, std::string>> seen;
        for (const ProblemPtr &problem : sampleProblems())
        {
            const auto generator = ordered_json::parse(asArm(problem).generatorJson());
            seen.emplace(generator["robot"], generator["scene"]);
            EXPECT_EQ(probeGroupOf(*problem), generator["scene"].get<std::string>());
        }
        EXPECT_EQ(seen.size(), armSceneFamilies().size() * armGeneratorRobots().size());
    }

    TEST(ArmFamily, LinesRoundTripToTheSameBytes)
    {
        for (const ProblemPtr &problem : sampleProblems())
        {
            const std::string line = problem->toJsonLine();
            const ProblemPtr read = problemFromLine(line);
            EXPECT_EQ(read->family(), "arm");
            EXPECT_EQ(read->toJsonLine(), line) << problem->id();
        }
    }

    TEST(ArmFamily, GeneratedStartsAndGoalsAreCollisionFree)
    {
        int valid = 0;
        for (const ProblemPtr &problem : sampleProblems())
        {
            const PlanningContext context = problem->planningContext();
            const auto *goal = context.pdef->getGoal()->as<ompl::base::GoalState>();
            const bool ok =
                context.si->isValid(context.pdef->getStartState(0)) && context.si->isValid(goal->getState());
            valid += ok;
            if (ok)
            {
                EXPECT_EQ(context.describeCollision(context.pdef->getStartState(0)), "") << problem->id();
            }
            EXPECT_GT(context.validityChecks(), 0u);
            context.resetValidityChecks();
            EXPECT_EQ(context.validityChecks(), 0u);
        }
        EXPECT_EQ(valid, static_cast<int>(sampleProblems().size()));
    }

    TEST(ArmFamily, SceneHoldsObstaclesAndLinksAtTheStart)
    {
        for (const ProblemPtr &problem : sampleProblems())
        {
            const ArmFamilyProblem &arm = asArm(problem);
            const Scene scene = problem->scene();
            EXPECT_EQ(scene.dimension, 3);
            EXPECT_EQ(scene.count(ObjectKind::Obstacle), arm.obstacles().size());
            std::size_t links = 0;
            for (const robot::Link &link : arm.robot().model.links())
                links += !link.shapes.empty();
            EXPECT_EQ(scene.count(ObjectKind::ActiveLink) + scene.count(ObjectKind::InactiveLink), links);
            // Fetch: base and torso stay (the torso joint is not in group "arm"); Panda: link0.
            EXPECT_EQ(scene.count(ObjectKind::InactiveLink),
                      arm.robot().model.name() == "fetch_arm" ? 2u : 1u);
            for (const WorkspaceObject &object : scene.objects)
                EXPECT_TRUE(scene.bounds.contains(object.pose.position)) << object.name;
            // The provider (what a PortfolioPlanner asks) sees the same scene.
            const PlanningContext context = problem->planningContext();
            EXPECT_EQ(sceneFingerprint(problem->sceneProvider()->sceneFor(*context.pdef)),
                      sceneFingerprint(scene));
        }
    }

    TEST(ArmFamily, DescribeCollisionNamesTheCollidingPair)
    {
        const ArmFamilyProblem &arm = asArm(sampleProblems()[0]);
        // An obstacle around the whole robot: every link collides with it.
        ArmObstacle wall;
        wall.name = "big_box";
        wall.size = Eigen::Vector3d(4, 4, 4);
        const ArmFamilyProblem boxed("boxed", std::make_shared<ArmRobot>(arm.robot()), arm.group().name(),
                                     arm.baseValues(), {wall}, arm.start(), arm.goal());
        const PlanningContext context = boxed.planningContext();
        EXPECT_FALSE(context.si->isValid(context.pdef->getStartState(0)));
        const std::string what = context.describeCollision(context.pdef->getStartState(0));
        EXPECT_NE(what.find("and big_box"), std::string::npos) << what;
    }

    TEST(ArmFamily, PlannersOfTheArmPortfolioRunOnTheArmSpace)
    {
        const std::vector<std::string> &planners = armPortfolio();
        EXPECT_GE(planners.size(), 8u);
        EXPECT_EQ(expandPortfolioNames({"arm"}), planners);
        EXPECT_EQ(expandPortfolioNames({"paper"}), defaultPortfolio());
        EXPECT_NE(errorOf(
                      [] {
                          expandPortfolioNames({"arm", "RRT"});
                      })
                      .find("'RRT' is listed twice"),
                  std::string::npos);
        const PlanningContext context = sampleProblems()[0]->planningContext();
        // Every planner sets up (projections included) and takes a few iterations.
        for (const std::string &name : planners)
        {
            const PlanningContext fresh = sampleProblems()[0]->planningContext();
            ompl::base::PlannerPtr planner = plannerFactories().get(name)(fresh.si);
            planner->setProblemDefinition(fresh.pdef);
            EXPECT_NO_THROW(planner->setup()) << name;
            EXPECT_NO_THROW(planner->solve(ompl::base::IterationTerminationCondition(20))) << name;
        }
        // With the GroupStateSpace's projection, OMPL itself would pick LBKPIECE1.
        EXPECT_EQ(omplDefaultPlannerName(context.pdef), "LBKPIECE1");
    }

    TEST(ArmFamily, ProbeKeepsASolvableProblem)
    {
        const ProbeOutcome outcome = probeProblem(*sampleProblems()[0], {"RRTConnect"}, 10.0);
        EXPECT_TRUE(outcome.solved);
        EXPECT_EQ(outcome.planner, "RRTConnect");
        EXPECT_NE(
            errorOf([] { probeProblem(*sampleProblems()[0], {"NoSuchPlanner"}, 1.0); }).find("NoSuchPlanner"),
            std::string::npos);
        std::map<std::string, ProbeTally> tallies;
        tallies["box"] = ProbeTally{3, 1};
        EXPECT_EQ(formatProbeTallies(tallies), "box: kept 3, discarded 1 (25.0 %)\n");
    }

    TEST(ArmFamily, GeneratorOptionsChooseRobotsAndScenes)
    {
        const auto generate =
            problemFamilies().get("arm").configure({{"robots", "panda"}, {"scenes", "cage,box"}});
        EXPECT_EQ(generate(1, 0)->id(), "arm-panda-cage-s1-000000");
        EXPECT_EQ(generate(1, 1)->id(), "arm-panda-box-s1-000001");
        EXPECT_NE(errorOf(
                      [] {
                          ArmGeneratorParameters::fromOptions({{"robot", "panda"}});
                      })
                      .find("option 'robot'"),
                  std::string::npos);
        EXPECT_NE(errorOf(
                      [] {
                          ArmGenerator(ArmGeneratorParameters::fromOptions({{"scenes", "attic"}}));
                      })
                      .find("'attic'"),
                  std::string::npos);
        EXPECT_NE(errorOf(
                      [] {
                          ArmGenerator(ArmGeneratorParameters::fromOptions({{"robots", "ur5"}}));
                      })
                      .find("'ur5'"),
                  std::string::npos);
        EXPECT_NE(errorOf(
                      [] {
                          ArmGeneratorParameters::fromOptions({{"ik_fraction", "half"}});
                      })
                      .find("ik_fraction"),
                  std::string::npos);
    }

    /// A mesh obstacle of a problem line: a tetrahedron of 4 vertices and 4 triangles.
    ordered_json tetrahedron()
    {
        return ordered_json::parse(R"({"name":"tet","shape":"mesh","scale":[1,1,1],
            "vertices":[[0,0,0],[0.2,0,0],[0,0.2,0],[0,0,0.2]],"triangles":[[0,2,1],[0,1,3],[0,3,2],[1,2,3]],
            "position":[2,0,0.5],"orientation":[1,0,0,0]})");
    }

    TEST(ArmFamily, MalformedLinesAreOneLineErrorsNamingTheField)
    {
        const ordered_json good = ordered_json::parse(sampleProblems()[0]->toJsonLine());
        struct Case
        {
            std::function<void(ordered_json &)> mutate;
            std::string expected;
        };
        const std::vector<Case> cases{
            {[](ordered_json &j) { j["robot"].erase("urdf"); }, "'robot.urdf'"},
            {[](ordered_json &j) { j["robot"]["urdf"] = "nowhere/none.urdf"; },
             "field 'robot': robot file 'nowhere/none.urdf' not found"},
            {[](ordered_json &j) { j["group"] = "legs"; }, "legs"},
            {[](ordered_json &j) {
                 j["start"] = ordered_json::array({0.0, 1.0});
             },
             "field 'start' has 2 values"},
            {[](ordered_json &j) { j["goal"][1] = 9.0; }, "field 'goal[1]'"},
            {[](ordered_json &j) { j["goal"][0] = "x"; }, "field 'goal'"},
            {[](ordered_json &j) { j["base_configuration"]["elbow"] = 0.1; }, "no joint 'elbow'"},
            {[](ordered_json &j) { j["base_configuration"]["torso_lift_joint"] = 2.0; },
             "'base_configuration.torso_lift_joint'"},
            {[](ordered_json &j) { j["obstacles"][0]["shape"] = "cone"; }, "'obstacles[0].shape'"},
            {[](ordered_json &j) {
                 j["obstacles"][1]["size"] = ordered_json::array({1, 0, 1});
             },
             "'obstacles[1].size'"},
            {[](ordered_json &j) {
                 j["obstacles"][0]["orientation"] = ordered_json::array({0, 0, 0, 0});
             },
             "'obstacles[0].orientation'"},
            {[](ordered_json &j) { j["obstacles"][2].erase("position"); }, "'obstacles[2].position'"},
            {[](ordered_json &j) { j["obstacles"] = 3; }, "'obstacles'"},
            {[](ordered_json &j) { j["longest_valid_segment_fraction"] = 2.0; },
             "'longest_valid_segment_fraction'"},
            {[](ordered_json &j) { j["generator"] = "x"; }, "'generator'"},
            // Mesh obstacles and allowed collisions (MoveIt imports).
            {[](ordered_json &j) { j["obstacles"][0] = tetrahedron(); },
             ""}, // valid: the checks below differ
            {[](ordered_json &j)
             {
                 j["obstacles"][0] = tetrahedron();
                 j["obstacles"][0]["triangles"][1][2] = 4;
             },
             "field 'obstacles[0].triangles[1]' must hold vertex indices below 4"},
            {[](ordered_json &j)
             {
                 j["obstacles"][0] = tetrahedron();
                 j["obstacles"][0]["scale"] = ordered_json::array({1, 0, 1});
             },
             "'obstacles[0].scale' must hold non-zero factors"},
            {[](ordered_json &j)
             {
                 j["obstacles"][0] = tetrahedron();
                 j["obstacles"][0]["triangles"] = ordered_json::array();
             },
             "at least one triangle"},
            {[](ordered_json &j) {
                 j["allowed_collisions"] =
                     ordered_json::array({ordered_json::array({"base_link", "nothing"})});
             },
             "field 'allowed_collisions[0]': 'nothing' is neither a link of robot 'fetch_arm' nor an "
             "obstacle"},
            {[](ordered_json &j) {
                 j["allowed_collisions"] = ordered_json::array({ordered_json::array({"hand", "base_link"})});
             },
             "field 'allowed_collisions[0]': robot 'fetch_arm' has no link 'hand'"},
            {[](ordered_json &j) { j["allowed_collisions"] = ordered_json::array({"base_link"}); },
             "field 'allowed_collisions[0]' must be [name, name]"},
        };
        for (const Case &c : cases)
        {
            ordered_json j = good;
            c.mutate(j);
            if (c.expected.empty())
            {
                const std::string line = problemFromLine(j.dump())->toJsonLine();
                EXPECT_EQ(problemFromLine(line)->toJsonLine(), line);
                continue;
            }
            const std::string message = errorOf([&] { problemFromLine(j.dump()); });
            EXPECT_NE(message.find(c.expected), std::string::npos) << message;
            EXPECT_EQ(message.find('\n'), std::string::npos) << message;
        }
    }

    TEST(ArmFamily, PictureShowsObstaclesAndTheRobotAtStartAndGoal)
    {
        const ArmFamilyProblem &arm = asArm(sampleProblems()[0]);
        const std::string svg = armProblemSvg(arm);
        EXPECT_EQ(svg, armProblemSvg(arm)); // byte-stable
        std::size_t polygons = 0;
        for (std::size_t at = svg.find("<polygon"); at != std::string::npos;
             at = svg.find("<polygon", at + 1))
            ++polygons;
        std::size_t robotShapes = 0;
        for (const robot::Link &link : arm.robot().model.links())
            robotShapes += link.shapes.size();
        // Two projections of every obstacle and of the robot at start and goal (no spheres here).
        EXPECT_EQ(polygons, 2 * (arm.obstacles().size() + 2 * robotShapes));
        EXPECT_NE(svg.find(arm.id()), std::string::npos);
    }

    TEST(ArmFamily, RobotFilesResolveAgainstTheShippedFolder)
    {
        const std::string resolved = resolveRobotFile("fetch/fetch_arm.urdf");
        EXPECT_EQ(resolved, std::string(OMPL_PORTFOLIO_SOURCE_DIR) + "/data/robots/fetch/fetch_arm.urdf");
        EXPECT_EQ(resolveRobotFile(resolved), resolved);
        EXPECT_NE(errorOf([] { resolveRobotFile("/no/such.urdf"); }).find("'/no/such.urdf' does not exist"),
                  std::string::npos);
        // One robot object per pair of files.
        EXPECT_EQ(ArmRobot::load("fetch/fetch_arm.urdf", "fetch/fetch_arm.srdf").get(),
                  ArmRobot::load("fetch/fetch_arm.urdf", "fetch/fetch_arm.srdf").get());
    }
} // namespace
