// SPDX-License-Identifier: BSD-3-Clause
#include "Commands.h"

#include "ompl_portfolio/core/Error.h"
#include "ompl_portfolio/core/Strings.h"
#include "ompl_portfolio/problems/ProblemFamily.h"
#include "ompl_portfolio/problems/ProblemFile.h"

#include <cstdio>

namespace ompl_portfolio::cli
{
    void addGenerateCommand(CLI::App &app)
    {
        struct Options
        {
            std::string family{"nav2d"};
            std::uint64_t count{0};
            std::uint64_t seed{1};
            std::uint64_t first{0};
            std::string out;
        };
        auto options = std::make_shared<Options>();
        CLI::App *cmd = app.add_subcommand("generate", "Generate a seeded set of problems as JSON Lines");
        cmd->add_option("--family", options->family, "Problem family (" + joined(problemFamilies().names()) + ")")->capture_default_str();
        cmd->add_option("--count", options->count, "Number of problems")
            ->required()
            ->check(CLI::PositiveNumber);
        cmd->add_option("--seed", options->seed, "Seed; the same seed gives byte-identical problems")
            ->capture_default_str();
        cmd->add_option("--first", options->first, "Index of the first problem (to extend a set)")
            ->capture_default_str();
        cmd->add_option("--out", options->out, "Output file (.jsonl)")->required();
        cmd->callback(
            [options]
            {
                const ProblemFamily family = problemFamilies().get(options->family);
                if (!family.generate)
                    throw Error("problem family '" + options->family + "' has no generator");
                std::vector<ProblemPtr> problems;
                problems.reserve(options->count);
                for (std::uint64_t i = 0; i < options->count; ++i)
                    problems.push_back(family.generate(options->seed, options->first + i));
                writeProblemFile(options->out, problems);
                std::printf("wrote %zu %s problems (seed %llu) to %s\n", problems.size(),
                            options->family.c_str(), static_cast<unsigned long long>(options->seed),
                            options->out.c_str());
            });
    }
} // namespace ompl_portfolio::cli
