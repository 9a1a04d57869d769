// SPDX-License-Identifier: BSD-3-Clause
#include "Commands.h"

#include "ompl_portfolio/core/Error.h"
#include "ompl_portfolio/core/Plugin.h"

#include <cstdio>

int main(int argc, char **argv)
{
    CLI::App app{"ompl_portfolio: learned per-problem planner selection for OMPL"};
    app.require_subcommand(1);
    // Loaded while parsing, before any command runs, so their planners and scene providers
    // can be named on the command line.
    app.add_option("--plugin", "Load a plugin (shared library) that registers planners or scene providers")
        ->each([](const std::string &path) { ompl_portfolio::loadPlugin(path); })
        ->type_name("PATH");
    ompl_portfolio::cli::addGenerateCommand(app);
    ompl_portfolio::cli::addLabelCommand(app);
    ompl_portfolio::cli::addMergeCommand(app);
    ompl_portfolio::cli::addCheckCommand(app);
    ompl_portfolio::cli::addInfoCommand(app);
    ompl_portfolio::cli::addTrainCommand(app);
    ompl_portfolio::cli::addPredictCommand(app);
    ompl_portfolio::cli::addBenchmarkCommand(app);
    ompl_portfolio::cli::addExportMeshesCommand(app);
    ompl_portfolio::cli::addEvaluateCommand(app);
    ompl_portfolio::cli::addExplainCommand(app);
    ompl_portfolio::cli::addEnsembleCommand(app);
    ompl_portfolio::cli::addCalibrateCommand(app);
    try
    {
        app.parse(argc, argv);
    }
    catch (const CLI::ParseError &e)
    {
        // --help and friends are "errors" with exit code 0; real usage errors get the one-line rule.
        if (e.get_exit_code() == 0)
            return app.exit(e);
        std::fprintf(stderr, "ompl_portfolio: error: %s (see --help)\n", e.what());
        return 1;
    }
    catch (const ompl_portfolio::Error &e)
    {
        std::fprintf(stderr, "ompl_portfolio: error: %s\n", e.what());
        return 1;
    }
    catch (const std::exception &e)
    {
        std::fprintf(stderr, "ompl_portfolio: internal error: %s\n", e.what());
        return 2;
    }
    return 0;
}
