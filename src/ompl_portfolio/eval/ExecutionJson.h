// SPDX-License-Identifier: BSD-3-Clause
// Private: the evaluation document's execution members (nlohmann is not part of the public API).
#pragma once

#include "ompl_portfolio/eval/ExecutionResults.h"

#include <nlohmann/json.hpp>

namespace ompl_portfolio
{
    /// {method: {wall_s, cpu_s, solved_fraction, par10_s, runs, solved_runs, labelled_s}}.
    nlohmann::ordered_json executionJson(const ExecutionResults &results);

    /// {directory, database, command, time_limit_s, runs_per_problem, problems, ...}.
    nlohmann::ordered_json executionSetupJson(const ExecutionResults &results);
} // namespace ompl_portfolio
