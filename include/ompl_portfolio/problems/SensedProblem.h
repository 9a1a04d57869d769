// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include "ompl_portfolio/problems/Problem.h"
#include "ompl_portfolio/scene/SensedScene.h"

#include <optional>

namespace ompl_portfolio
{
    /// What a depth sensor shows of `problem`: its scene's obstacles scanned, inserted into an
    /// octree and segmented (senseAndSegment; without a resolution, the scene's default). An arm
    /// problem's scans first lose the points within robot::kDefaultSelfFilterPadding of the robot
    /// at its start (removeRobotPoints: what it stands on), as senseArmWorld does. Errors as those.
    SensedScene senseProblem(const Problem &problem, const SensingParameters &sensing,
                             std::optional<double> resolution = std::nullopt,
                             const SegmentationParameters &segmentation = {});

    /// `problem` as a predictor sees it when its obstacles come from `obstacles` (a sensed
    /// scene's): scene() is withObstacles(problem's scene, obstacles), what the `octomap` scene
    /// provider gives; id, family, planning context, scene provider and problem line are the
    /// original's (its true geometry). Throws Error for a null problem.
    ProblemPtr withSensedObstacles(ProblemPtr problem, std::vector<WorkspaceObject> obstacles);
} // namespace ompl_portfolio
