// SPDX-License-Identifier: BSD-3-Clause
#include "Commands.h"

#include "ompl_portfolio/label/DatasetSummary.h"

#include <cstdio>

namespace ompl_portfolio::cli
{
    void addInfoCommand(CLI::App &app)
    {
        struct Options
        {
            std::string db;
            bool json{false};
        };
        auto o = std::make_shared<Options>();
        CLI::App *cmd = app.add_subcommand("info", "Summarise a label database");
        cmd->add_option("db", o->db, "Label database")->required();
        cmd->add_flag("--json", o->json, "Print one JSON object");
        cmd->callback(
            [o]
            {
                const LabelDatabase db(o->db, LabelDatabase::Mode::ReadOnly);
                const DatasetSummary s = summarize(db);
                if (o->json)
                {
                    std::printf("%s\n", toJson(s).c_str());
                    return;
                }
                std::printf(
                    "%s: %zu problems (%zu labelled), %zu runs, timeout %.3g s, min %d runs per problem and "
                    "planner\n",
                    o->db.c_str(), s.problems, s.labelledProblems, s.runs, s.timeoutSeconds,
                    s.minRunsPerProblemPlanner);
                const std::size_t solved = s.comparedProblems - s.unsolvedProblems;
                std::printf("%-12s %8s %10s %12s\n", "planner", "wins", "solved%", "total_s");
                for (const auto &name : s.planners)
                    std::printf("%-12s %8zu %9.1f%% %12.3f\n", name.c_str(), s.winners.at(name),
                                100.0 * s.solvedRunFraction.at(name), s.totalSeconds.at(name));
                std::printf(
                    "unsolved problems: %zu; over the %zu solved: SBS %s %.3f s, VBS %.3f s, SBS/VBS %.3f\n",
                    s.unsolvedProblems, solved, s.sbs.c_str(), s.sbsTotalSeconds, s.vbsTotalSeconds,
                    s.vbsTotalSeconds > 0 ? s.sbsTotalSeconds / s.vbsTotalSeconds : 0.0);
            });
    }
} // namespace ompl_portfolio::cli
