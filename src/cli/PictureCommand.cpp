// SPDX-License-Identifier: BSD-3-Clause
#include "Commands.h"

#include "ompl_portfolio/core/Error.h"
#include "ompl_portfolio/core/FileIO.h"
#include "ompl_portfolio/problems/ArmPicture.h"
#include "ompl_portfolio/problems/ProblemFile.h"
#include "ompl_portfolio/scene/SceneSvg.h"

#include <cstdio>

namespace ompl_portfolio::cli
{
    void addPictureCommand(CLI::App &app)
    {
        struct Options
        {
            std::string problems, id, out;
        };
        auto o = std::make_shared<Options>();
        CLI::App *cmd = app.add_subcommand(
            "picture",
            "Draw one problem as an SVG: an arm problem in top and side projections with the robot "
            "at start and goal, a planar problem as its scene");
        cmd->add_option("--problems", o->problems, "Problem file (.jsonl)")->required();
        cmd->add_option("--id", o->id, "Id of the problem to draw")->required();
        cmd->add_option("--out", o->out, "SVG file to write")->required();
        cmd->callback(
            [o]
            {
                for (const ProblemRecord &record : readProblemFile(o->problems))
                {
                    if (record.problem->id() != o->id)
                        continue;
                    std::string svg;
                    if (const auto *arm = dynamic_cast<const ArmFamilyProblem *>(record.problem.get()))
                        svg = armProblemSvg(*arm);
                    else
                    {
                        const Scene scene = record.problem->scene();
                        if (scene.dimension != 2)
                            throw Error("problem '" + o->id + "' of family '" + record.problem->family() +
                                        "' has no picture (a 3D scene of a family other than arm)");
                        SvgWriter writer(520, 520);
                        drawSceneFromAbove(writer, scene, 10, 10, 500, 500);
                        svg = writer.document();
                    }
                    writeFileAtomically(o->out, svg, "picture");
                    std::printf("wrote %s\n", o->out.c_str());
                    return;
                }
                throw Error("no problem with id '" + o->id + "' in '" + o->problems + "'");
            });
    }
} // namespace ompl_portfolio::cli
