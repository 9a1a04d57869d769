// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_portfolio/benchmark/BenchmarkExperiments.h"

#include "ompl_portfolio/core/Error.h"
#include "ompl_portfolio/core/Strings.h"
#include "ompl_portfolio/problems/RigidBodySetup.h"
#include "ompl_portfolio/scene/MeshLoader.h"
#include "ompl_portfolio/problems/ProblemFile.h"
#include "ompl_portfolio/scene/RigidBodySceneProvider.h"

#include <ompl/base/goals/GoalRegion.h>
#include <ompl/base/objectives/MaximizeMinClearanceObjective.h>
#include <ompl/base/objectives/MechanicalWorkOptimizationObjective.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>

#include <filesystem>
#include <map>

namespace ompl_portfolio
{
    namespace
    {
        std::string at(const BenchmarkConfig &config, std::size_t line)
        {
            return config.origin + ":" + std::to_string(line) + ": ";
        }

        std::vector<ProblemPtr> selectedProblems(const BenchmarkConfig &config, const CfgProblemsFile &file)
        {
            std::vector<ProblemRecord> records;
            try
            {
                records = readProblemFile(file.path);
            }
            catch (const Error &e)
            {
                throw Error(at(config, file.line) + e.what());
            }
            std::vector<ProblemPtr> selected;
            if (!file.ids.empty())
            {
                std::map<std::string, ProblemPtr> byId;
                for (const ProblemRecord &record : records)
                    byId[record.problem->id()] = record.problem;
                for (const std::string &id : file.ids)
                {
                    auto it = byId.find(id);
                    if (it == byId.end())
                        throw Error(at(config, file.idsLine) + "problem '" + id + "' is not in " + file.path);
                    selected.push_back(it->second);
                }
                return selected;
            }
            if (file.first >= records.size())
                throw Error(at(config, file.line) + file.path + " has " + std::to_string(records.size()) +
                            " problems; the selection starts at index " + std::to_string(file.first));
            const std::size_t end =
                file.count ? std::min(records.size(), file.first + *file.count) : records.size();
            for (std::size_t i = file.first; i < end; ++i)
                selected.push_back(records[i].problem);
            return selected;
        }

        /// An experiment from a planning context (Nav2dPlanningContext, RigidBodyPlanningContext):
        /// its space, start and goal in a SimpleSetup, and its checker's counter.
        template <typename Context>
        BenchmarkExperiment experimentOf(const std::string &name, const Context &context,
                                         SceneProviderPtr scene)
        {
            BenchmarkExperiment experiment;
            experiment.name = name;
            experiment.setup = std::make_shared<ompl::geometric::SimpleSetup>(context.si);
            // SimpleSetup owns its problem definition: give it the context's start and goal.
            experiment.setup->getProblemDefinition()->addStartState(context.pdef->getStartState(0));
            experiment.setup->setGoal(context.pdef->getGoal());
            experiment.scene = std::move(scene);
            experiment.takeValidityChecks = [checker = context.checker]
            {
                const std::uint64_t checks = checker->checks();
                checker->resetChecks();
                return checks;
            };
            return experiment;
        }

        RigidBodyPose poseOf(const CfgPose &pose, bool se3)
        {
            if (!se3)
                return RigidBodyPose::planar(pose.x, pose.y, pose.theta);
            RigidBodyPose result;
            result.position = Eigen::Vector3d(pose.x, pose.y, pose.z);
            result.theta = pose.theta;
            result.axis = Eigen::Vector3d(pose.axis[0], pose.axis[1], pose.axis[2]);
            return result;
        }

        /// The config's [problem] as a mesh problem, as OMPL.app plans it.
        BenchmarkExperiment meshExperiment(const BenchmarkConfig &config)
        {
            const CfgProblem &cfg = config.problem;
            RigidBodyProblem problem;
            problem.worldMesh = cfg.world;
            problem.robotMesh = cfg.robot;
            problem.se3 = cfg.space == CfgSpace::SE3;
            problem.start = poseOf(cfg.start, problem.se3);
            problem.goal = poseOf(cfg.goal, problem.se3);
            if (cfg.world.empty())
                throw Error(config.origin +
                            ": a mesh problem needs a world mesh (an empty workspace has no scene)");
            try
            {
                if (cfg.volume)
                    problem.volume = Eigen::AlignedBox3d(
                        Eigen::Vector3d(cfg.volume->min[0], cfg.volume->min[1], cfg.volume->min[2]),
                        Eigen::Vector3d(cfg.volume->max[0], cfg.volume->max[1], cfg.volume->max[2]));
                else
                    problem.volume = readTriangleMesh(cfg.world).bounds(); // as OMPL.app: the world's box
                const RigidBodyPlanningContext context = makeRigidBodyContext(problem);
                BenchmarkExperiment experiment =
                    experimentOf(cfg.name, context, makeMeshSceneProvider(problem));
                experiment.properties["world"] = std::filesystem::path(cfg.world).filename().string();
                experiment.properties["robot"] = std::filesystem::path(cfg.robot).filename().string();
                return experiment;
            }
            catch (const Error &e)
            {
                throw Error(config.origin + ": " + e.what());
            }
        }

