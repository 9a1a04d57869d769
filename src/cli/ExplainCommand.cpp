// SPDX-License-Identifier: BSD-3-Clause
#include "Commands.h"

#include "ompl_portfolio/core/Error.h"
#include "ompl_portfolio/core/FileIO.h"
#include "ompl_portfolio/eval/ObstacleAblation.h"
#include "ompl_portfolio/problems/ProblemFile.h"

#include <cstdio>
#include <filesystem>

namespace ompl_portfolio::cli
{
    namespace
    {
        /// `out` ending in ".svg" is the picture's file; anything else a directory for
        /// explain-ID.svg (created if missing); empty: the current directory.
        std::string picturePath(const std::string &out, const std::string &problemId)
        {
            namespace fs = std::filesystem;
            const fs::path file = "explain-" + problemId + ".svg";
            fs::path path = out.empty()                           ? file
                            : fs::path(out).extension() == ".svg" ? fs::path(out)
                                                                  : out / file;
            if (path.has_parent_path())
            {
                std::error_code ec;
                fs::create_directories(path.parent_path(), ec);
                if (ec)
                    throw Error("cannot create output directory '" + path.parent_path().string() +
                                "': " + ec.message());
            }
            return path.string();
        }
    } // namespace

    void addExplainCommand(CLI::App &app)
    {
        struct Options
        {
            std::string model, problem, problems{"data/nav2d/problems.jsonl"}, out;
            bool json{false};
        };
        auto o = std::make_shared<Options>();
        CLI::App *cmd = app.add_subcommand(
            "explain", "Remove each obstacle of a problem in turn and report how the predicted planner times "
                       "change; draw the problem coloured by that effect (SVG)");
        cmd->add_option("--model", o->model, "Model file (gnn, fc or trees)")->required();
        cmd->add_option("--problem", o->problem, "Problem id")->required();
        cmd->add_option("--problems-file", o->problems, "Problem file (.jsonl) holding the problem")
            ->capture_default_str();
        cmd->add_option(
            "--out", o->out,
            "Picture: FILE.svg, or a directory for explain-ID.svg (default: the current directory)");
        cmd->add_flag("--json", o->json, "Print the ablation as one JSON object");
        cmd->callback(
            [o]
            {
                const std::unique_ptr<RuntimePredictor> predictor = loadPredictor(o->model);
                const std::vector<ProblemRecord> problems = readProblemFile(o->problems);
                const ProblemRecord &record = findProblem(problems, o->problem, o->problems);
                const Scene scene = record.problem->scene();
                ObstacleAblation ablation;
                try
                {
                    ablation = ablateObstacles(*predictor, scene);
                }
                catch (const Error &e)
                {
                    throw Error("problem '" + o->problem + "' in '" + o->problems + "': " + e.what());
                }
                const std::string picture = picturePath(o->out, o->problem);
                const AblationSubject subject{o->problem, o->model, picture};
                writeFileAtomically(picture, obstacleAblationSvg(scene, ablation, subject), "picture");
                if (o->json)
                {
                    std::printf("%s\n", obstacleAblationJson(ablation, subject).c_str());
                    return;
                }
                std::printf("%s\nwrote %s\n", obstacleAblationTable(ablation, subject).c_str(),
                            picture.c_str());
            });
    }
} // namespace ompl_portfolio::cli
