// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_portfolio/label/ProblemProbe.h"

#include "ompl_portfolio/core/Error.h"
#include "ompl_portfolio/label/RuntimeLabeller.h"
#include "ompl_portfolio/planning/PlannerRegistry.h"

#include <nlohmann/json.hpp>
#include <ompl/util/Console.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace ompl_portfolio
{
    ProbeOutcome probeProblem(const Problem &problem, const std::vector<std::string> &planners,
                              double timeoutSeconds)
    {
        if (!(timeoutSeconds > 0.0) || !std::isfinite(timeoutSeconds))
            throw Error("probe: the time limit must be a positive number of seconds");
        if (planners.empty())
            throw Error("probe: no planners");
        for (const std::string &name : planners)
            plannerFactories().get(name); // unknown names throw before any run
        // The probe's runs are not the user's business; warnings and errors still show.
        const auto level = ompl::msg::getLogLevel();
        ompl::msg::setLogLevel(std::max(level, ompl::msg::LOG_WARN));
        struct RestoreLevel
        {
            ompl::msg::LogLevel level;
            ~RestoreLevel() { ompl::msg::setLogLevel(level); }
        } restore{level};
        for (const std::string &name : planners)
        {
            const RunRecord run = executeRun(problem, name, 0, timeoutSeconds);
            if (run.status == RunStatus::Exact)
                return ProbeOutcome{true, name, run.wallSeconds};
            if (run.status == RunStatus::InvalidStart || run.status == RunStatus::InvalidGoal)
                break; // no planner can solve it
        }
        return {};
    }

    std::string probeGroupOf(const Problem &problem)
    {
        const auto line = nlohmann::json::parse(problem.toJsonLine());
        const auto generator = line.find("generator");
        if (generator != line.end() && generator->is_object())
        {
            const auto scene = generator->find("scene");
            if (scene != generator->end() && scene->is_string())
                return scene->get<std::string>();
        }
        return problem.family();
    }

    std::string formatProbeTallies(const std::map<std::string, ProbeTally> &tallies)
    {
        std::string out;
        for (const auto &[group, tally] : tallies)
        {
            char line[256];
            std::snprintf(line, sizeof line, "%s: kept %zu, discarded %zu (%.1f %%)\n", group.c_str(),
                          tally.kept, tally.discarded, 100.0 * tally.discardedFraction());
            out += line;
        }
        return out;
    }
} // namespace ompl_portfolio
