// SPDX-License-Identifier: BSD-3-Clause
#include "Commands.h"

#include "ompl_portfolio/core/FileIO.h"
#include "ompl_portfolio/dataset/DatasetSummary.h"
#include "ompl_portfolio/dataset/RuntimeDataset.h"
#include "ompl_portfolio/planning/PlannerRegistry.h"

#include <algorithm>
#include <cstdio>

namespace ompl_portfolio::cli
{
    void addInfoCommand(CLI::App &app)
    {
        struct Options
        {
            std::string db;
            bool json{false};
            std::string exportSplit, out;
            std::uint64_t splitSeed{kDefaultSplitSeed};
            double testFraction{kDefaultTestFraction}, validationFraction{kDefaultValidationFraction};
        };
        auto o = std::make_shared<Options>();
        CLI::App *cmd = app.add_subcommand("info", "Summarise a label database");
        cmd->add_option("db", o->db, "Label database")->required();
        cmd->add_flag("--json", o->json, "Print one JSON object");
        CLI::Option *exportSplit =
            cmd->add_option("--export-split", o->exportSplit,
                            "Write the problems of one side of the training split (train, validation or "
                            "test) as a problem file, e.g. the held-out problems for a benchmark")
                ->check(CLI::IsMember({"train", "validation", "test"}));
        cmd->add_option("--split-seed", o->splitSeed, "Split seed of --export-split (as in train/evaluate)")
            ->capture_default_str()
            ->needs(exportSplit);
        cmd->add_option("--test-fraction", o->testFraction, "Test fraction of --export-split")
            ->capture_default_str()
            ->needs(exportSplit);
        cmd->add_option("--validation-fraction", o->validationFraction,
                        "Validation fraction (of the rest) of --export-split")
            ->capture_default_str()
            ->needs(exportSplit);
        CLI::Option *out = cmd->add_option("--out", o->out, "Problem file written by --export-split");
        exportSplit->needs(out);
        out->needs(exportSplit);
        cmd->callback(
            [o]
            {
                const LabelDatabase db(o->db, LabelDatabase::Mode::ReadOnly);
                if (!o->exportSplit.empty())
                {
                    const std::vector<ProblemRecord> records =
                        splitProblems(db, o->splitSeed, splitPartNamed(o->exportSplit), o->testFraction,
                                      o->validationFraction);
                    std::string text;
                    for (const ProblemRecord &record : records)
                        text += record.line + '\n';
                    writeFileAtomically(o->out, text, "problem file");
                    std::printf(
                        "%s: wrote the %zu %s problems of split seed %llu (test fraction %g, validation "
                        "fraction %g) to %s\n",
                        o->db.c_str(), records.size(), o->exportSplit.c_str(),
                        static_cast<unsigned long long>(o->splitSeed), o->testFraction, o->validationFraction,
                        o->out.c_str());
                    return;
                }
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
                std::printf("unsolved problems: %zu; over the %zu solved: SBS %s %.3f s, oracle %.3f s, "
                            "SBS/oracle %.3f\n",
                            s.unsolvedProblems, solved, s.sbs.c_str(), s.sbsTotalSeconds, s.oracleTotalSeconds,
                            s.oracleTotalSeconds > 0 ? s.sbsTotalSeconds / s.oracleTotalSeconds : 0.0);
                for (const auto &[scene, f] : s.sceneFamilies)
                {
                    std::string winners;
                    for (const auto &[name, count] : f.winners)
                        winners += (winners.empty() ? "" : ", ") + name + " " + std::to_string(count);
                    std::printf("scene family %-16s %4zu compared, %zu unsolved, SBS %s (SBS/oracle %.3f); wins: %s\n",
                                scene.c_str(), f.comparedProblems, f.unsolvedProblems,
                                f.sbs().empty() ? "-" : f.sbs().c_str(), f.sbsOracleRatio(), winners.c_str());
                }
                // What a user gets without choosing a planner, per family (one problem each).
                std::vector<std::string> families;
                for (const ProblemRecord &record : db.problems())
                {
                    const std::string &family = record.problem->family();
                    if (std::find(families.begin(), families.end(), family) != families.end())
                        continue;
                    families.push_back(family);
                    std::printf("OMPL's own choice (SelfConfig::getDefaultPlanner) for family %s: %s\n",
                                family.c_str(), omplDefaultPlannerName(record.problem->planningContext().pdef).c_str());
                }
            });
    }
} // namespace ompl_portfolio::cli
