// SPDX-License-Identifier: BSD-3-Clause
#include "Commands.h"

#include "ompl_portfolio/core/Error.h"
#include "ompl_portfolio/core/Strings.h"
#include "ompl_portfolio/label/ProblemProbe.h"
#include "ompl_portfolio/problems/ArmGenerator.h"
#include "ompl_portfolio/planning/PlannerRegistry.h"
#include "ompl_portfolio/problems/ProblemFamily.h"
#include "ompl_portfolio/problems/ProblemFile.h"

#include <cstdio>
#include <map>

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
            std::vector<std::string> generatorOptions;
            std::vector<std::string> probePlanners;
            double probeSeconds{10.0};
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
        cmd->add_option("--option", options->generatorOptions,
                        "Generator option KEY=VALUE of the family, repeatable (arm: robots=fetch,panda, "
                        "scenes=" + joined(armSceneFamilies(), ",") + ", ik_fraction=0.5)");
        CLI::Option *probe =
            cmd->add_option("--probe-planners", options->probePlanners,
                            "Keep only problems one of these planners (or a portfolio name: paper, arm) "
                            "solves in one run within --probe-time; reports the fraction discarded per "
                            "scene family")
                ->delimiter(',');
        cmd->add_option("--probe-time", options->probeSeconds, "Time limit of a probe run (s)")
            ->capture_default_str()
            ->needs(probe)
            ->check(CLI::PositiveNumber);
        cmd->callback(
            [options]
            {
                const ProblemFamily family = problemFamilies().get(options->family);
                if (!family.generate)
                    throw Error("problem family '" + options->family + "' has no generator");
                auto generate = family.generate;
                if (!options->generatorOptions.empty())
                {
                    if (!family.configure)
                        throw Error("problem family '" + options->family + "' takes no --option");
                    std::vector<std::pair<std::string, std::string>> pairs;
                    for (const std::string &option : options->generatorOptions)
                    {
                        const std::size_t equals = option.find('=');
                        if (equals == std::string::npos || equals == 0)
                            throw Error("--option must be KEY=VALUE, got '" + option + "'");
                        pairs.emplace_back(option.substr(0, equals), option.substr(equals + 1));
                    }
                    generate = family.configure(pairs);
                }
                const std::vector<std::string> probePlanners = expandPortfolioNames(options->probePlanners);
                std::vector<ProblemPtr> problems;
                problems.reserve(options->count);
                std::map<std::string, ProbeTally> tallies;
                for (std::uint64_t i = 0; i < options->count; ++i)
                {
                    ProblemPtr problem = generate(options->seed, options->first + i);
                    if (!probePlanners.empty())
                    {
                        ProbeTally &tally = tallies[probeGroupOf(*problem)];
                        if (!probeProblem(*problem, probePlanners, options->probeSeconds).solved)
                        {
                            ++tally.discarded;
                            continue;
                        }
                        ++tally.kept;
                    }
                    problems.push_back(std::move(problem));
                }
                writeProblemFile(options->out, problems);
                if (!probePlanners.empty())
                    std::printf("probe (%s, %g s per run), discarded per scene family:\n%s",
                                joined(probePlanners, ",").c_str(), options->probeSeconds,
                                formatProbeTallies(tallies).c_str());
                std::printf("wrote %zu %s problems (seed %llu) to %s\n", problems.size(),
                            options->family.c_str(), static_cast<unsigned long long>(options->seed),
                            options->out.c_str());
            });
    }
} // namespace ompl_portfolio::cli
