// SPDX-License-Identifier: BSD-3-Clause
#include "Commands.h"

#include "ompl_portfolio/core/Error.h"
#include "ompl_portfolio/label/ShardCompleteness.h"
#include "ompl_portfolio/planning/PlannerRegistry.h"

#include <cstdio>

namespace ompl_portfolio::cli
{
    void addCheckCommand(CLI::App &app)
    {
        struct Options
        {
            std::string problems, db, shard{"1/1"}, progress;
            std::vector<std::string> planners = defaultPortfolio();
            LabelOptions label;
            bool json{false};
        };
        auto o = std::make_shared<Options>();
        CLI::App *cmd = app.add_subcommand(
            "check",
            "Check that a label database holds every run of a label command and nothing else (takes the "
            "label command's options; exit 0 if complete, 1 with what is missing)");
        cmd->add_option("--problems", o->problems, "Problem file (.jsonl) the database was labelled from")
            ->required();
        cmd->add_option("--db", o->db, "Label database to check (read only)")->required();
        cmd->add_option("--planners", o->planners, "Comma-separated planner names")
            ->delimiter(',')
            ->capture_default_str();
        cmd->add_option("--runs", o->label.runs, "Runs per problem and planner")->capture_default_str();
        cmd->add_option("--timeout", o->label.timeoutSeconds, "Wall-clock limit per run (s)")
            ->capture_default_str();
        cmd->add_option("--shard", o->shard, "Share I of N (1-based) the database should hold, e.g. 3/8")
            ->capture_default_str();
        cmd->add_option("--censor-after", o->label.censorAfter, "Budget rule the database was labelled with")
            ->capture_default_str();
        // Accepted and ignored, so a label command line is checked by changing its first word.
        cmd->add_option("--jobs", o->label.jobs, "Ignored (label's option)");
        cmd->add_option("--progress", o->progress, "Ignored (label's option)");
        cmd->add_flag("--json", o->json, "Print one JSON object (the exit code is the same)");
        cmd->callback(
            [o]
            {
                LabelOptions options = o->label;
                options.planners = expandPortfolioNames(o->planners);
                parseShardOption(o->shard, options);
                options.jobs = 0;
                validate(options); // a bad option is named before a missing file
                const auto problems = readProblemFile(o->problems);
                const LabelDatabase db(o->db, LabelDatabase::Mode::ReadOnly);
                const ShardCompleteness result = checkShardCompleteness(problems, db, options);
                if (o->json)
                    std::printf("%s\n", result.toJson().c_str());
                if (!result.complete())
                    throw Error(o->db + ": " + result.summary());
                if (!o->json)
                    std::printf("%s: %s\n", o->db.c_str(), result.summary().c_str());
            });
    }
} // namespace ompl_portfolio::cli
