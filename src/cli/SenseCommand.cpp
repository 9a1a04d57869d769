// SPDX-License-Identifier: BSD-3-Clause
#include "Commands.h"

#include "ompl_portfolio/benchmark/BenchmarkConfig.h"
#include "ompl_portfolio/core/Error.h"
#include "ompl_portfolio/core/FileIO.h"
#include "ompl_portfolio/problems/ArmMoveIt.h"
#include "ompl_portfolio/problems/ProblemFile.h"
#include "ompl_portfolio/problems/SensedProblem.h"
#include "ompl_portfolio/scene/Octree.h"
#include "ompl_portfolio/scene/SensedScene.h"
#include "ompl_portfolio/scene/SensedSceneSvg.h"

#include <octomap/OcTree.h>
#include <ompl/util/Console.h>

#include <cstdio>
#include <filesystem>
#include <map>

namespace ompl_portfolio::cli
{
    namespace
    {
        /// The problems to sense: those of a problem file, or the one arm problem of a MoveIt `.cfg`.
        std::vector<ProblemPtr> problemsToSense(const std::string &path)
        {
            std::vector<ProblemPtr> problems;
            if (std::filesystem::path(path).extension() != ".cfg")
            {
                for (const ProblemRecord &record : readProblemFile(path))
                    problems.push_back(record.problem);
                return problems;
            }
            const BenchmarkConfig config = loadBenchmarkConfig(path);
            if (!config.problem.moveit || config.problem.moveit->scene.empty())
                throw Error(path + ": not a MoveIt arm problem (urdf, srdf, moveit.scene, moveit.request): "
                                   "nothing to sense");
            const CfgMoveItProblem &files = *config.problem.moveit;
            std::vector<std::string> warnings;
            try
            {
                problems.push_back(armProblemFromMoveIt(config.problem.name, files.urdf, files.srdf,
                                                        files.scene, files.request, &warnings));
            }
            catch (const Error &e)
            {
                throw Error(path + ":" + std::to_string(files.line) + ": " + e.what());
            }
            for (const std::string &warning : warnings)
                OMPL_WARN("%s", warning.c_str());
            return problems;
        }
    } // namespace

