// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_portfolio/nn/train/Augmentation.h"

#include "ompl_portfolio/core/Error.h"
#include "ompl_portfolio/problems/Nav2dFamily.h"
#include "ompl_portfolio/problems/Nav2dMirror.h"

namespace ompl_portfolio
{
    const char *toString(Augmentation augmentation)
    {
        return augmentation == Augmentation::Mirror ? "mirror" : "none";
    }

    Augmentation augmentationFromString(const std::string &name)
    {
        if (name == "none")
            return Augmentation::None;
        if (name == "mirror")
            return Augmentation::Mirror;
        throw Error("unknown augmentation '" + name + "' (known: none, mirror)");
    }

    AugmentedExamples augmentedExamples(const RuntimeDataset &dataset, const DatasetSplit &split,
                                        Augmentation augmentation)
    {
        AugmentedExamples examples{dataset, split};
        if (augmentation == Augmentation::None)
            return examples;
        // Checked first, so a wrong family fails before any copy is made.
        for (std::size_t i : split.train)
        {
            const Problem &problem = *dataset.problems.at(i).problem;
            if (!asNav2d(problem))
                throw Error("augmentation 'mirror' needs nav2d problems; training problem '" + problem.id() +
                            "' is of family '" + problem.family() + "'");
        }
        examples.dataset.problems.reserve(dataset.problems.size() + kMirrors.size() * split.train.size());
        examples.split.train.reserve(split.train.size() * (1 + kMirrors.size()));
        for (std::size_t i : split.train)
        {
            const LabelledProblem &original = dataset.problems[i];
            for (Mirror mirror : kMirrors)
            {
                LabelledProblem image = original;
                image.problem = makeNav2dFamilyProblem(mirrored(*asNav2d(*original.problem), mirror));
                examples.split.train.push_back(examples.dataset.problems.size());
                examples.dataset.problems.push_back(std::move(image));
            }
        }
        return examples;
    }
} // namespace ompl_portfolio
