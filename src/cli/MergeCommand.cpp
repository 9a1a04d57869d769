// SPDX-License-Identifier: BSD-3-Clause
#include "Commands.h"

#include "ompl_portfolio/dataset/LabelDatabase.h"

#include <cstdio>

namespace ompl_portfolio::cli
{
    void addMergeCommand(CLI::App &app)
    {
        struct Options
        {
            std::string out;
            std::vector<std::string> inputs;
        };
        auto o = std::make_shared<Options>();
        CLI::App *cmd = app.add_subcommand("merge", "Join label databases (e.g. shards) into one");
        cmd->add_option("--out", o->out, "Output database (created if missing)")->required();
        cmd->add_option("inputs", o->inputs, "Input databases")->required();
        cmd->callback(
            [o]
            {
                LabelDatabase out(o->out, LabelDatabase::Mode::Create);
                for (const std::string &input : o->inputs)
                {
                    const std::size_t added = out.mergeFrom(input);
                    std::printf("merged %s: %zu runs added\n", input.c_str(), added);
                }
                std::printf("%s: %zu problems, %zu runs\n", o->out.c_str(), out.problemCount(),
                            out.runCount());
            });
    }
} // namespace ompl_portfolio::cli
