// SPDX-License-Identifier: BSD-3-Clause
// Latency of one 2D selection query on one core: building the workspace graph from a nav2d
// scene, the EdgeConv forward pass, and both together (what PortfolioPlanner pays per solve),
// for the compact default size and the paper's size. Run: build/bin/bench_inference
#include "ompl_portfolio/graph/WorkspaceGraph.h"
#include "ompl_portfolio/nn/DefaultModel.h"
#include "ompl_portfolio/nn/GnnModel.h"
#include "ompl_portfolio/problems/Nav2dGenerator.h"

#include <benchmark/benchmark.h>

using namespace ompl_portfolio;

namespace
{
    std::vector<Scene> scenes()
    {
        std::vector<Scene> result;
        const Nav2dGenerator generator;
        for (std::uint64_t i = 0; i < 64; ++i)
            result.push_back(generator.generate(2026, i).scene());
        return result;
    }

    GnnModel model(const std::vector<std::vector<int>> &edgeConv, const std::vector<int> &head)
    {
        GnnArchitecture a;
        a.edgeConv = edgeConv;
        a.head = head;
        a.outputs = 4;
        a.aggregation = Aggregation::Mean; // what `train` uses by default
        a.readout = Readout::Mean;
        GnnModel m(a, GraphOptions{}, PredictionTask::Regress, {"RRT", "RRTConnect", "TRRT", "LazyRRT"});
        m.network().initialize(1);
        return m;
    }

    const std::vector<std::vector<int>> kCompact{{64, 64}, {32, 32}}, kPaper{{512, 512}, {256, 256}};

    void BM_BuildGraph(benchmark::State &state)
    {
        const auto s = scenes();
        std::size_t i = 0;
        for (auto _ : state)
            benchmark::DoNotOptimize(buildGraph(s[i++ % s.size()], GraphOptions{}));
    }

    void forwardOnly(benchmark::State &state, const GnnModel &m)
    {
        std::vector<WorkspaceGraph> graphs;
        for (const Scene &s : scenes())
            graphs.push_back(buildGraph(s, GraphOptions{}));
        double scores[4];
        std::size_t i = 0;
        for (auto _ : state)
        {
            m.predictGraph(graphs[i++ % graphs.size()], scores);
            benchmark::DoNotOptimize(scores);
        }
    }

    void wholeQuery(benchmark::State &state, const RuntimePredictor &m)
    {
        const auto s = scenes();
        std::size_t i = 0;
        for (auto _ : state)
            benchmark::DoNotOptimize(m.predict(s[i++ % s.size()]));
    }

    void BM_ForwardCompact(benchmark::State &state)
    {
        forwardOnly(state, model(kCompact, {64}));
    }
    void BM_ForwardPaper(benchmark::State &state)
    {
        forwardOnly(state, model(kPaper, {512}));
    }
    void BM_QueryCompact(benchmark::State &state)
    {
        wholeQuery(state, model(kCompact, {64}));
    }
    void BM_QueryPaper(benchmark::State &state)
    {
        wholeQuery(state, model(kPaper, {512}));
    }
    // The model compiled into the library: what a PortfolioPlanner pays per solve by default.
    void BM_QueryDefaultModel(benchmark::State &state)
    {
        wholeQuery(state, *defaultPredictor());
    }
} // namespace

BENCHMARK(BM_BuildGraph)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ForwardCompact)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ForwardPaper)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_QueryCompact)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_QueryPaper)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_QueryDefaultModel)->Unit(benchmark::kMicrosecond);
BENCHMARK_MAIN();
