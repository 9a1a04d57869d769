// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_portfolio/planning/RacePlanner.h"

#include "ompl_portfolio/core/Error.h"
#include "ompl_portfolio/planning/PlannerRegistry.h"
#include "CheckedParam.h"

#include <ompl/base/PlannerData.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Console.h>
#include <ompl/util/Time.h>

#include <algorithm>
#include <atomic>
#include <exception>
#include <thread>

namespace ompl_portfolio
{
    namespace
    {
        /// The caller's copy of a child's solution: a path of its own (the benchmark simplifies
        /// the caller's path in place), named after the child.
        ompl::base::PlannerSolution copiedSolution(const ompl::base::PlannerSolution &found,
                                                   const std::string &planner)
        {
            ompl::base::PlannerSolution copy = found;
            if (const auto *path = dynamic_cast<const ompl::geometric::PathGeometric *>(found.path_.get()))
                copy.path_ = std::make_shared<ompl::geometric::PathGeometric>(*path);
            copy.setPlannerName(planner);
            return copy;
        }
    } // namespace

    RacePlanner::RacePlanner(const ompl::base::SpaceInformationPtr &si)
        : ompl::base::Planner(si, kRacePlannerName)
    {
        specs_.approximateSolutions = true; // children may report approximate solutions
        specs_.multithreaded = true;
        declareCheckedParam(
            params(), getName(), "children", [this](const std::string &names) { setChildren(names); },
            [this] { return getChildren(); });
    }

    RacePlanner::~RacePlanner()
    {
        releasePlanners(children_);
    }

    void RacePlanner::setChildren(const std::string &names)
    {
        std::vector<std::string> parsed = childPlannerNames(names, kRacePlannerName);
        if (parsed == childNames_)
            return;
        childNames_ = std::move(parsed);
        releasePlanners(children_);
        setup_ = false;
    }

    std::string RacePlanner::getChildren() const
    {
        return joinPlannerNames(childNames_.empty() ? defaultPortfolio() : childNames_);
    }

    void RacePlanner::setup()
    {
        Planner::setup();
        if (children_.empty())
            children_ = makePlanners(childNames_.empty() ? defaultPortfolio() : childNames_, si_);
        // Children need a problem definition for their own setup (some read the objective).
        if (pdef_)
            for (const auto &child : children_)
                if (!child->isSetup())
                {
                    child->setProblemDefinition(pdef_->clone());
                    child->setup();
                }
    }

    void RacePlanner::clear()
    {
        Planner::clear();
        for (const auto &child : children_)
            child->clear();
        race_ = Race();
    }

