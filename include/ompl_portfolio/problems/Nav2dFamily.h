// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include "ompl_portfolio/problems/Nav2dProblem.h"
#include "ompl_portfolio/problems/Problem.h"

#include <memory>

namespace ompl_portfolio
{
    /// Family "nav2d": a Nav2dProblem behind the family-agnostic Problem interface.
    class Nav2dFamilyProblem final : public Problem
    {
    public:
        explicit Nav2dFamilyProblem(Nav2dProblem problem) : problem_(std::move(problem)) {}

        const std::string &id() const override { return problem_.id; }
        const std::string &family() const override { return problem_.family; }
        Scene scene() const override { return problem_.scene(); }
        PlanningContext planningContext() const override;
        SceneProviderPtr sceneProvider() const override;
        std::string toJsonLine() const override;
        std::optional<RigidBodyProblem> exportMeshes(const std::string &directory) const override;

        const Nav2dProblem &nav2d() const { return problem_; }

    private:
        Nav2dProblem problem_;
    };

    /// A shared Nav2dFamilyProblem of `problem`.
    ProblemPtr makeNav2dFamilyProblem(Nav2dProblem problem);

    /// The nav2d problem behind `problem`, or nullptr if it is of another family (for what only
    /// nav2d has, e.g. the evaluation's start/goal cells).
    const Nav2dProblem *asNav2d(const Problem &problem);
} // namespace ompl_portfolio
