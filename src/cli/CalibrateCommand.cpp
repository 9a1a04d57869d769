// SPDX-License-Identifier: BSD-3-Clause
#include "Commands.h"

#include "ompl_portfolio/core/FileIO.h"
#include "ompl_portfolio/core/Strings.h"
#include "ompl_portfolio/dataset/LabelDatabase.h"
#include "ompl_portfolio/nn/train/Calibration.h"

#include <cstdio>

namespace ompl_portfolio::cli
{
    void addCalibrateCommand(CLI::App &app)
    {
        struct Options
        {
            std::string model, db, out, stateSpace;
        };
        auto o = std::make_shared<Options>();
        CLI::App *cmd = app.add_subcommand(
            "calibrate", "Add an applicability record to a trained model (what it was trained on, so the "
                         "PortfolioPlanner falls back on problems unlike it); the weights are not changed");
        cmd->add_option("model", o->model, "Model file (any kind)")->required();
        cmd->add_option("--db", o->db, "The label database the model was trained on")->required();
        cmd->add_option("--out", o->out, "Model file to write (default: MODEL itself)");
        cmd->add_option("--state-space", o->stateSpace,
                        "State space the labels were made in (default: the training problems' own)")
            ->check(CLI::IsMember({"SE2", "SE3", "JointGroup"}));
        cmd->callback(
            [o]
            {
                const LabelDatabase db(o->db, LabelDatabase::Mode::ReadOnly);
                const Calibration c =
                    calibrateModel(readFile(o->model, "model"), o->model, db, o->stateSpace);
                const std::string out = o->out.empty() ? o->model : o->out;
                writeFileAtomically(out, c.modelText, "model");
                std::printf(
                    "wrote %s: %s %s scenes, %zu hand-made features (train %zu, validation %zu problems), "
                    "Mahalanobis threshold %.4g, labels %.4g .. %.4g s; %zu of %zu test problems outside\n",
                    out.c_str(), joined(c.record.sceneKinds, "+").c_str(), c.record.stateSpace.c_str(),
                    c.record.featureNames.size(), c.record.trainProblems, c.record.validationProblems,
                    c.record.distanceThreshold, c.record.labelMinSeconds, c.record.labelMaxSeconds,
                    c.testOutside, c.testProblems);
                std::printf("switch margin %s (prefer %s unless another planner is predicted more than that "
                            "many times faster); validation totals (share of resamples beating never):",
                            switchMarginText(c.record.switchMargin).c_str(), c.record.preferredPlanner.c_str());
                for (std::size_t i = 0; i < c.record.switchMarginsTried.size(); ++i)
                    std::printf(" %s: %.4g s (%.2f)%s", switchMarginText(c.record.switchMarginsTried[i]).c_str(),
                                c.record.switchMarginTotals[i], c.record.switchMarginConfidence[i],
                                i + 1 < c.record.switchMarginsTried.size() ? "," : "\n");
            });
    }
} // namespace ompl_portfolio::cli
