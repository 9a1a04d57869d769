// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_portfolio/nn/train/Augmentation.h"

#include "ompl_portfolio/core/Error.h"
#include "ompl_portfolio/problems/Nav2dFamily.h"
#include "ompl_portfolio/problems/Nav2dMirror.h"
#include "ompl_portfolio/problems/SensedProblem.h"

namespace ompl_portfolio
{
    namespace
    {
        bool mirrors(Augmentation a) { return a == Augmentation::Mirror || a == Augmentation::MirrorAndSensed; }
        bool senses(Augmentation a) { return a == Augmentation::Sensed || a == Augmentation::MirrorAndSensed; }
    } // namespace

    const char *toString(Augmentation augmentation)
    {
        switch (augmentation)
        {
        case Augmentation::Mirror:
            return "mirror";
        case Augmentation::Sensed:
            return "sensed";
        case Augmentation::MirrorAndSensed:
            return "mirror+sensed";
        case Augmentation::None:
            break;
        }
        return "none";
    }

    Augmentation augmentationFromString(const std::string &name)
    {
        for (Augmentation a : {Augmentation::None, Augmentation::Mirror, Augmentation::Sensed,
                               Augmentation::MirrorAndSensed})
            if (name == toString(a))
                return a;
        throw Error("unknown augmentation '" + name + "' (known: none, mirror, sensed, mirror+sensed)");
    }

    AugmentedExamples augmentedExamples(const RuntimeDataset &dataset, const DatasetSplit &split,
                                        Augmentation augmentation)
    {
        AugmentedExamples examples{dataset, split};
        if (augmentation == Augmentation::None)
            return examples;
        // Checked first, so a wrong family fails before any copy is made.
        if (mirrors(augmentation))
            for (std::size_t i : split.train)
            {
                const Problem &problem = *dataset.problems.at(i).problem;
                if (!asNav2d(problem))
                    throw Error(std::string("augmentation '") + toString(augmentation) +
                                "' needs nav2d problems; training problem '" + problem.id() +
                                "' is of family '" + problem.family() + "'");
            }
        const std::size_t copies = (mirrors(augmentation) ? kMirrors.size() : 0) + (senses(augmentation) ? 1 : 0);
        examples.dataset.problems.reserve(dataset.problems.size() + copies * split.train.size());
        examples.split.train.reserve(split.train.size() * (1 + copies));
        const auto add = [&](LabelledProblem example)
        {
            examples.split.train.push_back(examples.dataset.problems.size());
            examples.dataset.problems.push_back(std::move(example));
        };
        for (std::size_t i : split.train)
        {
            const LabelledProblem &original = dataset.problems[i];
            if (mirrors(augmentation))
                for (Mirror mirror : kMirrors)
                {
                    LabelledProblem image = original;
                    image.problem = makeNav2dFamilyProblem(mirrored(*asNav2d(*original.problem), mirror));
                    add(std::move(image));
                }
            if (senses(augmentation))
            {
                LabelledProblem seen = original;
                seen.problem = withSensedObstacles(
                    original.problem, senseProblem(*original.problem, SensingParameters()).obstacles);
                add(std::move(seen));
            }
        }
        return examples;
    }
} // namespace ompl_portfolio
