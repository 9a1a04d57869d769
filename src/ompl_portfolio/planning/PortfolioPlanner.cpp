// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_portfolio/planning/PortfolioPlanner.h"

#include "ompl_portfolio/core/Error.h"
#include "ompl_portfolio/core/FileIO.h"
#include "ompl_portfolio/core/Strings.h"
#include "ompl_portfolio/nn/ModelRegistry.h"
#include "ompl_portfolio/planning/PlannerRegistry.h"
#include "CheckedParam.h"

#include <ompl/base/PlannerData.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/tools/config/SelfConfig.h>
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

        double parseFactor(const std::string &text)
        {
            std::size_t used = 0;
            double value = 0.0;
            try
            {
                value = std::stod(text, &used);
            }
            catch (const std::exception &)
            {
                used = 0;
            }
            if (used == 0 || text.find_first_not_of(" \t", used) != std::string::npos)
                throw Error("schedule_factor '" + text + "' is not a number");
            return value;
        }

        /// A benchmark log value may not contain "; " or a line break (OMPL's log grammar).
        std::string logValue(std::string text)
        {
            for (char &c : text)
                if (c == ';' || c == '\n' || c == '\r')
                    c = ',';
            return text;
        }

        bool problemLevelFailure(ompl::base::PlannerStatus status)
        {
            return status == ompl::base::PlannerStatus::INVALID_START ||
                   status == ompl::base::PlannerStatus::INVALID_GOAL ||
                   status == ompl::base::PlannerStatus::UNRECOGNIZED_GOAL_TYPE;
        }

        constexpr std::size_t kCacheCapacity = 4096;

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
        auto declareCheckedParam = [this](const std::string &name,
                                          std::function<void(const std::string &)> set,
                                          std::function<std::string()> get, const std::string &range = "") {
            ompl_portfolio::declareCheckedParam(params(), getName(), name, std::move(set), std::move(get),
                                                range);
        };
        declareCheckedParam(
            "model", [this](const std::string &v) { setModel(v); }, [this] { return getModel(); });
        declareCheckedParam(
            "scene_provider", [this](const std::string &v) { setSceneProviderName(v); },
            [this] { return getSceneProviderName(); });
        declareCheckedParam(
            "children", [this](const std::string &v) { setChildren(v); }, [this] { return getChildren(); });
        declareCheckedParam(
            "fallback", [this](const std::string &v) { setFallback(v); }, [this] { return getFallback(); });
        declareCheckedParam(
            "schedule_factor", [this](const std::string &v) { setScheduleFactor(parseFactor(v)); },
            [this] { return ompl::toString(getScheduleFactor()); }, "0.:0.5:100.");
    }

    PortfolioPlanner::~PortfolioPlanner()
    {
        lastChild_.reset();
        releasePlanners(children_);
    }

    void PortfolioPlanner::forgetChildren()
    {
        lastChild_.reset();
        releasePlanners(children_);
        childRegistryNames_.clear();
        cache_.clear();
        setup_ = false;
    }

    void PortfolioPlanner::loadModel(const std::string &path)
    {
        // Load first: a model that does not load leaves the planner as it was.
        std::shared_ptr<const RuntimePredictor> predictor;
        std::shared_ptr<const Applicability> record;
        if (path.empty())
        {
            // The registered model for this space; select() may switch to another that fits
            // the scene's kind (another robot).
            const auto model = ModelRegistry::instance().forSpace(stateSpaceName(*si_->getStateSpace()));
            predictor = model->predictor;
            record = model->applicability;
        }
        else
        {
            const std::string text = readFile(path, "model");
            predictor = predictorFromText(text, path);
            auto parsed = std::make_shared<Applicability>();
            if (applicabilityOfModel(text, path, *parsed))
                record = std::move(parsed);
        }
        modelPath_ = path;
        explicitPredictor_.reset();
        predictor_ = std::move(predictor);
        if (!explicitApplicability_)
            applicability_ = std::move(record);
        predictorError_.clear();
        cache_.clear();
    }

    void PortfolioPlanner::setModel(const std::string &path)
    {
        if (path == modelPath_ && predictor_ && !explicitPredictor_)
            return;
        loadModel(path);
        forgetChildren(); // the model's planners may differ
    }

    void PortfolioPlanner::setSceneProviderName(const std::string &name)
    {
        if (!name.empty())
            sceneProviders().get(name); // throws for an unknown name, listing the known ones
        sceneProviderName_ = name;
        cache_.clear();
    }

    void PortfolioPlanner::setSceneProvider(SceneProviderPtr provider)
    {
        sceneProvider_ = std::move(provider);
        cache_.clear();
    }

    void PortfolioPlanner::setApplicability(std::shared_ptr<const Applicability> record)
    {
        applicability_ = std::move(record);
        explicitApplicability_ = true;
        cache_.clear();
    }

    void PortfolioPlanner::setChildren(const std::string &names)
    {
        std::vector<std::string> parsed = childPlannerNames(names, kPortfolioPlannerName);
        if (parsed == childNames_)
            return;
        childNames_ = std::move(parsed);
        forgetChildren();
    }

    std::string PortfolioPlanner::getChildren() const
    {
        if (!childNames_.empty())
            return joinPlannerNames(childNames_);
        // The model's planners, the same before and after setup() (a fallback outside them is
        // added as a child, but it is the `fallback` parameter's, not this one's).
        if (const auto &model = predictor_ ? predictor_ : explicitPredictor_)
            return joinPlannerNames(model->planners());
        return joinPlannerNames(modelPath_.empty() ? ModelRegistry::instance()
                                                         .forSpace(stateSpaceName(*si_->getStateSpace()))
                                                         ->predictor->planners()
                                                   : defaultPortfolio());
    }

    void PortfolioPlanner::setFallback(const std::string &name)
    {
        if (!name.empty() && name != kOmplDefaultFallback)
        {
            if (!plannerFactories().contains(name))
                throw Error("unknown fallback planner '" + name + "' (known: " + kOmplDefaultFallback + ", " +
                            joined(plannerFactories().names()) + ")");
            if (name == kPortfolioPlannerName)
                throw Error("a Portfolio planner cannot be its own fallback");
        }
        fallbackName_ = name;
        cache_.clear(); // cached fallbacks name the old one; the child itself is made on demand
    }

    void PortfolioPlanner::setScheduleFactor(double factor)
    {
        if (!(factor >= 0.0) || !std::isfinite(factor))
            throw Error("schedule_factor must be a finite number >= 0, got " + ompl::toString(factor));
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
            else
                loadModel(modelPath_);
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
        if (!fallbackName_.empty() && fallbackName_ != kOmplDefaultFallback &&
            indexOf(names, fallbackName_) == names.size())
            names.push_back(fallbackName_); // a fallback outside the portfolio still has to run
        children_ = makePlanners(names, si_, pdef_);
        childRegistryNames_ = names;
    }

    std::size_t PortfolioPlanner::ensureChild(const std::string &name)
    {
        const std::size_t index = indexOf(childRegistryNames_, name);
        if (index < children_.size())
            return index;
        ompl::base::PlannerPtr child = makePlanners({name}, si_, pdef_).front();
        children_.push_back(std::move(child));
        childRegistryNames_.push_back(name);
        return children_.size() - 1;
    }

    std::string PortfolioPlanner::omplDefaultPlanner() const
    {
        // What OMPL itself would run for this problem (SimpleSetup without a planner).
        try
        {
            if (pdef_ && pdef_->getGoal())
            {
                const int goalType = static_cast<int>(pdef_->getGoal()->getType());
                auto known = omplDefaultByGoalType_.find(goalType);
                if (known == omplDefaultByGoalType_.end())
                    known = omplDefaultByGoalType_
                                .emplace(goalType,
                                         ompl::tools::SelfConfig::getDefaultPlanner(pdef_->getGoal())->getName())
                                .first;
                if (plannerFactories().contains(known->second))
                    return known->second;
            }
        }
        catch (const std::exception &e)
        {
            OMPL_WARN("%s: OMPL has no default planner for this problem (%s)", getName().c_str(), e.what());
        }
        return "RRTConnect";
    }

    std::string PortfolioPlanner::fallbackPlanner() const
    {
        if (fallbackName_ == kOmplDefaultFallback)
            return omplDefaultPlanner();
        if (!fallbackName_.empty())
            return fallbackName_;
        // Measured on problems the model does not fit (docs/results/out-of-distribution.md):
        // the model's single best planner beat OMPL's default (LBKPIECE1 for SE(3)) 8-23 x there.
        if (predictor_)
        {
            const std::string sbs = predictor_->singleBestPlanner();
            if (indexOf(childRegistryNames_, sbs) < childRegistryNames_.size())
                return sbs;
        }
        return omplDefaultPlanner();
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

    PortfolioPlanner::Selection PortfolioPlanner::select()
    {
        const ompl::time::point start = ompl::time::now();
        Selection selection;
        const std::vector<std::string> &childNames = childRegistryNames_;
        const double unknown = std::numeric_limits<double>::quiet_NaN();
        bool haveKey = false;
        std::uint64_t key = 0;

        try
        {
            if (!predictor_)
                throw Error(predictorError_.empty() ? std::string("no runtime model") : predictorError_);
            const Scene scene = sceneProvider()->sceneFor(*pdef_);
            key = sceneFingerprint(scene);
            haveKey = true;
            const auto hit = cache_.find(key);
            if (hit != cache_.end())
            {
                selection = hit->second;
                selection.cached = true;
                selection.selectionSeconds = ompl::time::seconds(ompl::time::now() - start);
                return selection;
            }
            std::shared_ptr<const RuntimePredictor> predictor = predictor_;
            std::shared_ptr<const Applicability> applicability = applicability_;
            const std::string space = stateSpaceName(*si_->getStateSpace());
            if (!explicitPredictor_ && modelPath_.empty() && !explicitApplicability_)
            {
                // Registered models: the one that fits this scene's kind (planar, arm of robot R).
                const std::string kind = sceneKind(scene);
                const auto &kinds = applicability ? applicability->sceneKinds : std::vector<std::string>{};
                if (std::find(kinds.begin(), kinds.end(), kind) == kinds.end())
                {
                    const auto model = ModelRegistry::instance().find(kind, space);
                    if (!model)
                        throw Error("no registered model fits " + kind + " scenes in " + space +
                                    " spaces (models: " + ModelRegistry::instance().describe() + ")");
                    predictor = model->predictor;
                    applicability = model->applicability;
                }
            }
            if (applicability)
            {
                const std::string outside = applicability->outsideReason(scene, space);
                if (!outside.empty())
                    throw Error(outside);
            }
            std::vector<double> scores = predictor->predict(scene);
            const std::vector<std::string> &modelPlanners = predictor->planners();
            if (predictor->predictsTime() && applicability)
            {
                const std::string absurd = applicability->clampLogSeconds(scores, modelPlanners);
                if (!absurd.empty())
                    throw Error(absurd);
            }
            // The ranking counts each planner's expected timeout cost and may prefer the training
            // split's single best planner (the record's `switch`); the predicted times stay the
            // model's own (schedule slices use them).
            std::vector<double> rankingScores = scores;
            if (applicability)
                applicability->rankingScores(rankingScores, modelPlanners, predictor->predictsTime());
            // Children the model does not know go last, in the order given.
            std::vector<double> childScores(childNames.size(), std::numeric_limits<double>::infinity());
            std::vector<double> childRanking = childScores;
            for (std::size_t i = 0; i < childNames.size(); ++i)
            {
                const std::size_t m = indexOf(modelPlanners, childNames[i]);
                if (m < modelPlanners.size())
                {
                    if (!std::isfinite(scores[m]))
                        throw Error("the model predicted a non-finite score for " + childNames[i]);
                    // Without a record of the label range, times beyond a nanosecond .. a
                    // thousand hours are absurd, not a choice.
                    if (predictor->predictsTime() && !applicability && std::abs(scores[m]) > std::log(1e9))
                        throw Error("the model predicted an absurd time " +
                                    ompl::toString(std::exp(scores[m])) + " s for " + childNames[i]);
                    childScores[i] = scores[m];
                    childRanking[i] = rankingScores[m];
                }
            }
            if (std::none_of(childScores.begin(), childScores.end(),
                             [](double v) { return std::isfinite(v); }))
                throw Error("the model predicts none of the children (" + joinPlannerNames(childNames) + ")");
            for (std::size_t i : rankingOf(childRanking))
            {
                selection.ranking.push_back(childNames[i]);
                selection.predictedSeconds.push_back(
                    predictor->predictsTime() && std::isfinite(childScores[i]) ? std::exp(childScores[i])
                                                                               : unknown);
            }
        }
        catch (const std::exception &e)
        {
            selection = Selection();
            selection.fallbackReason = e.what();
            const std::string fallback = fallbackPlanner();
            ensureChild(fallback);
            selection.ranking.push_back(fallback);
            for (const std::string &name : childNames)
                if (name != fallback)
                    selection.ranking.push_back(name);
            selection.predictedSeconds.assign(selection.ranking.size(), unknown);
        }
        selection.selectionSeconds = ompl::time::seconds(ompl::time::now() - start);
        if (haveKey)
        {
            if (cache_.size() >= kCacheCapacity)
                cache_.clear();
            cache_.emplace(key, selection);
        }
        return selection;
    }

    ompl::base::PlannerStatus PortfolioPlanner::solve(const ompl::base::PlannerTerminationCondition &ptc)
    {
        if (!pdef_)
            throw Error(getName() + ": solve() needs a problem definition (setProblemDefinition)");
        if (!isSetup())
            setup();
        checkValidity();
        lastChild_.reset(); // getPlannerData() reports this solve's child only

        selection_ = select();
        if (!selection_.fallbackReason.empty())
            OMPL_WARN("%s: cannot predict (%s); running %s", getName().c_str(),
                      selection_.fallbackReason.c_str(), selection_.ranking.front().c_str());
        else
            OMPL_DEBUG("%s: chose %s in %.1f us%s", getName().c_str(), selection_.ranking.front().c_str(),
                       1e6 * selection_.selectionSeconds, selection_.cached ? " (cached)" : "");

        auto run = [&](std::size_t rank, const ompl::base::PlannerTerminationCondition &condition)
        {
            const std::string &name = selection_.ranking[rank];
            lastChild_ = children_[ensureChild(name)];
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
        // Checked here, not left to the child: some of OMPL 1.5.2's planners crash on an invalid
        // goal state (FMT dereferences the goal it could not add), and no child could solve it.
        if (const ompl::base::PlannerStatus invalid = invalidStartOrGoal();
            invalid != ompl::base::PlannerStatus::UNKNOWN)
            return invalid;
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
            bool anyCanContinue = false;
            for (std::size_t i = 0; i < scheduled; ++i)
            {
                if (ptc())
                    return status;
                status = run(i, ompl::base::plannerOrTerminationCondition(
                                    ptc, ompl::base::timedPlannerTerminationCondition(slice)));
                if (status == ompl::base::PlannerStatus::EXACT_SOLUTION)
                    return status;
                // An invalid start or goal is the problem's, not the child's: no other slice
                // can change it, and a condition that only stops on a solution would never end.
                if (problemLevelFailure(status))
                    return status;
                anyCanContinue = anyCanContinue || status == ompl::base::PlannerStatus::TIMEOUT ||
                                 status == ompl::base::PlannerStatus::APPROXIMATE_SOLUTION;
            }
            if (!anyCanContinue) // every child crashed or aborted: more rounds would repeat that
                return status;
            slice *= 2.0;
        }
    }

    ompl::base::PlannerStatus PortfolioPlanner::invalidStartOrGoal() const
    {
        auto valid = [this](const ompl::base::State *state)
        { return state != nullptr && si_->satisfiesBounds(state) && si_->isValid(state); };
        bool anyValidStart = false;
        for (unsigned i = 0; i < pdef_->getStartStateCount() && !anyValidStart; ++i)
            anyValidStart = valid(pdef_->getStartState(i));
        if (!anyValidStart)
        {
            OMPL_ERROR("%s: no valid start state (%u given; in collision or out of bounds)",
                       getName().c_str(), pdef_->getStartStateCount());
            return ompl::base::PlannerStatus::INVALID_START;
        }
        if (const auto *goal = dynamic_cast<const ompl::base::GoalState *>(pdef_->getGoal().get()))
            if (!valid(goal->getState()))
            {
                OMPL_ERROR("%s: the goal state is invalid (in collision or out of bounds)",
                           getName().c_str());
                return ompl::base::PlannerStatus::INVALID_GOAL;
            }
        return ompl::base::PlannerStatus::UNKNOWN;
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
        const std::size_t chosenIndex = indexOf(childRegistryNames_, chosen);
        data.properties["chosen planner index INTEGER"] =
            std::to_string(chosenIndex < childRegistryNames_.size() ? chosenIndex : 0);
        data.properties["selection time us REAL"] = ompl::toString(1e6 * selection_.selectionSeconds);
        data.properties["selection cached BOOLEAN"] = selection_.cached ? "1" : "0";
        data.properties["fallback BOOLEAN"] = selection_.fallbackReason.empty() ? "0" : "1";
        if (!selection_.fallbackReason.empty())
            data.properties["fallback reason VARCHAR(512)"] = logValue(selection_.fallbackReason);
        data.properties["children run INTEGER"] = std::to_string(selection_.ran.size());
        data.properties["child solve calls INTEGER"] = std::to_string(selection_.slices);
        for (std::size_t i = 0; i < selection_.ranking.size(); ++i)
            if (std::isfinite(selection_.predictedSeconds[i]))
                data.properties["predicted time " + selection_.ranking[i] + " REAL"] =
                    ompl::toString(selection_.predictedSeconds[i]);
    }
} // namespace ompl_portfolio