    void addSenseCommand(CLI::App &app)
    {
        struct Options
        {
            std::string problems;
            std::string out;
            double resolution{0.0};
            int viewpoints{3};
            std::uint64_t seed{1};
            double noise{0.002};
            int width{320};
            int height{240};
            std::string format{"bt"};
            std::string floor{"box"};
            std::size_t minVoxels{8};
            int joinGap{SegmentationParameters().joinGap};
            bool pictures{false};
        };
        auto o = std::make_shared<Options>();
        CLI::App *cmd = app.add_subcommand(
            "sense",
            "Scan each problem's obstacles with a simulated depth camera, write the octree (DIR/ID.bt), "
            "segment it and compare the objects with the true ones");
        cmd->add_option("problems", o->problems,
                        "Problem file (.jsonl), or a MoveIt arm problem's benchmark configuration (.cfg)")
            ->required();
        cmd->add_option("--out", o->out, "Output directory for the octree files (created if missing)")
            ->required();
        cmd->add_option("--resolution", o->resolution,
                        "Voxel size in m; 0: the longest side of the scene / 64 "
                        "in [0.01, 0.05]")
            ->check(CLI::NonNegativeNumber)
            ->capture_default_str();
        cmd->add_option("--viewpoints", o->viewpoints, "Camera viewpoints around the scene")
            ->check(CLI::Range(1, 8))
            ->capture_default_str();
        cmd->add_option("--seed", o->seed, "Seed of the depth noise")->capture_default_str();
        cmd->add_option("--noise", o->noise, "Standard deviation of the depth noise in m")
            ->check(CLI::NonNegativeNumber)
            ->capture_default_str();
        cmd->add_option("--width", o->width, "Image width in pixels")
            ->check(CLI::Range(1, 4096))
            ->capture_default_str();
        cmd->add_option("--height", o->height, "Image height in pixels")
            ->check(CLI::Range(1, 4096))
            ->capture_default_str();
        cmd->add_option("--format", o->format, "Octree file format")
            ->check(CLI::IsMember({"bt", "ot"}))
            ->capture_default_str();
        cmd->add_option("--floor", o->floor,
                        "A floor plane becomes one flat box, is dropped, or is kept as voxels")
            ->check(CLI::IsMember({"box", "drop", "keep"}))
            ->capture_default_str();
        cmd->add_option("--min-voxels", o->minVoxels, "Smaller voxel clusters are noise")
            ->capture_default_str();
        cmd->add_option("--join-gap", o->joinGap,
                        "Occupied voxels with at most this many unoccupied voxels between them are one "
                        "object (0: 26-connected voxels only)")
            ->check(CLI::Range(0, 3))
            ->capture_default_str();
        cmd->add_flag("--pictures", o->pictures,
                      "Also draw each sensed scene (DIR/ID.svg: the occupied voxels, the segmented objects' "
                      "boxes and the true obstacles, from above and from the side)");
        cmd->callback(
            [o]
            {
                SensingParameters sensing;
                sensing.viewpoints = o->viewpoints;
                sensing.seed = o->seed;
                sensing.camera.depthNoise = o->noise;
                sensing.camera.width = o->width;
                sensing.camera.height = o->height;
                SegmentationParameters segmentation;
                segmentation.minVoxels = o->minVoxels;
                segmentation.joinGap = o->joinGap;
                static const std::map<std::string, FloorHandling> floors{{"box", FloorHandling::FlatBox},
                                                                         {"drop", FloorHandling::Drop},
                                                                         {"keep", FloorHandling::Keep}};
                segmentation.floor = floors.at(o->floor);
                std::filesystem::create_directories(o->out);

                std::printf("%-28s %6s %6s %6s %8s %8s %8s %9s %9s %9s\n", "problem", "true", "apart",
                            "sensed", "bestIoU", "unionIoU", "voxel_m", "sense_s", "octree_s", "segment_s");
                double iou = 0.0, unionIou = 0.0, sense = 0.0, octree = 0.0, segment = 0.0;
                std::size_t n = 0, countMatches = 0, groupMatches = 0;
                for (const ProblemPtr &problem : problemsToSense(o->problems))
                {
                    const Scene scene = problem->scene();
                    // An arm filters itself out of its scans (senseArmWorld's self filter).
                    const SensedScene sensed = senseProblem(
                        *problem, sensing,
                        o->resolution > 0.0 ? std::optional<double>(o->resolution) : std::nullopt,
                        segmentation);
                    std::string name = problem->id();
                    for (char &c : name)
                        if (c == '/' || c == '\\')
                            c = '_';
                    writeOctree(*sensed.octree,
                                (std::filesystem::path(o->out) / (name + "." + o->format)).string());
                    std::vector<WorkspaceObject> truth;
                    for (const WorkspaceObject &object : scene.objects)
                        if (object.kind == ObjectKind::Obstacle)
                            truth.push_back(object);
                    if (o->pictures)
                        writeFileAtomically((std::filesystem::path(o->out) / (name + ".svg")).string(),
                                            sensedSceneSvg(truth, sensed, problem->id() + ", sensed"),
                                            "picture");
                    const SegmentationComparison c =
                        compareObstacles(truth, sensed.obstacles, 0.5 * sensed.resolution);
                    std::printf("%-28s %6zu %6zu %6zu %8.3f %8.3f %8.4f %9.3f %9.3f %9.3f\n",
                                problem->id().c_str(), c.trueObjects, c.separableGroups, c.sensedObjects,
                                c.meanBestIoU, c.unionIoU, sensed.resolution, sensed.senseSeconds,
                                sensed.octreeSeconds, sensed.segmentSeconds);
                    std::fflush(stdout);
                    ++n;
                    countMatches += c.trueObjects == c.sensedObjects;
                    groupMatches += c.separableGroups == c.sensedObjects;
                    iou += c.meanBestIoU;
                    unionIou += c.unionIoU;
                    sense += sensed.senseSeconds;
                    octree += sensed.octreeSeconds;
                    segment += sensed.segmentSeconds;
                }
                if (n == 0)
                    throw Error("'" + o->problems + "' holds no problem");
                const double scale = 1.0 / static_cast<double>(n);
                std::printf("%zu scenes: object count equal in %zu (to the separable groups of true boxes in "
                            "%zu); mean best IoU %.3f, mean union IoU %.3f; per scene "
                            "sense %.3f s, octree %.3f s, segment %.3f s; octrees in %s\n",
                            n, countMatches, groupMatches, iou * scale, unionIou * scale, sense * scale,
                            octree * scale, segment * scale, o->out.c_str());
            });
    }
} // namespace ompl_portfolio::cli
