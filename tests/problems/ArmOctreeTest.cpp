// SPDX-License-Identifier: BSD-3-Clause
// Arm problems planned against an octree (ArmFamily.h: octreePlanningContext,
// octomapSceneProvider, senseArmWorld): from sensor data alone, or beside the primitives.
#include "ompl_portfolio/problems/ArmFamily.h"

#include "ompl_portfolio/core/Error.h"
#include "ompl_portfolio/core/SplitMix64.h"
#include "ompl_portfolio/problems/ArmGenerator.h"
#include "ompl_portfolio/robot/GroupStateSpace.h"
#include "ompl_portfolio/scene/OctreeSegmentation.h"

#include <gtest/gtest.h>
#include <octomap/OcTree.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/RandomNumbers.h>

#include <cmath>
#include <optional>

namespace
{
    using namespace ompl_portfolio;

    constexpr double kResolution = 0.02;

    ArmFamilyProblem problemOf(const std::string &robot, const std::string &family, std::uint64_t index,
                               std::uint64_t seed = 5)
    {
        ArmGeneratorParameters parameters;
        parameters.robots = {robot};
        parameters.scenes = {family};
        return ArmGenerator(parameters).generate(seed, index);
    }

    bool startAndGoalValid(const PlanningContext &context)
    {
        const auto *goal = context.pdef->getGoal()->as<ompl::base::GoalState>();
        return context.si->isValid(context.pdef->getStartState(0)) && context.si->isValid(goal->getState());
    }

    /// An octree with one block of voxels, occupied or free.
    std::shared_ptr<const OctreeCollisionModel> block(const Eigen::AlignedBox3d &region, bool occupied)
    {
        auto tree = std::make_shared<octomap::OcTree>(0.05);
        for (double x = region.min().x() + 0.025; x < region.max().x(); x += 0.05)
            for (double y = region.min().y() + 0.025; y < region.max().y(); y += 0.05)
                for (double z = region.min().z() + 0.025; z < region.max().z(); z += 0.05)
                    tree->updateNode(
                        octomap::point3d(static_cast<float>(x), static_cast<float>(y), static_cast<float>(z)),
                        occupied);
        return std::make_shared<const OctreeCollisionModel>(tree);
    }

    std::vector<ompl::base::State *> randomStates(const PlanningContext &context, int count)
    {
        auto sampler = context.si->allocStateSampler();
        std::vector<ompl::base::State *> states;
        for (int i = 0; i < count; ++i)
        {
            states.push_back(context.si->allocState());
            sampler->sampleUniform(states.back());
        }
        return states;
    }

    TEST(ArmOctree, SensedProblemIsPlannedFromTheOctreeAlone)
    {
        ompl::RNG::setSeed(7);
        // The first problem whose start and goal are clear of the octree's margin (occupied voxels
        // reach up to a voxel beyond a surface; a generated grasp goal is often closer than that:
        // problem 0's is).
        std::optional<ArmFamilyProblem> chosen;
        std::shared_ptr<const OctreeWorld> world;
        for (std::uint64_t index = 0; index < 8 && !chosen; ++index)
        {
            ArmFamilyProblem candidate = problemOf("panda", "table_pick", index);
            world = senseArmWorld(candidate, SensingParameters(), kResolution);
            if (startAndGoalValid(candidate.octreePlanningContext(world->collision)))
                chosen = std::move(candidate);
        }
        ASSERT_TRUE(chosen.has_value());
        const ArmFamilyProblem &problem = *chosen;
        EXPECT_GT(world->obstacles.size(), 0u);
        const PlanningContext sensed = problem.octreePlanningContext(world->collision);

        ompl::geometric::RRTConnect planner(sensed.si);
        planner.setProblemDefinition(sensed.pdef);
        ASSERT_TRUE(planner.solve(ompl::base::timedPlannerTerminationCondition(30.0)).asString() == "Exact solution");
        EXPECT_GT(sensed.validityChecks(), 0u);
        auto path = sensed.pdef->getSolutionPath()->as<ompl::geometric::PathGeometric>();
        EXPECT_TRUE(path->check());

        // The path, dense, against the true primitives: the octree is conservative where the
        // sensor saw the surfaces, so nearly every state is valid there too.
        const PlanningContext truth = problem.planningContext();
        ompl::geometric::PathGeometric dense(*path);
        dense.interpolate(200);
        int valid = 0;
        for (ompl::base::State *state : dense.getStates())
            valid += truth.si->isValid(state);
        EXPECT_GE(valid, static_cast<int>(dense.getStateCount()) * 95 / 100)
            << valid << " of " << dense.getStateCount();
    }

