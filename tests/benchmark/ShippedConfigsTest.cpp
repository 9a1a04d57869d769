// SPDX-License-Identifier: BSD-3-Clause
// The .cfg files the project ships: every one loads and passes the runner's checks, and on the
// out-of-distribution ones (benchmark_configs/ood/) the portfolio falls back on every run.
#include "ompl_portfolio/benchmark/BenchmarkExperiments.h"
#include "ompl_portfolio/planning/PortfolioPlanner.h"
#include "support/Sqlite.h"
#include "support/TempDirectory.h"

#include <ompl/util/Console.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

using namespace ompl_portfolio;
namespace fs = std::filesystem;

namespace
{
    const fs::path kConfigs = fs::path(OMPL_PORTFOLIO_SOURCE_DIR) / "benchmark_configs";

    std::vector<fs::path> shippedConfigs(const fs::path &folder)
    {
        std::vector<fs::path> configs;
        for (const auto &entry : fs::recursive_directory_iterator(folder))
            // meshes/*/problem.cfg are OMPL.app [problem] sections for mesh exports, not benchmarks
            if (entry.path().extension() == ".cfg" && entry.path().parent_path().parent_path().filename() != "meshes")
                configs.push_back(entry.path());
        std::sort(configs.begin(), configs.end());
        return configs;
    }
} // namespace

TEST(ShippedConfigs, EveryConfigLoadsAndPassesTheRunnersChecks)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    const std::vector<fs::path> configs = shippedConfigs(kConfigs);
    ASSERT_GE(configs.size(), 10u);
    for (const fs::path &path : configs)
    {
        SCOPED_TRACE(path.string());
        const BenchmarkConfig config = loadBenchmarkConfig(path.string());
        const std::vector<BenchmarkExperiment> experiments = experimentsOf(config);
        EXPECT_FALSE(experiments.empty());
        EXPECT_NO_THROW(checkBenchmarkExperiments(experiments, plannerInstancesOf(config), limitsOf(config),
                                                  [](const std::string &) {}));
    }
}

TEST(ShippedConfigs, OnTheOutOfDistributionConfigsThePortfolioFallsBackOnEveryRun)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    test::TempDirectory dir;
    const std::vector<fs::path> configs = shippedConfigs(kConfigs / "ood");
    ASSERT_GE(configs.size(), 3u); // arm, rigid_body, window_room, ...
    for (const fs::path &path : configs)
    {
        SCOPED_TRACE(path.string());
        const BenchmarkConfig config = loadBenchmarkConfig(path.string());
        std::vector<BenchmarkExperiment> experiments = experimentsOf(config);
        experiments.resize(1); // the decision, not the statistics
        std::vector<PlannerInstance> portfolios;
        for (const PlannerInstance &planner : plannerInstancesOf(config))
            if (planner.type == kPortfolioPlannerName)
                portfolios.push_back(planner);
        ASSERT_FALSE(portfolios.empty());
        BenchmarkLimits limits = limitsOf(config);
        limits.runCount = 2;
        limits.timeLimitSeconds = 1.0;
        const std::string out = dir.file(path.stem().string());
        const auto logs = runBenchmarks(experiments, portfolios, limits, out);
        writeStatisticsDatabase(logs, out + "/benchmark.db");
        test::SqliteConnection db(out + "/benchmark.db", true);
        const long long runs = static_cast<long long>(portfolios.size() * limits.runCount);
        EXPECT_EQ(db.integer("SELECT count(*) FROM runs"), runs);
        EXPECT_EQ(db.integer("SELECT count(*) FROM runs WHERE fallback = 1 AND fallback_reason IS NOT NULL"), runs);
        // The default fallback is the model's single best planner; `fallback = ompl-default` runs
        // OMPL's own choice for the space (SelfConfig::getDefaultPlanner), never a model's pick.
        auto chosen = [&](const std::string &portfolio)
        {
            return db.rows("SELECT DISTINCT chosen_planner FROM runs JOIN plannerConfigs ON runs.plannerid = "
                           "plannerConfigs.id WHERE plannerConfigs.name = 'geometric_" + portfolio + "'");
        };
        const auto plain = chosen("Portfolio");
        ASSERT_EQ(plain.size(), 1u);
        EXPECT_EQ(plain.at(0).at(0), "RRTConnect");
        if (portfolios.size() > 1)
        {
            const auto omplDefault = chosen("Portfolio-ompl-default");
            ASSERT_EQ(omplDefault.size(), 1u);
            EXPECT_EQ(omplDefault.at(0).at(0), "LBKPIECE1"); // SE(3) and the arms' joint spaces have projections
        }
    }
}
