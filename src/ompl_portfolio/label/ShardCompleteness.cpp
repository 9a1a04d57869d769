// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_portfolio/label/ShardCompleteness.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <map>
#include <set>
#include <tuple>

namespace ompl_portfolio
{
    namespace
    {
        std::string describe(const RunKey &key)
        {
            return "problem '" + key.problemId + "' planner " + key.planner + " run " +
                   std::to_string(key.runIndex);
        }

        // The lines a summary shows of a long list; the counts are always whole.
        constexpr std::size_t kShownInSummary = 3;
        constexpr std::size_t kListedInJson = 100;
    } // namespace

    ShardCompleteness checkShardCompleteness(const std::vector<ProblemRecord> &problems,
                                             const LabelDatabase &db, const LabelOptions &options)
    {
        validate(options);
        ShardCompleteness result;
        result.shardIndex = options.shardIndex;
        result.shardCount = options.shardCount;
        const std::string shardName =
            std::to_string(options.shardIndex) + "/" + std::to_string(options.shardCount);

        // The shard's problems, in problem-file order, and their lines.
        std::vector<const ProblemRecord *> shard;
        std::map<std::string, const ProblemRecord *> byId;
        for (const ProblemRecord &record : problems)
            if (inShard(record.problem->id(), options.shardIndex, options.shardCount))
            {
                shard.push_back(&record);
                byId[record.problem->id()] = &record;
            }
        result.problems = shard.size();

        std::set<std::string> stored;
        for (const ProblemRecord &record : db.problems())
        {
            const auto it = byId.find(record.problem->id());
            if (it == byId.end())
                result.mismatches.push_back("problem '" + record.problem->id() + "' is not in shard " +
                                            shardName + " of the problem file");
            else if (record.line != it->second->line)
                result.mismatches.push_back("problem '" + record.problem->id() +
                                            "' is stored with another definition than the problem file's");
            else
                stored.insert(record.problem->id());
        }
        result.storedProblems = stored.size();

        const std::vector<RunRecord> runs = db.runs();
        if (!runs.empty())
        {
            const auto timeout = db.meta("timeout_s");
            if (!timeout)
                result.mismatches.push_back("no timeout recorded (meta 'timeout_s')");
            else if (std::abs(std::stod(*timeout) - options.timeoutSeconds) > 1e-9)
                result.mismatches.push_back("labelled with --timeout " + *timeout + ", not " +
                                            std::to_string(options.timeoutSeconds));
            const auto rule = db.meta("censor_after");
            if (rule && *rule != std::to_string(options.censorAfter))
                result.mismatches.push_back("labelled with --censor-after " + *rule + ", not " +
                                            std::to_string(options.censorAfter));
        }

        const std::set<std::string> plannerNames(options.planners.begin(), options.planners.end());
        std::set<std::tuple<std::string, std::string, int>> present;
        for (const RunRecord &run : runs)
        {
            const RunKey key{run.problemId, run.planner, run.runIndex};
            if (!stored.count(run.problemId))
            {
                if (!byId.count(run.problemId))
                    continue; // the foreign problem is reported once, above
                result.mismatches.push_back(describe(key) + " is stored but its problem is not");
            }
            else if (!plannerNames.count(run.planner))
                result.mismatches.push_back(describe(key) + " is of a planner not listed in --planners");
            else if (run.runIndex < 0 || run.runIndex >= options.runs)
                result.mismatches.push_back(describe(key) + " is outside --runs " +
                                            std::to_string(options.runs));
            else if (run.seed != runSeed(run.problemId, run.planner, run.runIndex))
                result.mismatches.push_back(
                    describe(key) + " has seed " + std::to_string(run.seed) + ", not " +
                    std::to_string(runSeed(run.problemId, run.planner, run.runIndex)));
            else if (std::abs(run.timeoutSeconds - options.timeoutSeconds) > 1e-9)
                result.mismatches.push_back(describe(key) + " ran with timeout " +
                                            std::to_string(run.timeoutSeconds) + " s");
            else
                present.insert({run.problemId, run.planner, run.runIndex});
        }

        for (const ProblemRecord *record : shard)
            for (const std::string &planner : options.planners)
                for (int r = 0; r < options.runs; ++r)
                {
                    ++result.expectedRuns;
                    if (present.count({record->problem->id(), planner, r}))
                        ++result.presentRuns;
                    else
                        result.missing.push_back({record->problem->id(), planner, r});
                }
        return result;
    }

    std::string ShardCompleteness::summary() const
    {
        std::string text = "shard " + std::to_string(shardIndex) + "/" + std::to_string(shardCount);
        if (complete())
            return text + " complete: " + std::to_string(problems) + " problems, " +
                   std::to_string(presentRuns) + " runs";
        text += " incomplete: " + std::to_string(missing.size()) + " of " + std::to_string(expectedRuns) +
                " runs missing, " + std::to_string(problems - storedProblems) + " of " +
                std::to_string(problems) + " problems not stored";
        if (!missing.empty())
        {
            text += " (first missing: ";
            for (std::size_t i = 0; i < missing.size() && i < kShownInSummary; ++i)
                text += (i ? "; " : "") + describe(missing[i]);
            text += ")";
        }
        if (!mismatches.empty())
        {
            text += "; " + std::to_string(mismatches.size()) + " unlike the command: ";
            for (std::size_t i = 0; i < mismatches.size() && i < kShownInSummary; ++i)
                text += (i ? "; " : "") + mismatches[i];
            if (mismatches.size() > kShownInSummary)
                text += "; ...";
        }
        return text;
    }

    std::string ShardCompleteness::toJson() const
    {
        nlohmann::ordered_json j;
        j["shard"] = std::to_string(shardIndex) + "/" + std::to_string(shardCount);
        j["complete"] = complete();
        j["problems"] = problems;
        j["stored_problems"] = storedProblems;
        j["expected_runs"] = expectedRuns;
        j["present_runs"] = presentRuns;
        j["missing_runs"] = missing.size();
        nlohmann::ordered_json listed = nlohmann::ordered_json::array();
        for (std::size_t i = 0; i < missing.size() && i < kListedInJson; ++i)
            listed.push_back({{"problem", missing[i].problemId},
                              {"planner", missing[i].planner},
                              {"run_index", missing[i].runIndex}});
        j["first_missing"] = listed;
        j["mismatches"] = mismatches.size();
        nlohmann::ordered_json lines = nlohmann::ordered_json::array();
        for (std::size_t i = 0; i < mismatches.size() && i < kListedInJson; ++i)
            lines.push_back(mismatches[i]);
        j["first_mismatches"] = lines;
        return j.dump();
    }
} // namespace ompl_portfolio
