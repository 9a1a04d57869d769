// SPDX-License-Identifier: BSD-3-Clause
#include "Commands.h"

#include "ompl_portfolio/benchmark/BenchmarkExperiments.h"
#include "ompl_portfolio/core/FileIO.h"

#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>
#include <ompl/util/String.h>

#include <cstdio>
#include <filesystem>

namespace ompl_portfolio::cli
{
    void addBenchmarkCommand(CLI::App &app)
    {
        struct Options
        {
            std::string config, out;
            long long seed{-1};
            unsigned runCount{0};
            double timeLimit{0.0};
            bool verbose{false};
            bool plots{false};
            bool recordInvalid{false};
            bool noWarmUp{false};
            bool pairedSeeds{false};
        };
        auto o = std::make_shared<Options>();
        CLI::App *cmd = app.add_subcommand(
            "benchmark",
            "Run an OMPL.app-style .cfg benchmark with ompl::tools::Benchmark; writes OMPL logs, the "
            "ompl_benchmark_statistics database (for Planner Arena) and prints a summary");
        cmd->add_option("config", o->config, "Benchmark configuration (.cfg)")->required();
        cmd->add_option(
            "--out", o->out,
            "Output directory (default: the config's `output`, else <config dir>/<config name>.results); "
            "experiments whose log is already there are kept, so a stopped run resumes");
        cmd->add_option("--seed", o->seed, "Seed of OMPL's random number generators (default: OMPL's own)")
            ->check(CLI::Range(0LL, 4294967295LL)); // -1 is "not given" inside, never from the user
        cmd->add_option("--run-count", o->runCount, "Override the config's run_count")
            ->check(CLI::PositiveNumber);
        cmd->add_option("--time-limit", o->timeLimit, "Override the config's time_limit (seconds)")
            ->check(CLI::PositiveNumber);
        cmd->add_flag(
            "--plots", o->plots,
            "Also draw box plots of every run attribute into benchmark.pdf (ompl_benchmark_statistics -p)");
        cmd->add_flag(
            "--record-invalid", o->recordInvalid,
            "Run problems whose start or goal is invalid (in collision, outside the volume) and "
            "record them as unsolved, with a warning; by default they are an error before anything runs");
        cmd->add_flag(
            "--no-warm-up", o->noWarmUp,
            "Skip the discarded warm-up solve before each experiment's runs (then the first planner "
            "listed pays for cold caches in its first run)");
        cmd->add_flag(
            "--paired-seeds", o->pairedSeeds,
            "Start run j of every planner from the same seed (from --seed, default 1, the experiment "
            "and j; recorded as each run's `seed`), so planners are compared on the same random "
            "numbers where OMPL lets them be reseeded");
        cmd->add_flag("--verbose", o->verbose, "Show OMPL's informational messages");
        cmd->callback(
            [o]
            {
                // Must come before any OMPL object draws a random number.
                if (o->seed >= 0)
                    ompl::RNG::setSeed(static_cast<std::uint_fast32_t>(o->seed));
                ompl::msg::setLogLevel(o->verbose ? ompl::msg::LOG_INFO : ompl::msg::LOG_WARN);

                const BenchmarkConfig config = loadBenchmarkConfig(o->config);
                std::string out = o->out;
                if (out.empty())
                {
                    const std::filesystem::path cfg(o->config);
                    out = config.benchmark.output != config.directory && !config.benchmark.output.empty()
                              ? config.benchmark.output
                              : (cfg.parent_path() / (cfg.stem().string() + ".results")).string();
                }
                const std::vector<BenchmarkExperiment> experiments = experimentsOf(config);
                const std::vector<PlannerInstance> planners = plannerInstancesOf(config);
                BenchmarkLimits limits = limitsOf(config);
                if (o->runCount > 0)
                    limits.runCount = o->runCount;
                if (o->timeLimit > 0.0)
                    limits.timeLimitSeconds = o->timeLimit;
                if (o->recordInvalid)
                    limits.invalidProblems = InvalidProblems::RecordUnsolved;
                limits.warmUp = !o->noWarmUp;
                if (o->pairedSeeds)
                    limits.pairedSeed = static_cast<std::uint32_t>(o->seed >= 0 ? o->seed : 1);
                // Recorded beside the results, so a report of them (evaluate --execution) names it.
                std::string command = "ompl_portfolio benchmark " + o->config + " --out " + out;
                if (o->seed >= 0)
                    command += " --seed " + std::to_string(o->seed);
                if (o->runCount > 0)
                    command += " --run-count " + std::to_string(o->runCount);
                if (o->timeLimit > 0.0)
                    command += " --time-limit " + ompl::toString(o->timeLimit);
                if (o->recordInvalid)
                    command += " --record-invalid";
                if (o->noWarmUp)
                    command += " --no-warm-up";
                if (o->pairedSeeds)
                    command += " --paired-seeds";
                // Mistakes surface before anything is written.
                checkBenchmarkExperiments(
                    experiments, planners, limits,
                    [](const std::string &) {}); // runBenchmarks checks again, and prints the warnings
                std::error_code ec; // a directory that cannot be made fails the write below, naming it
                std::filesystem::create_directories(out, ec);
                writeFileAtomically((std::filesystem::path(out) / kBenchmarkCommandFile).string(),
                                    command + "\n", "benchmark command");
                std::printf("benchmark %s: %zu experiments x %zu planners x %u runs, %.3g s limit -> %s\n",
                            o->config.c_str(), experiments.size(), planners.size(), limits.runCount,
                            limits.timeLimitSeconds, out.c_str());
                std::fflush(stdout);
                const std::vector<std::string> logs = runBenchmarks(experiments, planners, limits, out,
                                                                    [](const std::string &message)
                                                                    {
                                                                        std::printf("%s\n", message.c_str());
                                                                        std::fflush(stdout);
                                                                    });
                const std::string database = (std::filesystem::path(out) / kBenchmarkDatabaseFile).string();
                writeStatisticsDatabase(logs, database);
                if (o->plots)
                    std::printf("plots: %s\n", writeStatisticsPlots(database).c_str());
                std::printf("\n%s\ndatabase: %s (open it in Planner Arena: scripts/plannerarena %s)\n",
                            summaryTable(summarizeStatisticsDatabase(database)).c_str(), database.c_str(),
                            database.c_str());
            });
    }
} // namespace ompl_portfolio::cli
