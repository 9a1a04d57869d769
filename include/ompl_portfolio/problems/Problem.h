// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include "ompl_portfolio/scene/Scene.h"
#include "ompl_portfolio/scene/SceneProvider.h"

#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>

namespace ompl_portfolio
{
    struct RigidBodyProblem;

    /// The OMPL objects of one problem, ready for any geometric planner, and its validity
    /// checker's call counter (the labeller records the checks a planner made).
    struct PlanningContext
    {
        ompl::base::SpaceInformationPtr si;
        ompl::base::ProblemDefinitionPtr pdef;
        std::function<std::uint64_t()> validityChecks;
        std::function<void()> resetValidityChecks;
        /// What the moving body collides with at `state` ("" if nothing or unknown), for the
        /// error on an invalid start or goal; empty where the family cannot say.
        std::function<std::string(const ompl::base::State *)> describeCollision;
    };

    /// A planning problem of any registered family: everything the problem file, the label
    /// database, the dataset, the labeller, training, prediction, the benchmark runner and the
    /// evaluation need, so none of them names a family. Immutable; shared between threads.
    class Problem
    {
    public:
        virtual ~Problem() = default;

        /// Unique within a problem file and a label database.
        virtual const std::string &id() const = 0;
        /// The registered family name (problemFamilies()), also field `family` of its line.
        virtual const std::string &family() const = 0;
        /// The workspace scene the predictor sees: obstacles and the moving body at start and goal.
        virtual Scene scene() const = 0;
        /// Fresh OMPL objects (space, validity checker, start and goal) for one run; throws
        /// Error if they cannot be built (e.g. a mesh file that does not load).
        virtual PlanningContext planningContext() const = 0;
        /// What a PortfolioPlanner planning this problem asks for its scene.
        virtual SceneProviderPtr sceneProvider() const = 0;
        /// One problem line (docs/formats.md); equal problems serialise to identical bytes.
        virtual std::string toJsonLine() const = 0;
        /// Meshes of the problem as OBJ files plus an OMPL.app problem, where the family has a
        /// mesh form; std::nullopt otherwise.
        virtual std::optional<RigidBodyProblem> exportMeshes(const std::string &directory) const;
    };
    using ProblemPtr = std::shared_ptr<const Problem>;
} // namespace ompl_portfolio
