// SPDX-License-Identifier: BSD-3-Clause
#include "Commands.h"

#include "ompl_portfolio/core/Error.h"
#include "ompl_portfolio/problems/MeshExport.h"
#include "ompl_portfolio/problems/ProblemFile.h"

#include <cstdio>

namespace ompl_portfolio::cli
{
    void addExportMeshesCommand(CLI::App &app)
    {
        struct Options
        {
            std::string problems;
            std::string id;
            bool windowRoom{false};
            std::string out;
        };
        auto o = std::make_shared<Options>();
        CLI::App *cmd = app.add_subcommand(
            "export-meshes", "Write a nav2d problem, or the SE(3) window room, as OBJ meshes + an OMPL.app "
                             "[problem] section (world.obj, robot.obj, problem.cfg)");
        CLI::Option *problems = cmd->add_option("--problems", o->problems, "Problem file (.jsonl)");
        CLI::Option *id = cmd->add_option("--id", o->id, "Id of the problem to export");
        CLI::Option *windowRoom =
            cmd->add_flag("--window-room", o->windowRoom, "Export the SE(3) window room");
        problems->needs(id);
        id->needs(problems);
        windowRoom->excludes(problems);
        windowRoom->excludes(id);
        cmd->add_option("--out", o->out, "Output directory (created if missing)")->required();
        cmd->callback(
            [o]
            {
                if (o->windowRoom)
                    exportWindowRoomMeshes(o->out);
                else if (!o->problems.empty())
                {
                    bool found = false;
                    for (const ProblemRecord &record : readProblemFile(o->problems))
                        if (record.problem->id() == o->id)
                        {
                            if (!record.problem->exportMeshes(o->out))
                                throw Error("problem '" + o->id + "' of family '" + record.problem->family() +
                                            "' has no mesh form");
                            found = true;
                            break;
                        }
                    if (!found)
                        throw Error("no problem with id '" + o->id + "' in '" + o->problems + "'");
                }
                else
                    throw Error("export-meshes needs --problems FILE --id ID or --window-room");
                std::printf("wrote world.obj, robot.obj and problem.cfg to %s\n", o->out.c_str());
            });
    }
} // namespace ompl_portfolio::cli
