// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <CLI/CLI.hpp>

namespace ompl_portfolio::cli
{
    // One function per subcommand: declares its options and the action that runs it.
    void addGenerateCommand(CLI::App &app);
    void addLabelCommand(CLI::App &app);
    void addMergeCommand(CLI::App &app);
    void addCheckCommand(CLI::App &app);
    void addInfoCommand(CLI::App &app);
    void addTrainCommand(CLI::App &app);
    void addPredictCommand(CLI::App &app);
    void addBenchmarkCommand(CLI::App &app);
    void addExportMeshesCommand(CLI::App &app);
    void addPictureCommand(CLI::App &app);
    void addEvaluateCommand(CLI::App &app);
    void addExplainCommand(CLI::App &app);
    void addEnsembleCommand(CLI::App &app);
    void addCalibrateCommand(CLI::App &app);
} // namespace ompl_portfolio::cli
