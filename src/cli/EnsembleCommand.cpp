// SPDX-License-Identifier: BSD-3-Clause
#include "Commands.h"

#include "ompl_portfolio/core/FileIO.h"
#include "ompl_portfolio/nn/EnsembleModel.h"

#include <cstdio>

namespace ompl_portfolio::cli
{
    void addEnsembleCommand(CLI::App &app)
    {
        struct Options
        {
            std::vector<std::string> models;
            std::string out;
        };
        auto o = std::make_shared<Options>();
        CLI::App *cmd = app.add_subcommand(
            "ensemble", "Combine regressors (e.g. one configuration trained with several seeds) into one model "
                        "file that predicts their mean log time");
        cmd->add_option("--models", o->models, "Member model files, comma-separated")->required()->delimiter(',');
        cmd->add_option("--out", o->out, "Ensemble model file to write")->required();
        cmd->callback(
            [o]
            {
                std::vector<std::string> texts;
                for (const std::string &path : o->models)
                    texts.push_back(readFile(path, "model"));
                const EnsembleModel ensemble = EnsembleModel::fromMembers(texts, o->models);
                ensemble.save(o->out);
                std::printf("wrote %s: mean of %zu models\n", o->out.c_str(), ensemble.size());
            });
    }
} // namespace ompl_portfolio::cli