    TEST(ArmOctree, AgreesWithThePrimitivesOnMostRandomStates)
    {
        for (const std::string family : {"table_pick", "bookshelf_tall", "kitchen"})
        {
            ompl::RNG::setSeed(3);
            const ArmFamilyProblem problem = problemOf("fetch", family, 1);
            const auto world = senseArmWorld(problem, SensingParameters(), kResolution);
            const PlanningContext truth = problem.planningContext();
            const PlanningContext sensed = problem.octreePlanningContext(world->collision);
            const std::vector<ompl::base::State *> states = randomStates(truth, 1000);
            int agree = 0, colliding = 0;
            for (ompl::base::State *state : states)
            {
                const bool valid = truth.si->isValid(state);
                colliding += !valid;
                agree += valid == sensed.si->isValid(state);
                truth.si->freeState(state);
            }
            EXPECT_GT(colliding, 50) << family;
            EXPECT_GE(agree, 900) << family << ": " << colliding << " collide with the primitives";
        }
    }

    // docs/results/sensing.md, "Kitchen": with 3 views, 26-connected voxels gave 27 objects for
    // this kitchen (the end face of the counter, the cupboard's shelf and the dishwasher door fell
    // apart into rows one voxel apart); bridging one voxel (joinGap 1) gives its 2 separable
    // groups of touching boxes: the counter with its door and clutter, and the cupboard.
    TEST(ArmOctree, ASensedKitchenSegmentsIntoItsSeparableGroups)
    {
        const ArmFamilyProblem problem = problemOf("fetch", "kitchen", 1, 2027);
        const auto world = senseArmWorld(problem, SensingParameters(), kResolution);
        std::vector<WorkspaceObject> truth;
        for (const WorkspaceObject &object : problem.scene().objects)
            if (object.kind == ObjectKind::Obstacle)
                truth.push_back(object);
        const SegmentationComparison comparison =
            compareObstacles(truth, world->obstacles, 0.5 * kResolution);
        EXPECT_EQ(comparison.separableGroups, 2u);
        EXPECT_EQ(world->obstacles.size(), comparison.separableGroups);
        SegmentationParameters connected;
        connected.joinGap = 0;
        EXPECT_GT(segmentOctree(world->collision->octree(), connected).size(), 10u);
    }

    // The occupancy-grid cull of OctreeCollisionModel (the default) skips FCL's traversal for
    // links whose box meets no occupied cell; it must give the plain FCL path's answer on every
    // state: Fetch and Panda against the octree of a sensed kitchen.
    TEST(ArmOctree, TheCulledOctreeCheckGivesThePlainFclAnswers)
    {
        const ArmFamilyProblem fetch = problemOf("fetch", "kitchen", 1);
        const auto world = senseArmWorld(fetch, SensingParameters(), kResolution);
        ASSERT_EQ(world->collision->culling(), OctreeCulling::OccupancyGrid);
        const auto plain = std::make_shared<const OctreeCollisionModel>(world->collision->octreePtr(),
                                                                        OctreeCulling::OccupiedBounds);
        for (const std::string robot : {"fetch", "panda"})
        {
            ompl::RNG::setSeed(7);
            const ArmFamilyProblem problem = robot == "fetch" ? fetch : problemOf(robot, "kitchen", 1);
            const PlanningContext culled = problem.octreePlanningContext(world->collision);
            const PlanningContext reference = problem.octreePlanningContext(plain);
            const std::vector<ompl::base::State *> states = randomStates(culled, 3000);
            int valid = 0, differ = 0;
            for (ompl::base::State *state : states)
            {
                const bool answer = reference.si->isValid(state);
                valid += answer;
                differ += answer != culled.si->isValid(state);
                culled.si->freeState(state);
            }
            EXPECT_EQ(differ, 0) << robot;
            EXPECT_GT(valid, 100) << robot;
            EXPECT_LT(valid, 2900) << robot;
        }
    }