    ompl::base::PlannerStatus RacePlanner::solve(const ompl::base::PlannerTerminationCondition &ptc)
    {
        if (!pdef_)
            throw Error(getName() + ": solve() needs a problem definition (setProblemDefinition)");
        if (!isSetup())
            setup();
        checkValidity();
        race_ = Race();
        if (ptc())
            return ompl::base::PlannerStatus::TIMEOUT;

        std::atomic<bool> over{false};
        std::atomic<int> winner{-1};
        const ompl::base::PlannerTerminationCondition raceOver([&over] { return over.load(); });
        const ompl::base::PlannerTerminationCondition childCondition =
            ompl::base::plannerOrTerminationCondition(ptc, raceOver);
        const std::size_t n = children_.size();
        std::vector<ompl::base::ProblemDefinitionPtr> pdefs(n);
        race_.children.resize(n);
        auto runChild = [&](std::size_t i)
        {
            ChildResult &result = race_.children[i];
            const ompl::time::point start = ompl::time::now();
            try
            {
                result.status = children_[i]->solve(childCondition);
            }
            catch (const std::exception &e)
            {
                result.status = ompl::base::PlannerStatus::CRASH;
                result.error = e.what();
            }
            catch (...)
            {
                result.status = ompl::base::PlannerStatus::CRASH;
                result.error = "an exception that is not a std::exception";
            }
            result.seconds = ompl::time::seconds(ompl::time::now() - start);
            int none = -1;
            if (result.status == ompl::base::PlannerStatus::EXACT_SOLUTION && pdefs[i]->hasExactSolution() &&
                winner.compare_exchange_strong(none, static_cast<int>(i)))
                over = true;
        };

        std::vector<std::thread> threads;
        threads.reserve(n);
        for (std::size_t i = 0; i < n; ++i)
        {
            ChildResult &result = race_.children[i];
            result.planner = children_[i]->getName();
            try
            {
                // Fresh clones every solve: the caller may have changed its start or goal since
                // setup. Set up here, not in the threads: setup may touch shared state.
                pdefs[i] = pdef_->clone();
                children_[i]->setProblemDefinition(pdefs[i]);
                if (!children_[i]->isSetup())
                    children_[i]->setup();
                threads.emplace_back(runChild, i);
                result.started = true;
            }
            catch (const std::exception &e)
            {
                result.status = ompl::base::PlannerStatus::CRASH;
                result.error = std::string("could not start: ") + e.what();
            }
        }
        for (std::thread &thread : threads)
            thread.join();
        for (const ChildResult &child : race_.children)
            if (!child.error.empty())
                OMPL_ERROR("%s: child %s failed: %s", getName().c_str(), child.planner.c_str(),
                           child.error.c_str());

        race_.winner = winner.load();
        if (race_.winner < 0)
            return withoutWinner(pdefs);
        const std::size_t w = static_cast<std::size_t>(race_.winner);
        ompl::base::PlannerSolution found(nullptr);
        pdefs[w]->getSolution(found); // the top solution, exact since the winner has one
        pdef_->addSolutionPath(copiedSolution(found, children_[w]->getName()));
        OMPL_DEBUG("%s: %s won in %.4f s", getName().c_str(), children_[w]->getName().c_str(),
                   race_.children[w].seconds);
        return ompl::base::PlannerStatus::EXACT_SOLUTION;
    }

    ompl::base::PlannerStatus
    RacePlanner::withoutWinner(const std::vector<ompl::base::ProblemDefinitionPtr> &pdefs)
    {
        int closest = -1;
        for (std::size_t i = 0; i < pdefs.size(); ++i)
            if (pdefs[i] && pdefs[i]->hasApproximateSolution() &&
                (closest < 0 || pdefs[i]->getSolutionDifference() <
                                    pdefs[static_cast<std::size_t>(closest)]->getSolutionDifference()))
                closest = static_cast<int>(i);
        if (closest >= 0)
        {
            ompl::base::PlannerSolution found(nullptr);
            pdefs[static_cast<std::size_t>(closest)]->getSolution(found);
            pdef_->addSolutionPath(
                copiedSolution(found, children_[static_cast<std::size_t>(closest)]->getName()));
            return ompl::base::PlannerStatus::APPROXIMATE_SOLUTION;
        }
        // The children's common verdict (e.g. INVALID_START, or CRASH if all threw), else TIMEOUT.
        using Status = ompl::base::PlannerStatus::StatusType;
        const auto same = [&](const ChildResult &child)
        { return Status(child.status) == Status(race_.children.front().status); };
        if (!race_.children.empty() && std::all_of(race_.children.begin(), race_.children.end(), same))
            return race_.children.front().status;
        return ompl::base::PlannerStatus::TIMEOUT;
    }

    void RacePlanner::getPlannerData(ompl::base::PlannerData &data) const
    {
        Planner::getPlannerData(data);
        for (const auto &child : children_)
            child->getPlannerData(data);
        if (race_.children.empty())
            return;
        if (race_.winner >= 0)
        {
            data.properties["winner planner VARCHAR(128)"] =
                race_.children[static_cast<std::size_t>(race_.winner)].planner;
            data.properties["winner planner index INTEGER"] = std::to_string(race_.winner);
        }
        const auto crashed = std::count_if(race_.children.begin(), race_.children.end(),
                                           [](const ChildResult &child)
                                           { return child.status == ompl::base::PlannerStatus::CRASH; });
        const auto started = std::count_if(race_.children.begin(), race_.children.end(),
                                           [](const ChildResult &child) { return child.started; });
        data.properties["children run INTEGER"] = std::to_string(started);
        data.properties["children crashed INTEGER"] = std::to_string(crashed);
    }
} // namespace ompl_portfolio
