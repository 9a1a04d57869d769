// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_portfolio/planning/PortfolioPlanner.h"

#include "ompl_portfolio/core/Error.h"
#include "ompl_portfolio/nn/DefaultModel.h"
#include "ompl_portfolio/planning/PlannerRegistry.h"

#include <ompl/base/PlannerData.h>
#include <ompl/util/Console.h>
#include <ompl/util/String.h>
#include <ompl/util/Time.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace ompl_portfolio
{
    namespace
    {
        std::size_t indexOf(const std::vector<std::string> &names, const std::string &name)
        {
            return static_cast<std::size_t>(std::find(names.begin(), names.end(), name) - names.begin());
        }
    } // namespace

    PortfolioPlanner::PortfolioPlanner(const ompl::base::SpaceInformationPtr &si)
        : PortfolioPlanner(si, nullptr)
    {
    }

    PortfolioPlanner::PortfolioPlanner(const ompl::base::SpaceInformationPtr &si,
                                       std::shared_ptr<const RuntimePredictor> predictor)
        : ompl::base::Planner(si, kPortfolioPlannerName), explicitPredictor_(std::move(predictor))
    {
        specs_.approximateSolutions = true; // children may report approximate solutions
        specs_.multithreaded = false;
        declareParam<std::string>("model", this, &PortfolioPlanner::setModel, &PortfolioPlanner::getModel);
        declareParam<std::string>("scene_provider", this, &PortfolioPlanner::setSceneProviderName,
                                  &PortfolioPlanner::getSceneProviderName);
        declareParam<std::string>("children", this, &PortfolioPlanner::setChildren,
                                  &PortfolioPlanner::getChildren);
        declareParam<std::string>("fallback", this, &PortfolioPlanner::setFallback,
                                  &PortfolioPlanner::getFallback);
        declareParam<double>("schedule_factor", this, &PortfolioPlanner::setScheduleFactor,
                             &PortfolioPlanner::getScheduleFactor, "0.:0.5:100.");
    }

    PortfolioPlanner::~PortfolioPlanner() = default;

    void PortfolioPlanner::setModel(const std::string &path)
    {
        if (path == modelPath_)
            return;
        modelPath_ = path;
        predictor_.reset();
        children_.clear();
        setup_ = false;
    }

    void PortfolioPlanner::setSceneProviderName(const std::string &name)
    {
        sceneProviderName_ = name;
    }

    void PortfolioPlanner::setSceneProvider(SceneProviderPtr provider)
    {
        sceneProvider_ = std::move(provider);
    }

    void PortfolioPlanner::setChildren(const std::string &names)
    {
        std::vector<std::string> parsed = childPlannerNames(names, kPortfolioPlannerName);
        if (parsed == childNames_)
            return;
        childNames_ = std::move(parsed);
        children_.clear();
        setup_ = false;
    }

    std::string PortfolioPlanner::getChildren() const
    {
        if (!childNames_.empty())
            return joinPlannerNames(childNames_);
        std::vector<std::string> names;
        for (const auto &child : children_)
            names.push_back(child->getName());
        return joinPlannerNames(names);
    }

    void PortfolioPlanner::setFallback(const std::string &name)
    {
        if (!name.empty())
            plannerFactories().get(name);
        fallbackName_ = name;
    }

    void PortfolioPlanner::setScheduleFactor(double factor)
    {
        if (!(factor >= 0.0) || !std::isfinite(factor))
            throw Error("schedule_factor must be a finite number >= 0");
        scheduleFactor_ = factor;
    }

    void PortfolioPlanner::resolvePredictor()
    {
        if (predictor_ || !predictorError_.empty())
            return;
        try
        {
            if (explicitPredictor_)
                predictor_ = explicitPredictor_;
            else if (modelPath_.empty())
                predictor_ = defaultPredictor();
            else
                predictor_ = loadPredictor(modelPath_);
        }
        catch (const std::exception &e)
        {
            predictorError_ = e.what();
            OMPL_WARN("%s: no runtime model (%s); every solve runs the fallback planner", getName().c_str(),
                      predictorError_.c_str());
        }
    }

    void PortfolioPlanner::createChildren()
    {
        std::vector<std::string> names = childNames_;
        if (names.empty())
            names = predictor_ ? predictor_->planners() : defaultPortfolio();
        if (!fallbackName_.empty() && indexOf(names, fallbackName_) == names.size())
            names.push_back(fallbackName_); // a fallback outside the portfolio still has to run
        children_ = makePlanners(names, si_, pdef_);
    }

    void PortfolioPlanner::setup()
    {
        Planner::setup();
        resolvePredictor();
        if (children_.empty())
            createChildren();
        // Children need a problem definition for their own setup (some read the objective).
        if (pdef_)
            for (const auto &child : children_)
                if (!child->isSetup())
                    child->setup();
    }

    void PortfolioPlanner::checkValidity()
    {
        Planner::checkValidity();
        for (const auto &child : children_)
            child->checkValidity();
    }

    void PortfolioPlanner::setProblemDefinition(const ompl::base::ProblemDefinitionPtr &pdef)
    {
        Planner::setProblemDefinition(pdef);
        for (const auto &child : children_)
            child->setProblemDefinition(pdef);
    }

    void PortfolioPlanner::clear()
    {
        Planner::clear();
        for (const auto &child : children_)
            child->clear();
        selection_ = Selection();
        lastChild_.reset();
    }

    SceneProviderPtr PortfolioPlanner::sceneProvider() const
    {
        if (sceneProvider_)
            return sceneProvider_;
        if (!sceneProviderName_.empty())
            return sceneProviders().get(sceneProviderName_);
        const std::vector<std::string> names = sceneProviders().names();
        if (names.size() != 1)
            throw Error(names.empty() ? std::string("no scene provider is registered")
                                      : "several scene providers are registered (" + joinPlannerNames(names) +
                                            "); set the parameter scene_provider");
        return sceneProviders().get(names.front());
    }

    PortfolioPlanner::Selection PortfolioPlanner::select() const
    {
        const ompl::time::point start = ompl::time::now();
        Selection selection;
        std::vector<std::string> childNames;
        for (const auto &child : children_)
            childNames.push_back(child->getName());
        const double unknown = std::numeric_limits<double>::quiet_NaN();

        try
        {
            if (!predictor_)
                throw Error(predictorError_);
            const Scene scene = sceneProvider()->sceneFor(*pdef_);
            const std::vector<double> scores = predictor_->predict(scene);
            const std::vector<std::string> &modelPlanners = predictor_->planners();
            // Children the model does not know go last, in the order given.
            std::vector<double> childScores(childNames.size(), std::numeric_limits<double>::infinity());
            for (std::size_t i = 0; i < childNames.size(); ++i)
            {
                const std::size_t m = indexOf(modelPlanners, childNames[i]);
                if (m < modelPlanners.size())
                {
                    if (!std::isfinite(scores[m]))
                        throw Error("the model predicted a non-finite score for " + childNames[i]);
                    childScores[i] = scores[m];
                }
            }
            for (std::size_t i : rankingOf(childScores))
            {
                selection.ranking.push_back(childNames[i]);
                selection.predictedSeconds.push_back(
                    predictor_->predictsTime() && std::isfinite(childScores[i]) ? std::exp(childScores[i])
                                                                                : unknown);
            }
            if (std::none_of(childScores.begin(), childScores.end(),
                             [](double v) { return std::isfinite(v); }))
                throw Error("the model predicts none of the children (" + joinPlannerNames(childNames) + ")");
        }
        catch (const std::exception &e)
        {
            selection = Selection();
            selection.fallbackReason = e.what();
            const std::string fallback =
                !fallbackName_.empty() ? fallbackName_
                : predictor_ && indexOf(childNames, predictor_->singleBestPlanner()) < childNames.size()
                    ? predictor_->singleBestPlanner()
                    : childNames.front();
            selection.ranking.push_back(fallback);
            for (const std::string &name : childNames)
                if (name != fallback)
                    selection.ranking.push_back(name);
            selection.predictedSeconds.assign(selection.ranking.size(), unknown);
        }
        selection.selectionSeconds = ompl::time::seconds(ompl::time::now() - start);
        return selection;
    }

    ompl::base::PlannerStatus PortfolioPlanner::solve(const ompl::base::PlannerTerminationCondition &ptc)
    {
        if (!isSetup())
            setup();
        checkValidity();

        selection_ = select();
        if (!selection_.fallbackReason.empty())
            OMPL_WARN("%s: cannot predict (%s); running %s", getName().c_str(),
                      selection_.fallbackReason.c_str(), selection_.ranking.front().c_str());
        else
            OMPL_DEBUG("%s: chose %s in %.1f us", getName().c_str(), selection_.ranking.front().c_str(),
                       1e6 * selection_.selectionSeconds);

        auto childNamed = [this](const std::string &name)
        {
            return *std::find_if(children_.begin(), children_.end(),
                                 [&](const ompl::base::PlannerPtr &child)
                                 { return child->getName() == name; });
        };
        auto run = [&](std::size_t rank, const ompl::base::PlannerTerminationCondition &condition)
        {
            const std::string &name = selection_.ranking[rank];
            lastChild_ = childNamed(name);
            if (!lastChild_->isSetup())
                lastChild_->setup();
            if (std::find(selection_.ran.begin(), selection_.ran.end(), name) == selection_.ran.end())
                selection_.ran.push_back(name);
            ++selection_.slices;
            return lastChild_->solve(condition);
        };

        ompl::base::PlannerStatus status = ompl::base::PlannerStatus::TIMEOUT;
        if (ptc())
            return status;
        const bool schedule = scheduleFactor_ > 0.0 && std::isfinite(selection_.predictedSeconds.front());
        if (!schedule)
            return run(0, ptc);

        // Rounds r = 0, 1, ...: in predicted order, each scheduled child runs for f * 2^r times
        // the best predicted time. Children keep their search trees between slices (no clear),
        // so a misprediction costs the slices given to the others, never a restart. Children
        // predicted more than kScheduleCutoff times slower than the best are left out: giving
        // them slices (measured: LazyRRT on nav2d) costs far more than they ever rescue.
        constexpr double kScheduleCutoff = 10.0;
        const double best = selection_.predictedSeconds.front();
        std::size_t scheduled = 0;
        while (scheduled < selection_.ranking.size() &&
               selection_.predictedSeconds[scheduled] <= kScheduleCutoff * best) // NaN compares false
            ++scheduled;
        double slice = scheduleFactor_ * best;
        while (true)
        {
            for (std::size_t i = 0; i < scheduled; ++i)
            {
                if (ptc())
                    return status;
                status = run(i, ompl::base::plannerOrTerminationCondition(
                                    ptc, ompl::base::timedPlannerTerminationCondition(slice)));
                if (status == ompl::base::PlannerStatus::EXACT_SOLUTION)
                    return status;
            }
            slice *= 2.0;
        }
    }

    void PortfolioPlanner::getPlannerData(ompl::base::PlannerData &data) const
    {
        Planner::getPlannerData(data);
        if (lastChild_)
            lastChild_->getPlannerData(data);
        if (selection_.ranking.empty())
            return;
        const std::string &chosen = selection_.ranking.front();
        data.properties["chosen planner VARCHAR(128)"] = chosen;
        std::size_t chosenIndex = 0;
        for (std::size_t i = 0; i < children_.size(); ++i)
            if (children_[i]->getName() == chosen)
                chosenIndex = i;
        data.properties["chosen planner index INTEGER"] = std::to_string(chosenIndex);
        data.properties["selection time us REAL"] = ompl::toString(1e6 * selection_.selectionSeconds);
        data.properties["fallback BOOLEAN"] = selection_.fallbackReason.empty() ? "0" : "1";
        data.properties["children run INTEGER"] = std::to_string(selection_.ran.size());
        data.properties["child solve calls INTEGER"] = std::to_string(selection_.slices);
        for (std::size_t i = 0; i < selection_.ranking.size(); ++i)
            if (std::isfinite(selection_.predictedSeconds[i]))
                data.properties["predicted time " + selection_.ranking[i] + " REAL"] =
                    ompl::toString(selection_.predictedSeconds[i]);
    }
} // namespace ompl_portfolio