    TEST(ArmOctree, TheOctreeBesideOrInsteadOfThePrimitives)
    {
        ompl::RNG::setSeed(4);
        const ArmFamilyProblem problem = problemOf("fetch", "table_pick", 0);
        // Only free voxels: planning against it alone leaves self-collision; beside the
        // primitives it changes nothing.
        const auto open =
            block(Eigen::AlignedBox3d(Eigen::Vector3d(-2, -2, -1), Eigen::Vector3d(2, 2, 2)), false);
        const PlanningContext truth = problem.planningContext();
        const PlanningContext beside = problem.octreePlanningContext(open, true);
        const PlanningContext alone = problem.octreePlanningContext(open);
        robot::RobotCollisionChecker self(problem.robot().model, problem.robot().semantics.disabledCollisions,
                                          {}, problem.group().jointIndices());
        const auto *space = truth.si->getStateSpace()->as<robot::GroupStateSpace>();
        std::vector<double> values(problem.group().size());
        for (ompl::base::State *state : randomStates(truth, 300))
        {
            EXPECT_EQ(beside.si->isValid(state), truth.si->isValid(state));
            space->copyToGroupValues(state, values.data());
            EXPECT_EQ(alone.si->isValid(state), !self.inCollision(problem.fullConfiguration(values)));
            truth.si->freeState(state);
        }

        // Occupied voxels around the whole robot: the start is invalid, and the message says so.
        const auto boxed =
            block(Eigen::AlignedBox3d(Eigen::Vector3d(-1, -1, -0.5), Eigen::Vector3d(1.5, 1, 2)), true);
        for (bool keep : {false, true})
        {
            const PlanningContext context = problem.octreePlanningContext(boxed, keep);
            EXPECT_FALSE(context.si->isValid(context.pdef->getStartState(0)));
            const std::string what = context.describeCollision(context.pdef->getStartState(0));
            EXPECT_NE(what.find(" and octree"), std::string::npos) << what;
        }
        EXPECT_THROW(problem.octreePlanningContext(nullptr), Error);
    }

    TEST(ArmOctree, OctomapProviderShowsTheSegmentedObstaclesAndTheLinks)
    {
        const ArmFamilyProblem problem = problemOf("panda", "bookshelf_tall", 0);
        const auto world = senseArmWorld(problem, SensingParameters(), kResolution);
        const auto provider = problem.octomapSceneProvider(world);
        const PlanningContext context = problem.octreePlanningContext(world->collision);
        const Scene sensed = provider->sceneFor(*context.pdef);
        const Scene truth = problem.scene();
        EXPECT_EQ(sensed.count(ObjectKind::Obstacle), world->obstacles.size());
        EXPECT_EQ(sensed.count(ObjectKind::ActiveLink), truth.count(ObjectKind::ActiveLink));
        EXPECT_EQ(sensed.count(ObjectKind::InactiveLink), truth.count(ObjectKind::InactiveLink));
        // Still an arm scene with its joint vectors, so an arm model fits it as it fits the truth.
        ASSERT_TRUE(sensed.robot.has_value());
        EXPECT_EQ(sceneKind(sensed), sceneKind(truth));
        EXPECT_EQ(sensed.robot->start, truth.robot->start);
        EXPECT_EQ(sensed.robot->goal, truth.robot->goal);
        for (const WorkspaceObject &object : sensed.objects)
            if (object.kind == ObjectKind::Obstacle)
            {
                EXPECT_TRUE(object.name.rfind("voxels/", 0) == 0 || object.name == "floor") << object.name;
            }
        EXPECT_THROW(problem.octomapSceneProvider(nullptr), Error);
    }
} // namespace
