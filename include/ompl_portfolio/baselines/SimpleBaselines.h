// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include "ompl_portfolio/dataset/RuntimeDataset.h"
#include "ompl_portfolio/nn/RuntimePredictor.h"

#include <cstdint>
#include <string>
#include <unordered_map>
#include <vector>

namespace ompl_portfolio
{
    /// The paper's "least obstacles" baseline: every planner's score is the scene's obstacle
    /// count, so it ranks *problems* (fewer obstacles = expected easier) and has no opinion on
    /// planners (all scores equal: rankingOf() keeps planner order). Not a time prediction.
    class LeastObstaclesPredictor : public RuntimePredictor
    {
    public:
        explicit LeastObstaclesPredictor(std::vector<std::string> planners);

        const std::vector<std::string> &planners() const override { return planners_; }
        bool predictsTime() const override { return false; }
        std::vector<double> predict(const Scene &scene) const override;

    private:
        std::vector<std::string> planners_;
    };

    /// The paper's "random" baseline: scores uniform in [0, 1), drawn from a stream seeded by
    /// (seed, sceneFingerprint(scene)). Deterministic *per scene*: the same scene always gets the
    /// same scores, whatever the call order or thread, and predict() keeps no state (thread-safe).
    /// Random across problems and planners, so it ranks both at random.
    class RandomPredictor : public RuntimePredictor
    {
    public:
        RandomPredictor(std::vector<std::string> planners, std::uint64_t seed);

        const std::vector<std::string> &planners() const override { return planners_; }
        bool predictsTime() const override { return false; }
        std::vector<double> predict(const Scene &scene) const override;

    private:
        std::vector<std::string> planners_;
        std::uint64_t seed_;
    };

    /// The single best solver (SBS, "always RRTConnect" in the paper): one fixed planner ranking
    /// for every scene, by total mean time over the given training problems (lowest first; ties
    /// keep dataset planner order). Scores are the planners' places in that ranking (0 = best).
    class SingleBestPredictor : public RuntimePredictor
    {
    public:
        /// Throws Error if `train` is empty or holds an index outside the dataset.
        static SingleBestPredictor fromTraining(const RuntimeDataset &dataset,
                                                const std::vector<std::size_t> &train);

        const std::vector<std::string> &planners() const override { return planners_; }
        bool predictsTime() const override { return false; }
        std::vector<double> predict(const Scene &scene) const override;
        /// Planner indices, best first.
        const std::vector<std::size_t> &fixedRanking() const { return ranking_; }

    private:
        SingleBestPredictor() = default;
        std::vector<std::string> planners_;
        std::vector<std::size_t> ranking_;
        std::vector<double> scores_;
    };

    /// The oracle (the virtual best solver): for a labelled problem's scene, the true log mean time of
    /// every planner (logTimeTarget()). Scenes are recognised by sceneFingerprint(); predict()
    /// throws Error for a scene that is not in the dataset it was built from.
    class OraclePredictor : public RuntimePredictor
    {
    public:
        /// Throws Error if two problems of the dataset have the same scene but different labels.
        explicit OraclePredictor(const RuntimeDataset &dataset);

        const std::vector<std::string> &planners() const override { return planners_; }
        bool predictsTime() const override { return true; }
        std::vector<double> predict(const Scene &scene) const override;

    private:
        std::vector<std::string> planners_;
        std::unordered_map<std::uint64_t, std::vector<double>> logTimes_;
    };
} // namespace ompl_portfolio
