// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include "ompl_portfolio/dataset/RuntimeDataset.h"

#include <string>

namespace ompl_portfolio
{
    /// Extra training examples made from the training problems.
    enum class Augmentation
    {
        None,
        /// nav2d only: the three mirror images of every training problem (problems/Nav2dMirror.h)
        /// with the problem's labels, which a mirror leaves unchanged.
        Mirror,
        /// Any family: every training problem once more as a simulated depth camera shows it
        /// (senseProblem + withSensedObstacles, problems/SensedProblem.h, default sensing), with
        /// its labels: the runtimes are the true geometry's, only what the model sees changes.
        Sensed,
        /// nav2d: Mirror's three images and Sensed's copy of every training problem.
        MirrorAndSensed
    };

    /// "none", "mirror", "sensed" or "mirror+sensed".
    const char *toString(Augmentation augmentation);
    /// The augmentation named `name`; throws Error listing the known names otherwise.
    Augmentation augmentationFromString(const std::string &name);

    /// The examples a trainer fits: `dataset` and `split` as they are for Augmentation::None;
    /// otherwise the dataset with the augmentation's copies of every problem of split.train
    /// appended (same labels, same fingerprint: the labels are the database's) and split.train
    /// extended by their indices. Validation and test problems are never mirrored, and every original index
    /// keeps its problem, so the validation and test sides are unchanged. Throws Error naming the
    /// problem and its family if a mirror is asked of a training problem that is not a nav2d problem.
    struct AugmentedExamples
    {
        RuntimeDataset dataset;
        DatasetSplit split;
    };
    AugmentedExamples augmentedExamples(const RuntimeDataset &dataset, const DatasetSplit &split,
                                        Augmentation augmentation);
} // namespace ompl_portfolio
