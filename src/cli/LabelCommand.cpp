// SPDX-License-Identifier: BSD-3-Clause
#include "Commands.h"

#include "ompl_portfolio/core/Error.h"
#include "ompl_portfolio/label/RuntimeLabeller.h"

#include <cstdio>
#include <cstdlib>

namespace ompl_portfolio::cli
{
    namespace
    {
        ProgressStyle parseProgress(const std::string &text)
        {
            if (text == "auto")
                return ProgressStyle::Automatic;
            if (text == "bar")
                return ProgressStyle::Bar;
            if (text == "lines")
                return ProgressStyle::Lines;
            if (text == "none")
                return ProgressStyle::None;
            throw Error("--progress must be auto, bar, lines or none, got '" + text + "'");
        }
    } // namespace

    void parseShardOption(const std::string &text, LabelOptions &options)
    {
        const auto slash = text.find('/');
        try
        {
            if (slash == std::string::npos)
                throw std::invalid_argument(text);
            std::size_t used = 0;
            options.shardIndex = std::stoi(text.substr(0, slash), &used);
            if (used != slash)
                throw std::invalid_argument(text);
            const std::string count = text.substr(slash + 1);
            options.shardCount = std::stoi(count, &used);
            if (used != count.size())
                throw std::invalid_argument(text);
        }
        catch (const std::logic_error &)
        {
            throw Error("--shard must be I/N (e.g. 2/8), got '" + text + "'");
        }
    }

    void addLabelCommand(CLI::App &app)
    {
        struct Options
        {
            std::string problems, db, shard{"1/1"}, progress{"auto"};
            std::vector<std::string> planners = defaultPortfolio();
            LabelOptions label;
        };
        auto o = std::make_shared<Options>();
        CLI::App *cmd = app.add_subcommand(
            "label",
            "Measure planner runtimes on problems into an SQLite database (resumable: rerun the same "
            "command after a kill)");
        cmd->add_option("--problems", o->problems, "Problem file (.jsonl)")->required();
        cmd->add_option("--db", o->db, "Label database (created if missing)")->required();
        cmd->add_option("--planners", o->planners, "Comma-separated planner names; a portfolio name (paper, arm) stands for its planners")
            ->delimiter(',')
            ->capture_default_str();
        cmd->add_option("--runs", o->label.runs, "Runs per problem and planner")->capture_default_str();
        cmd->add_option("--timeout", o->label.timeoutSeconds, "Wall-clock limit per run (s)")
            ->capture_default_str();
        cmd->add_option("--jobs", o->label.jobs, "Parallel worker processes (0: number of cores)")
            ->capture_default_str();
        cmd->add_option("--shard", o->shard, "Label only share I of N (1-based), e.g. 3/8")
            ->capture_default_str();
        cmd->add_option(
               "--censor-after", o->label.censorAfter,
               "Budget rule: after K consecutive timeouts, record the planner's remaining runs on that "
               "problem as censored timeouts (0: off)")
            ->capture_default_str();
        cmd->add_option("--progress", o->progress, "auto, bar, lines or none")->capture_default_str();
        cmd->callback(
            [o]
            {
                LabelOptions options = o->label;
                options.planners = expandPortfolioNames(o->planners);
                parseShardOption(o->shard, options);
                options.progress = parseProgress(o->progress);
                validate(options);
                const auto problems = readProblemFile(o->problems);
                const LabelReport r = labelProblems(problems, o->db, options);
                const double overhead =
                    r.executed ? (r.elapsedSeconds * r.jobs - r.solveSeconds) / r.executed : 0.0;
                std::printf("labelled %zu problems (shard %d/%d) into %s: %zu runs executed, %zu censored, "
                            "%zu killed, "
                            "%zu already present\n",
                            r.problems, options.shardIndex, options.shardCount, o->db.c_str(), r.executed,
                            r.censored, r.killed, r.alreadyDone);
                if (r.executed)
                    std::printf("elapsed %.2f s with %d jobs: %.1f runs/s, mean solve %.3f ms, labeller "
                                "overhead %.3f ms "
                                "per run (%.1f%% of mean solve)\n",
                                r.elapsedSeconds, r.jobs, r.executed / r.elapsedSeconds,
                                1e3 * r.solveSeconds / r.executed, 1e3 * overhead,
                                r.solveSeconds > 0 ? 100.0 * overhead * r.executed / r.solveSeconds : 0.0);
                if (r.interrupted)
                {
                    std::fprintf(stderr,
                                 "ompl_portfolio: interrupted; every recorded run is kept, rerun the same "
                                 "command to continue\n");
                    std::exit(130);
                }
            });
    }
} // namespace ompl_portfolio::cli
