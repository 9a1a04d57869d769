// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include "ompl_portfolio/dataset/RuntimeDataset.h"
#include "ompl_portfolio/nn/RuntimePredictor.h"

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace ompl_portfolio
{
    /// How far a predictor's opinion on nav2d problems moves when a problem is mirrored
    /// (problems/Nav2dMirror.h). A mirror leaves the runtime distribution unchanged, so a predictor
    /// that respects the problem's symmetry gives its four images the same scores.
    struct MirrorSymmetry
    {
        std::string method;       ///< row label (a model file's stem)
        std::string source;       ///< the model file
        bool predictsTime{false}; ///< scores are predicted log seconds (else -log P(fastest))
        std::size_t problems{0};
        /// Problems whose chosen planner (lowest score, first on ties) differs between the problem and
        /// at least one of its three mirror images.
        std::size_t choiceChanged{0};
        /// [planner, dataset order] the spread (max - min) of a planner's score over a problem's four
        /// images: its mean and median over the problems.
        std::vector<double> meanSpread, medianSpread;
        /// The same of each problem's largest spread over the planners.
        double meanLargestSpread{0.0}, medianLargestSpread{0.0};

        double choiceChangedFraction() const;
    };

    /// The symmetry of `predictor` (planners mapped to `dataset.planners` as scoreWithPredictor
    /// does) on `problems` (dataset indices) and their mirror images about x, y and both.
    /// std::nullopt if a problem is not a nav2d problem (the measure is only defined for planar
    /// nav2d workspaces) or `problems` is empty. Throws Error naming `origin` if the predictor's
    /// planners are not exactly the dataset's.
    std::optional<MirrorSymmetry> mirrorSymmetry(const RuntimePredictor &predictor, const std::string &origin,
                                                 const RuntimeDataset &dataset,
                                                 const std::vector<std::size_t> &problems);

    /// A predictor that is mirror-invariant by construction: the mean of another predictor's scores
    /// over a planar scene and its three mirror images (mirroredScene), so four predictions a
    /// query. For a classifier the mean is of its -log P scores. `inner` must outlive it; predict()
    /// throws Error for a scene that is not planar.
    class MirrorAveragedPredictor final : public RuntimePredictor
    {
    public:
        explicit MirrorAveragedPredictor(const RuntimePredictor &inner) : inner_(inner) {}

        const std::vector<std::string> &planners() const override { return inner_.planners(); }
        bool predictsTime() const override { return inner_.predictsTime(); }
        std::vector<double> predict(const Scene &scene) const override;
        std::string singleBestPlanner() const override { return inner_.singleBestPlanner(); }

    private:
        const RuntimePredictor &inner_;
    };

    /// The report section: one row per model with the fraction of changed choices and, per planner,
    /// the mean / median spread. Empty for no rows.
    std::string mirrorSymmetryMarkdown(const std::vector<MirrorSymmetry> &rows,
                                       const std::vector<std::string> &planners);
} // namespace ompl_portfolio
