// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_portfolio/baselines/SimpleBaselines.h"

#include "ompl_portfolio/core/Error.h"
#include "ompl_portfolio/core/Hash.h"
#include "ompl_portfolio/core/SplitMix64.h"
#include "ompl_portfolio/nn/train/FitOptions.h"

namespace ompl_portfolio
{
    LeastObstaclesPredictor::LeastObstaclesPredictor(std::vector<std::string> planners)
        : planners_(std::move(planners))
    {
        if (planners_.empty())
            throw Error("least-obstacles predictor: no planners");
    }

    std::vector<double> LeastObstaclesPredictor::predict(const Scene &scene) const
    {
        return std::vector<double>(planners_.size(), static_cast<double>(scene.count(ObjectKind::Obstacle)));
    }

    RandomPredictor::RandomPredictor(std::vector<std::string> planners, std::uint64_t seed)
        : planners_(std::move(planners)), seed_(seed)
    {
        if (planners_.empty())
            throw Error("random predictor: no planners");
    }

    std::vector<double> RandomPredictor::predict(const Scene &scene) const
    {
        SplitMix64 rng(mix64(seed_) ^ sceneFingerprint(scene));
        std::vector<double> scores(planners_.size());
        for (double &s : scores)
            s = rng.unit();
        return scores;
    }

    SingleBestPredictor SingleBestPredictor::fromTraining(const RuntimeDataset &dataset,
                                                          const std::vector<std::size_t> &train)
    {
        SingleBestPredictor predictor;
        predictor.planners_ = dataset.planners;
        predictor.ranking_ = singleBestRanking(dataset, train);
        predictor.scores_.resize(predictor.ranking_.size());
        for (std::size_t place = 0; place < predictor.ranking_.size(); ++place)
            predictor.scores_[predictor.ranking_[place]] = static_cast<double>(place);
        return predictor;
    }

    std::vector<double> SingleBestPredictor::predict(const Scene &) const
    {
        return scores_;
    }

    OraclePredictor::OraclePredictor(const RuntimeDataset &dataset) : planners_(dataset.planners)
    {
        if (planners_.empty())
            throw Error("oracle: no planners");
        for (const LabelledProblem &lp : dataset.problems)
        {
            std::vector<double> logTimes;
            for (double t : lp.meanSeconds)
                logTimes.push_back(logTimeTarget(t));
            const auto [it, added] = logTimes_.emplace(sceneFingerprint(lp.problem->scene()), logTimes);
            if (!added && it->second != logTimes)
                throw Error("oracle: problem '" + lp.problem->id() +
                            "' has the scene of another problem but different labels");
        }
    }

    std::vector<double> OraclePredictor::predict(const Scene &scene) const
    {
        const auto it = logTimes_.find(sceneFingerprint(scene));
        if (it == logTimes_.end())
            throw Error("oracle: the scene is not one of its labelled problems");
        return it->second;
    }
} // namespace ompl_portfolio
