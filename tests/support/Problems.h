// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include "ompl_portfolio/core/Error.h"
#include "ompl_portfolio/dataset/LabelDatabase.h"
#include "ompl_portfolio/problems/Nav2dFamily.h"
#include "ompl_portfolio/problems/Nav2dGenerator.h"
#include "ompl_portfolio/problems/Nav2dProblem.h"
#include "ompl_portfolio/problems/ProblemFile.h"

#include <cstdint>
#include <string>
#include <vector>

namespace ompl_portfolio::test
{
    /// A problem of a family nothing else knows: only its id and family matter.
    class OtherFamilyProblem final : public Problem
    {
    public:
        explicit OtherFamilyProblem(std::string id) : id_(std::move(id)) {}
        const std::string &id() const override { return id_; }
        const std::string &family() const override { return family_; }
        Scene scene() const override { return Scene{}; }
        PlanningContext planningContext() const override { throw Error("not planned"); }
        SceneProviderPtr sceneProvider() const override { return nullptr; }
        std::string toJsonLine() const override { return "{}"; }

    private:
        std::string id_, family_{"other-family"};
    };

    /// `inner` with a problem line that names a scene family (field `generator.scene`), as the arm
    /// generator's lines do; everything else is inner's.
    class InSceneFamily final : public Problem
    {
    public:
        InSceneFamily(ProblemPtr inner, std::string sceneFamily)
            : inner_(std::move(inner)), sceneFamily_(std::move(sceneFamily))
        {
        }
        const std::string &id() const override { return inner_->id(); }
        const std::string &family() const override { return inner_->family(); }
        Scene scene() const override { return inner_->scene(); }
        PlanningContext planningContext() const override { return inner_->planningContext(); }
        SceneProviderPtr sceneProvider() const override { return inner_->sceneProvider(); }
        std::string toJsonLine() const override
        {
            return R"({"id":")" + id() + R"(","generator":{"scene":")" + sceneFamily_ + R"("}})";
        }

    private:
        ProblemPtr inner_;
        std::string sceneFamily_;
    };

    /// A problem as the labeller sees it: the problem and its serialised line.
    inline ProblemRecord recordOf(const Nav2dProblem &problem)
    {
        return ProblemRecord{makeNav2dFamilyProblem(problem), toJsonLine(problem)};
    }

    inline std::vector<ProblemRecord> recordsOf(const std::vector<Nav2dProblem> &problems)
    {
        std::vector<ProblemRecord> records;
        for (const Nav2dProblem &problem : problems)
            records.push_back(recordOf(problem));
        return records;
    }

    /// Problems 0 .. count-1 of the nav2d generator (default parameters) for `seed`.
    inline std::vector<ProblemRecord> generatedRecords(std::uint64_t seed, std::size_t count)
    {
        std::vector<Nav2dProblem> problems;
        for (std::size_t i = 0; i < count; ++i)
            problems.push_back(Nav2dGenerator().generate(seed, i));
        return recordsOf(problems);
    }

    /// The default workspace with the block going from the bottom row to the top row and no
    /// obstacles unless the caller adds some.
    inline Nav2dProblem openProblem(const std::string &id)
    {
        Nav2dProblem problem;
        problem.id = id;
        problem.start = PlanarPose{0.2, 0.0, 0.0};
        problem.goal = PlanarPose{0.7, 0.9, 0.0};
        return problem;
    }

    /// One barrier at x = 0.45 with a wide gap in the middle: any planner solves it quickly.
    inline Nav2dProblem easyProblem(const std::string &id)
    {
        Nav2dProblem problem = openProblem(id);
        problem.obstacles.push_back(PlanarBox{PlanarPose{0.45, 0.075, 0.0}, 0.04, 0.55});
        problem.obstacles.push_back(PlanarBox{PlanarPose{0.45, 0.925, 0.0}, 0.04, 0.35});
        return problem;
    }

    /// A barrier from y = -0.2 to y = 1.1 at x = 0.45 without a gap: the block's centre stays in
    /// [0, 0.9]^2, so no planner can ever reach the goal.
    inline Nav2dProblem infeasibleProblem(const std::string &id)
    {
        Nav2dProblem problem = openProblem(id);
        problem.obstacles.push_back(PlanarBox{PlanarPose{0.45, 0.45, 0.0}, 0.04, 1.3});
        return problem;
    }

    inline RunRecord runOf(const std::string &problemId, const std::string &planner, int runIndex,
                           RunStatus status, double wallSeconds, double timeoutSeconds = 1.0)
    {
        RunRecord run;
        run.problemId = problemId;
        run.planner = planner;
        run.runIndex = runIndex;
        run.seed = 1000U + static_cast<std::uint32_t>(runIndex);
        run.status = status;
        run.wallSeconds = wallSeconds;
        run.cpuSeconds = wallSeconds;
        run.validityChecks = 100U + static_cast<std::uint64_t>(runIndex);
        run.timeoutSeconds = timeoutSeconds;
        return run;
    }
} // namespace ompl_portfolio::test
