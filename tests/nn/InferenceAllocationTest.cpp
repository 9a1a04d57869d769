// SPDX-License-Identifier: BSD-3-Clause
// Inference must not touch the heap once warmed up (it runs inside every solve() call). Counted by
// support/AllocationCounter.
#include "ompl_portfolio/nn/GnnModel.h"
#include "ompl_portfolio/problems/Nav2dGenerator.h"

#include "support/AllocationCounter.h"

#include <gtest/gtest.h>

using ompl_portfolio::test::allocationCount;

class Inference : public ::testing::TestWithParam<bool>
{
};

TEST_P(Inference, AllocatesNothingAfterWarmUp)
{
    using namespace ompl_portfolio;
    const bool means = GetParam();
    GnnArchitecture a;
    if (means)
    {
        a.aggregation = Aggregation::Mean;
        a.readout = Readout::Mean;
    }
    a.edgeConv = {{64, 64}, {32, 32}};
    a.head = {64};
    a.outputs = 4;
    GnnModel model(a, GraphOptions{}, PredictionTask::Regress, {"RRT", "RRTConnect", "TRRT", "LazyRRT"});
    model.network().initialize(1);
    std::vector<WorkspaceGraph> graphs;
    for (std::uint64_t i = 0; i < 50; ++i)
        graphs.push_back(buildGraph(Nav2dGenerator().generate(4, i).scene(), GraphOptions{}));

    double scores[4];
    for (const WorkspaceGraph &g : graphs) // warm-up: scratch grows to the largest graph
        model.predictGraph(g, scores);
    const long before = allocationCount();
    for (int repeat = 0; repeat < 3; ++repeat)
        for (const WorkspaceGraph &g : graphs)
            model.predictGraph(g, scores);
    const long during = allocationCount() - before;
    EXPECT_EQ(during, 0) << "heap allocations during warmed-up inference";
    // The counter does see allocations: building a graph makes its matrices and edge lists.
    const long beforeGraph = allocationCount();
    const WorkspaceGraph extra = buildGraph(Nav2dGenerator().generate(4, 99).scene(), GraphOptions{});
    EXPECT_GT(allocationCount() - beforeGraph, 0);
    EXPECT_GT(extra.nodes(), 0);
    EXPECT_TRUE(std::isfinite(scores[0]));
}

// Sum aggregation and readout (the paper's), and means (their scale factors live in the scratch).
INSTANTIATE_TEST_SUITE_P(SumsAndMeans, Inference, ::testing::Values(false, true));
