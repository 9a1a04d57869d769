// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <ompl/base/Planner.h>

#include <string>
#include <vector>

namespace ompl_portfolio
{
    /// The RacePlanner's name in plannerFactories() and benchmark logs.
    inline constexpr const char *kRacePlannerName = "Race";

    /// A meta-planner that runs all its children at once, one std::thread each, and stops them
    /// all at the first exact solution: what a user without a selector does instead (MoveIt 2's
    /// parallel planning, OMPL's AnytimePathShortening without the path shortening). It is the
    /// baseline the PortfolioPlanner must beat on CPU time; on wall time it has the children's
    /// minimum, given enough cores.
    ///
    /// Each child solves its own clone of the problem definition (ProblemDefinition::clone(): the
    /// same start states, goal and objective) with the caller's termination condition or'ed with
    /// the race's end, so a child's solutions never mix with another's. The winner's exact path
    /// is copied into the caller's problem definition under the winner's name. Approximate
    /// solutions do not end the race; if no child finds an exact one, the closest approximate
    /// solution is copied and APPROXIMATE_SOLUTION returned. A child that throws is logged and
    /// counted as CRASH; the others race on.
    ///
    /// The children share the space information and so the state validity checker: it must be
    /// thread-safe (BlockValidityChecker and MeshValidityChecker are). OMPL's
    /// DiscreteMotionValidator counts valid and invalid motions in plain integers, so those two
    /// statistics are approximate under a race, as they are under AnytimePathShortening.
    class RacePlanner : public ompl::base::Planner
    {
    public:
        /// Children: the paper's portfolio (defaultPortfolio()).
        explicit RacePlanner(const ompl::base::SpaceInformationPtr &si);
        ~RacePlanner() override;

        using ompl::base::Planner::solve; // keep solve(double seconds) visible
        /// Races the children; TIMEOUT at once if `ptc` has already ended. Throws Error without a
        /// problem definition.
        ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition &ptc) override;
        /// Clears every child and the last race.
        void clear() override;
        /// Creates the children; sets them up only if a problem definition is set (each with a
        /// clone of it), so setup() before a problem definition exists is fine.
        void setup() override;
        /// Every child's data (all the race explored) plus the properties "winner planner",
        /// "winner planner index" (only if a child won), "children run" and "children crashed",
        /// so every ompl::tools::Benchmark run records the outcome.
        void getPlannerData(ompl::base::PlannerData &data) const override;

        /// Parameter `children`: comma-separated planner names from plannerFactories(); empty for the
        /// default. Throws Error for an unknown or repeated name, or "Race" itself.
        void setChildren(const std::string &names);
        std::string getChildren() const;

        /// One child's part in the last race.
        struct ChildResult
        {
            std::string planner;
            ompl::base::PlannerStatus status{ompl::base::PlannerStatus::UNKNOWN};
            /// Wall time of the child's solve() call, in seconds.
            double seconds{0.0};
            /// What it threw, or why it could not start (empty if it returned).
            std::string error;
            /// False if its setup or thread failed before solve() was called.
            bool started{false};
        };

        /// What the last solve() did.
        struct Race
        {
            /// Per child, in children() order; empty if no child was started.
            std::vector<ChildResult> children;
            /// Index into children() of the child whose exact solution was taken; -1 if none.
            int winner{-1};
        };
        const Race &lastRace() const { return race_; }

        /// The children, created by setup().
        const std::vector<ompl::base::PlannerPtr> &children() const { return children_; }

    private:
        /// The status to return when no child found an exact solution; copies the closest
        /// approximate solution, if any, into the caller's problem definition.
        ompl::base::PlannerStatus withoutWinner(const std::vector<ompl::base::ProblemDefinitionPtr> &pdefs);

        std::vector<std::string> childNames_;
        std::vector<ompl::base::PlannerPtr> children_;
        Race race_;
    };
} // namespace ompl_portfolio
