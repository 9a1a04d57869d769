// SPDX-License-Identifier: BSD-3-Clause
// What PortfolioPlanner::solve() pays before a child runs (scene, applicability check, graph,
// network; or the cache lookup), cold (a scene not seen before) and cached (a problem seen
// before: ompl::tools::Benchmark's runs after the first), in the calling thread and in a new
// thread per solve as ompl::tools::Benchmark runs it. The time is the planner's own measurement
// (lastSelection().selectionSeconds), so thread start-up is not counted.
// Run: build/bin/bench_selection
#include "ompl_portfolio/planning/PortfolioPlanner.h"
#include "ompl_portfolio/problems/Nav2dGenerator.h"
#include "ompl_portfolio/problems/Nav2dSetup.h"
#include "ompl_portfolio/scene/RigidBodySceneProvider.h"

#include <ompl/util/Console.h>

#include <benchmark/benchmark.h>

#include <thread>

using namespace ompl_portfolio;

namespace
{
    void selection(benchmark::State &state, bool cached, bool newThread)
    {
        ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
        const Nav2dProblem problem = Nav2dGenerator().generate(9001, 3);
        const Nav2dPlanningContext context = makePlanningContext(problem);
        const auto provider = makeNav2dSceneProvider(problem);
        PortfolioPlanner planner(context.si);
        planner.setSceneProvider(provider);
        planner.setProblemDefinition(context.pdef);
        planner.setup();
        const auto stop = ompl::base::plannerAlwaysTerminatingCondition(); // selection only, no child
        planner.solve(stop);
        for (auto _ : state)
        {
            if (!cached)
                planner.setSceneProvider(provider); // forgets the cached decisions
            if (newThread)
                std::thread([&] { planner.solve(stop); }).join();
            else
                planner.solve(stop);
            if (planner.lastSelection().cached != cached || !planner.lastSelection().fallbackReason.empty())
                state.SkipWithError("unexpected selection");
            state.SetIterationTime(planner.lastSelection().selectionSeconds);
        }
    }

    void BM_SelectionCold(benchmark::State &state)
    {
        selection(state, false, false);
    }
    void BM_SelectionCached(benchmark::State &state)
    {
        selection(state, true, false);
    }
    void BM_SelectionColdNewThread(benchmark::State &state)
    {
        selection(state, false, true);
    }
    void BM_SelectionCachedNewThread(benchmark::State &state)
    {
        selection(state, true, true);
    }
} // namespace

BENCHMARK(BM_SelectionCold)->UseManualTime()->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_SelectionCached)->UseManualTime()->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_SelectionColdNewThread)->UseManualTime()->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_SelectionCachedNewThread)->UseManualTime()->Unit(benchmark::kMicrosecond);
BENCHMARK_MAIN();
