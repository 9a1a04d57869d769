// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_portfolio/problems/SensedProblem.h"

#include "ompl_portfolio/core/Error.h"
#include "ompl_portfolio/problems/ArmFamily.h"
#include "ompl_portfolio/robot/RobotSelfFilter.h"
#include "ompl_portfolio/scene/OctomapSceneProvider.h"

namespace ompl_portfolio
{
    namespace
    {
        class SensedObstaclesProblem final : public Problem
        {
        public:
            SensedObstaclesProblem(ProblemPtr inner, Scene scene) : inner_(std::move(inner)), scene_(std::move(scene))
            {
            }
            const std::string &id() const override { return inner_->id(); }
            const std::string &family() const override { return inner_->family(); }
            Scene scene() const override { return scene_; }
            PlanningContext planningContext() const override { return inner_->planningContext(); }
            SceneProviderPtr sceneProvider() const override { return inner_->sceneProvider(); }
            std::string toJsonLine() const override { return inner_->toJsonLine(); }

        private:
            ProblemPtr inner_;
            Scene scene_;
        };
    } // namespace

    SensedScene senseProblem(const Problem &problem, const SensingParameters &sensing,
                             std::optional<double> resolution, const SegmentationParameters &segmentation)
    {
        ScanFilter selfFilter;
        if (const auto *arm = dynamic_cast<const ArmFamilyProblem *>(&problem))
            selfFilter = [arm](std::vector<DepthScan> &scans)
            {
                robot::removeRobotPoints(scans, arm->robot().model, arm->fullConfiguration(arm->start()),
                                         robot::kDefaultSelfFilterPadding);
            };
        return senseAndSegment(problem.scene(), sensing, resolution, segmentation, selfFilter);
    }

    ProblemPtr withSensedObstacles(ProblemPtr problem, std::vector<WorkspaceObject> obstacles)
    {
        if (!problem)
            throw Error("withSensedObstacles: no problem");
        Scene scene = withObstacles(problem->scene(), obstacles);
        return std::make_shared<SensedObstaclesProblem>(std::move(problem), std::move(scene));
    }
} // namespace ompl_portfolio
