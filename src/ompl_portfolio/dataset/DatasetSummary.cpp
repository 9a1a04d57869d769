// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_portfolio/dataset/DatasetSummary.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <limits>
#include <set>

namespace ompl_portfolio
{
    std::string sceneFamilyOfLine(const std::string &problemLine)
    {
        const auto j = nlohmann::json::parse(problemLine, nullptr, false);
        if (!j.is_object() || !j.contains("generator") || !j["generator"].is_object())
            return "";
        const auto &g = j["generator"];
        return g.contains("scene") && g["scene"].is_string() ? g["scene"].get<std::string>() : "";
    }

    std::string SceneFamilySummary::sbs() const
    {
        if (oracleTotalSeconds <= 0.0 || totalSeconds.empty())
            return "";
        return std::min_element(totalSeconds.begin(), totalSeconds.end(),
                                [](const auto &a, const auto &b) { return a.second < b.second; })
            ->first;
    }

    double SceneFamilySummary::sbsOracleRatio() const
    {
        const std::string best = sbs();
        return best.empty() ? 0.0 : totalSeconds.at(best) / oracleTotalSeconds;
    }

    DatasetSummary summarize(const LabelDatabase &db)
    {
        DatasetSummary s;
        s.problems = db.problemCount();
        s.runs = db.runCount();
        if (const auto timeout = db.meta("timeout_s"))
            s.timeoutSeconds = std::stod(*timeout);

        const auto statistics = db.statistics();
        std::set<std::string> plannerSet;
        std::map<std::string, std::map<std::string, PlannerStatistics>> byProblem;
        std::map<std::string, std::pair<long, long>> solvedRuns; // planner -> (solved, runs)
        for (const auto &[key, stats] : statistics)
        {
            plannerSet.insert(key.second);
            byProblem[key.first][key.second] = stats;
            solvedRuns[key.second].first += stats.solved;
            solvedRuns[key.second].second += stats.runs;
        }
        s.planners.assign(plannerSet.begin(), plannerSet.end());
        s.labelledProblems = byProblem.size();
        for (const auto &name : s.planners)
        {
            s.winners[name] = 0;
            s.totalSeconds[name] = 0.0;
            const auto &[solved, runs] = solvedRuns[name];
            s.solvedRunFraction[name] = runs ? static_cast<double>(solved) / static_cast<double>(runs) : 0.0;
        }

        std::map<std::string, std::string> sceneOf; // problem id -> scene family
        for (const ProblemRecord &record : db.problems())
            if (std::string scene = sceneFamilyOfLine(record.line); !scene.empty())
                sceneOf[record.problem->id()] = std::move(scene);

        int minRuns = std::numeric_limits<int>::max();
        for (const auto &[problem, perPlanner] : byProblem)
        {
            for (const auto &name : s.planners)
            {
                auto it = perPlanner.find(name);
                minRuns = std::min(minRuns, it == perPlanner.end() ? 0 : it->second.runs);
            }
            if (perPlanner.size() != s.planners.size())
                continue;
            ++s.comparedProblems;
            const auto scene = sceneOf.find(problem);
            SceneFamilySummary *family = scene == sceneOf.end() ? nullptr : &s.sceneFamilies[scene->second];
            if (family)
                ++family->comparedProblems;
            bool anySolved = false;
            for (const auto &[name, stats] : perPlanner)
                anySolved = anySolved || stats.solved > 0;
            if (!anySolved)
            {
                ++s.unsolvedProblems;
                if (family)
                    ++family->unsolvedProblems;
                continue;
            }
            // Ties go to the planner listed first (alphabetical), deterministically.
            const auto best = std::min_element(perPlanner.begin(), perPlanner.end(),
                                               [](const auto &a, const auto &b)
                                               { return a.second.meanSeconds < b.second.meanSeconds; });
            ++s.winners[best->first];
            s.oracleTotalSeconds += best->second.meanSeconds;
            for (const auto &[name, stats] : perPlanner)
                s.totalSeconds[name] += stats.meanSeconds;
            if (family)
            {
                ++family->winners[best->first];
                family->oracleTotalSeconds += best->second.meanSeconds;
                for (const auto &[name, stats] : perPlanner)
                    family->totalSeconds[name] += stats.meanSeconds;
            }
        }
        s.minRunsPerProblemPlanner = byProblem.empty() ? 0 : minRuns;
        if (!s.planners.empty())
        {
            const auto sbs =
                std::min_element(s.totalSeconds.begin(), s.totalSeconds.end(),
                                 [](const auto &a, const auto &b) { return a.second < b.second; });
            s.sbs = sbs->first;
            s.sbsTotalSeconds = sbs->second;
        }
        return s;
    }

    std::string toJson(const DatasetSummary &s)
    {
        nlohmann::ordered_json j;
        j["problems"] = s.problems;
        j["labelled_problems"] = s.labelledProblems;
        j["runs"] = s.runs;
        j["planners"] = s.planners;
        j["min_runs_per_problem_planner"] = s.minRunsPerProblemPlanner;
        j["winners"] = s.winners;
        j["compared_problems"] = s.comparedProblems;
        j["unsolved_problems"] = s.unsolvedProblems;
        j["sbs"] = s.sbs;
        j["sbs_total_s"] = s.sbsTotalSeconds;
        j["oracle_total_s"] = s.oracleTotalSeconds;
        j["sbs_oracle_ratio"] = s.oracleTotalSeconds > 0 ? s.sbsTotalSeconds / s.oracleTotalSeconds : 0.0;
        j["total_s"] = s.totalSeconds;
        j["solved_run_fraction"] = s.solvedRunFraction;
        j["timeout_s"] = s.timeoutSeconds;
        if (!s.sceneFamilies.empty())
        {
            nlohmann::ordered_json families = nlohmann::ordered_json::object();
            for (const auto &[name, f] : s.sceneFamilies)
                families[name] = {{"compared_problems", f.comparedProblems},
                                  {"unsolved_problems", f.unsolvedProblems},
                                  {"winners", f.winners},
                                  {"sbs", f.sbs()},
                                  {"sbs_oracle_ratio", f.sbsOracleRatio()}};
            j["scene_families"] = families;
        }
        return j.dump();
    }
} // namespace ompl_portfolio
