// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include "ompl_portfolio/nn/RuntimePredictor.h"
#include "ompl_portfolio/scene/Scene.h"

#include <cstddef>
#include <string>
#include <vector>

namespace ompl_portfolio
{
    /// What leaving one obstacle out of a scene does to a predictor's scores.
    struct ObstacleEffect
    {
        std::size_t obstacle{0};    ///< index among the scene's obstacles (a problem file's order)
        WorkspaceObject object;     ///< the obstacle left out
        std::vector<double> scores; ///< [planner] scores of the scene without it
        /// [planner] scores - baseline: ln(t_without / t_with) for a time predictor, ln(P_with /
        /// P_without) of being fastest for a classifier. Positive: worse for that planner.
        std::vector<double> scoreChange;
        std::size_t choice{0}; ///< the planner the predictor picks without the obstacle
    };

    /// The interpretability experiment the paper proposes: remove each obstacle node in turn and
    /// see how the predicted runtimes change.
    struct ObstacleAblation
    {
        std::vector<std::string> planners;
        bool predictsTime{true};
        std::vector<double> baseline; ///< [planner] scores of the whole scene
        std::size_t chosen{0};        ///< the predictor's pick on the whole scene
        /// One per obstacle, the largest |scoreChange[chosen]| first (ties: lower obstacle index).
        std::vector<ObstacleEffect> effects;
    };

    /// The scene without its `obstacle`-th Obstacle object; every other object (start, goal,
    /// other obstacles, robot links) stays, in order. Throws Error if there is no such obstacle.
    Scene withoutObstacle(const Scene &scene, std::size_t obstacle);

    /// Predicts the whole scene and each withoutObstacle() scene. Throws Error if the scene has
    /// no obstacle or a prediction is not finite; the predictor's own errors pass through.
    ObstacleAblation ablateObstacles(const RuntimePredictor &predictor, const Scene &scene);

    /// Names the explanation in the outputs below.
    struct AblationSubject
    {
        std::string problem; ///< problem id
        std::string model;   ///< model file
        std::string picture; ///< the SVG file written, if any (JSON key "svg")
    };

    /// A plain-text table: the whole scene's predictions, then one row per obstacle (in
    /// ablation order) with its box and, per planner (chosen first), the ratio exp(scoreChange)
    /// and scoreChange, and the pick without it.
    std::string obstacleAblationTable(const ObstacleAblation &ablation, const AblationSubject &subject);

    /// The same as one JSON object (format "ompl_portfolio.explain/1", docs/formats.md).
    std::string obstacleAblationJson(const ObstacleAblation &ablation, const AblationSubject &subject);

    /// A picture: the scene with start and goal, each obstacle filled by its effect on the chosen
    /// planner on a diverging scale (blue: removing it makes the planner predicted faster, red:
    /// slower; symmetric in the log ratio, saturating at the largest effect) and labelled with
    /// its index, and a colour bar with ratio ticks as the legend. `scene` is the one ablated.
    std::string obstacleAblationSvg(const Scene &scene, const ObstacleAblation &ablation,
                                    const AblationSubject &subject);
} // namespace ompl_portfolio
