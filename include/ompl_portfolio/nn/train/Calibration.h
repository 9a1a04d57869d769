// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include "ompl_portfolio/nn/Applicability.h"
#include "ompl_portfolio/nn/train/Augmentation.h"

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace ompl_portfolio
{
    struct RuntimeDataset;
    struct DatasetSplit;
    class LabelDatabase;

    /// The record of a model trained on `dataset` with `split`: features of the training
    /// problems (ranges, mean, covariance), the threshold from the validation problems, the
    /// label range from the training problems and the dataset's timeout. Throws Error if a side
    /// of the split is empty.
    Applicability calibrateApplicability(const RuntimeDataset &dataset, const DatasetSplit &split,
                                         const std::string &stateSpace = "SE2");

    class RuntimePredictor;

    /// The examples an applicability record of a model trained with `augmentation` is
    /// calibrated on: its training examples (augmentedExamples) and the validation problems with
    /// the same augmentation's copies, so a scene like those the model was trained on (a sensed
    /// scene, for Augmentation::Sensed) is inside. The split's test side is left out. For
    /// Augmentation::None, `dataset` and `split` without the test side.
    AugmentedExamples calibrationExamples(const RuntimeDataset &dataset, const DatasetSplit &split,
                                          Augmentation augmentation);

    /// The margins chooseSwitchMargin() tries (the last, infinity, never switches).
    const std::vector<double> &switchMarginCandidates();

    /// Resamples, their seed and the confidence chooseSwitchMargin() needs to switch at all.
    inline constexpr std::size_t kSwitchResamples = 1000;
    inline constexpr std::uint64_t kSwitchSeed = 1;
    inline constexpr double kSwitchConfidence = 0.95;

    /// Sets `record`'s preferred planner (the training split's single best), every planner's
    /// unsolved-run fraction on the training split, and its switch margin, chosen on the
    /// validation split. Each of switchMarginCandidates() picks a planner per validation problem
    /// as the PortfolioPlanner would (clamped, then Applicability::rankingScores(); a prediction
    /// the record calls absurd counts as the preferred planner) and is scored by the sum of the picks' mean times. A margin is eligible if its
    /// total is below never switching in at least kSwitchConfidence of kSwitchResamples paired
    /// bootstrap resamples of the validation problems (a few lucky problems do not make a
    /// model trustworthy); of those, the lowest total wins, a larger margin when within 1 % of
    /// it. None eligible: "never". The prediction cost is the same for every margin, so it does
    /// not enter.
    void chooseSwitchMargin(const RuntimePredictor &predictor, const RuntimeDataset &dataset,
                            const DatasetSplit &split, Applicability &record);

    /// What calibrateModel() did.
    struct Calibration
    {
        /// The model document with its new `applicability` section.
        std::string modelText;
        Applicability record;
        /// Held-out (test split) problems, and how many of them the record puts outside: for the
        /// report only, the threshold is chosen on the validation split.
        std::size_t testProblems{0}, testOutside{0};
    };

    /// Adds an applicability record to a trained model (any kind) without touching its weights:
    /// reloads the model's training data from `db` (its planners; the data fingerprint must match
    /// the model's training record), re-makes the model's split (its seed and fractions) and
    /// calibrates on it: calibrateApplicability() on calibrationExamples() of the model's
    /// `training.augment` (none if absent), then chooseSwitchMargin() on the problems as they are. An empty `stateSpace` is the training problems' own (stateSpaceName()).
    /// Throws Error naming the model or the database.
    Calibration calibrateModel(const std::string &modelText, const std::string &origin,
                               const LabelDatabase &db, const std::string &stateSpace = "");
} // namespace ompl_portfolio