        void applyProblemSettings(const BenchmarkConfig &config, BenchmarkExperiment &experiment)
        {
            const ompl::base::SpaceInformationPtr &si = experiment.setup->getSpaceInformation();
            for (const CfgSetting &setting : config.problem.contextParameters)
            {
                if (!si->params().hasParam(setting.key))
                {
                    std::vector<std::string> known;
                    si->params().getParamNames(known);
                    throw Error(at(config, setting.line) + "unknown problem setting '" + setting.key +
                                "' (known: " + joined(known) + ")");
                }
                bool accepted = false;
                try
                {
                    accepted = si->params().setParam(setting.key, setting.value);
                }
                catch (const std::exception &)
                {
                }
                if (!accepted)
                    throw Error(at(config, setting.line) + "invalid value '" + setting.value + "' for " +
                                setting.key);
            }
            // The space derives its longest valid segment (and more) from these settings in
            // setup(), which has run already: run it again or they would have no effect.
            if (!config.problem.contextParameters.empty())
                si->setup();
            if (auto *region = dynamic_cast<ompl::base::GoalRegion *>(experiment.setup->getGoal().get()))
                region->setThreshold(config.problem.goalThreshold);
            if (config.problem.objective)
            {
                ompl::base::OptimizationObjectivePtr objective;
                if (*config.problem.objective == "length")
                    objective = std::make_shared<ompl::base::PathLengthOptimizationObjective>(si);
                else if (*config.problem.objective == "max_min_clearance")
                    objective = std::make_shared<ompl::base::MaximizeMinClearanceObjective>(si);
                else
                    objective = std::make_shared<ompl::base::MechanicalWorkOptimizationObjective>(si);
                if (config.problem.objectiveThreshold)
                    objective->setCostThreshold(ompl::base::Cost(*config.problem.objectiveThreshold));
                experiment.setup->setOptimizationObjective(objective);
            }
        }
    } // namespace

    BenchmarkExperiment problemExperiment(const Problem &problem)
    {
        const PlanningContext context = problem.planningContext();
        BenchmarkExperiment experiment;
        experiment.name = problem.id();
        experiment.setup = std::make_shared<ompl::geometric::SimpleSetup>(context.si);
        // SimpleSetup owns its problem definition: give it the context's start and goal.
        experiment.setup->getProblemDefinition()->addStartState(context.pdef->getStartState(0));
        experiment.setup->setGoal(context.pdef->getGoal());
        experiment.scene = problem.sceneProvider();
        experiment.takeValidityChecks = [context]
        {
            const std::uint64_t checks = context.validityChecks();
            context.resetValidityChecks();
            return checks;
        };
        experiment.properties["problem_id"] = problem.id();
        experiment.properties["family"] = problem.family();
        return experiment;
    }

    std::vector<BenchmarkExperiment> experimentsOf(const BenchmarkConfig &config)
    {
        for (const CfgPlanner &planner : config.planners)
            if (!planner.contextParameters.empty())
                throw Error(
                    at(config, planner.contextParameters.front().line) +
                    "per-planner problem settings are not supported (all planners of an experiment share "
                    "one space); set '" +
                    planner.contextParameters.front().key + "' in [problem]");
        std::vector<BenchmarkExperiment> experiments;
        if (config.problem.problems)
        {
            for (const ProblemPtr &problem : selectedProblems(config, *config.problem.problems))
                experiments.push_back(problemExperiment(*problem));
        }
        else
            experiments.push_back(meshExperiment(config));
        for (BenchmarkExperiment &experiment : experiments)
            applyProblemSettings(config, experiment);
        return experiments;
    }

    std::vector<PlannerInstance> plannerInstancesOf(const BenchmarkConfig &config)
    {
        std::vector<PlannerInstance> instances;
        for (const CfgPlanner &planner : config.planners)
        {
            PlannerInstance instance;
            instance.type = planner.type;
            instance.name = planner.label == planner.type ? "" : planner.label;
            instance.where = config.origin + ":" + std::to_string(planner.line);
            for (const CfgSetting &setting : planner.parameters)
                instance.parameters.push_back(
                    {setting.key, setting.value, config.origin + ":" + std::to_string(setting.line)});
            instances.push_back(std::move(instance));
        }
        return instances;
    }

    BenchmarkLimits limitsOf(const BenchmarkConfig &config)
    {
        BenchmarkLimits limits;
        limits.timeLimitSeconds = config.benchmark.timeLimit;
        limits.memoryLimitMb = config.benchmark.memLimit;
        limits.runCount = config.benchmark.runCount;
        limits.simplify = config.benchmark.simplify;
        limits.savedPaths = config.benchmark.savePaths == CfgSavePaths::All        ? SavedPaths::All
                            : config.benchmark.savePaths == CfgSavePaths::Shortest ? SavedPaths::Shortest
                                                                                   : SavedPaths::None;
        return limits;
    }
} // namespace ompl_portfolio
