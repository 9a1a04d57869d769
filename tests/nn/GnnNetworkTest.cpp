// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_portfolio/core/SplitMix64.h"
#include "ompl_portfolio/nn/GnnNetwork.h"

#include <gtest/gtest.h>

#include <cmath>
#include <tuple>

using namespace ompl_portfolio;

namespace
{
    WorkspaceGraph randomGraph(SplitMix64 &rng, int nodes, int features, int k)
    {
        WorkspaceGraph g;
        g.features.resize(nodes, features);
        for (int i = 0; i < g.features.size(); ++i)
            g.features.data()[i] = static_cast<float>(rng.uniform(-1.0, 1.0));
        for (int v = 0; v < nodes; ++v)
            for (int j = 1; j <= k; ++j)
            {
                g.source.push_back((v + j) % nodes);
                g.target.push_back(v);
            }
        return g;
    }

    GnnArchitecture smallArchitecture(bool withBranch)
    {
        GnnArchitecture a;
        a.nodeFeatures = 5;
        a.edgeConv = {{6, 4}, {3}};
        a.head = {5};
        a.outputs = 3;
        if (withBranch)
        {
            a.globalInputs = 2;
            a.globalBranch = {4, 3};
        }
        return a;
    }

    /// Loss = sum of weights .* outputs: its output gradient is the weights themselves.
    double weightedSum(const Eigen::MatrixXf &outputs, const Eigen::MatrixXf &weights)
    {
        return static_cast<double>(outputs.cwiseProduct(weights).sum());
    }
} // namespace

/// With or without the global branch, the aggregation, the readout.
class GnnGradient : public ::testing::TestWithParam<std::tuple<bool, Aggregation, Readout>>
{
};

// Every parameter's analytic gradient (all EdgeConv layers, the split first map, the later MLP
// layers, the global branch, the head) against central finite differences, for every
// aggregation and readout.
TEST_P(GnnGradient, MatchesFiniteDifferencesForEveryParameter)
{
    const auto [withBranch, aggregation, readout] = GetParam();
    SplitMix64 rng(42);
    GnnArchitecture architecture = smallArchitecture(withBranch);
    architecture.aggregation = aggregation;
    architecture.readout = readout;
    GnnNetwork network(architecture);
    network.initialize(7);
    // Non-zero biases so their gradients are tested away from the initial point.
    for (float &p : network.parameters())
        p += static_cast<float>(rng.uniform(-0.1, 0.1));

    GraphBatch batch;
    for (int g = 0; g < 3; ++g)
    {
        Eigen::VectorXf global(withBranch ? 2 : 0);
        for (int i = 0; i < global.size(); ++i)
            global[i] = static_cast<float>(rng.uniform(-1, 1));
        WorkspaceGraph graph = randomGraph(rng, 4 + g, 5, 2);
        if (g == 1)
        {
            // Uneven in-degrees (3 at node 0) so the mean's per-node divisor matters.
            graph.source.push_back(3);
            graph.target.push_back(0);
        }
        batch.add(graph, global);
    }
    Eigen::MatrixXf weights(3, 3);
    for (int i = 0; i < weights.size(); ++i)
        weights.data()[i] = static_cast<float>(rng.uniform(-1, 1));

    std::vector<float> gradient(network.parameters().size(), 0.0f);
    network.backward(
        batch, [&](const Eigen::MatrixXf &) { return weights; }, gradient);

    // Small enough that a perturbation rarely crosses SELU's kink at 0 (its slope jumps from
    // lambda * alpha to lambda there), large enough for float rounding. When a pre-activation
    // lies within the perturbation of the kink, the central difference mixes both slopes; then
    // the one-sided difference that stays on one side must match instead (it happens for one
    // hidden head unit of one of the configurations here).
    const float eps = 5e-4f;
    const double base = weightedSum(network.forward(batch), weights);
    int checked = 0;
    for (std::size_t i = 0; i < network.parameters().size(); ++i)
    {
        float &p = network.parameters()[i];
        const float saved = p;
        p = saved + eps;
        const double plus = weightedSum(network.forward(batch), weights);
        p = saved - eps;
        const double minus = weightedSum(network.forward(batch), weights);
        p = saved;
        const double numeric = (plus - minus) / (2.0 * eps);
        const double tolerance = 3e-3 + 2e-2 * std::abs(numeric);
        if (std::abs(gradient[i] - numeric) > tolerance)
        {
            const double right = (plus - base) / eps, left = (base - minus) / eps;
            EXPECT_LT(std::min(std::abs(gradient[i] - right), std::abs(gradient[i] - left)),
                      6e-3 + 2e-2 * std::abs(gradient[i]))
                << "parameter " << i << ": analytic " << gradient[i] << ", central " << numeric << ", right "
                << right << ", left " << left;
        }
        ++checked;
    }
    EXPECT_EQ(checked, static_cast<int>(network.parameters().size()));
}

INSTANTIATE_TEST_SUITE_P(BranchAggregationReadout, GnnGradient,
                         ::testing::Combine(::testing::Values(false, true),
                                            ::testing::Values(Aggregation::Sum, Aggregation::Mean),
                                            ::testing::Values(Readout::Sum, Readout::Mean, Readout::Sqrt)),
                         [](const auto &info)
                         {
                             return std::string(std::get<0>(info.param) ? "Branch" : "NoBranch") + "_" +
                                    toString(std::get<1>(info.param)) + "Aggregation_" +
                                    toString(std::get<2>(info.param)) + "Readout";
                         });

TEST(GnnNetwork, MeanAggregationAndReadoutDivideTheSums)
{
    // One EdgeConv layer with a one-layer MLP and an identity head: the output is the readout.
    SplitMix64 rng(9);
    WorkspaceGraph g = randomGraph(rng, 5, 3, 2);
    g.source.push_back(4); // node 0 gets a third message
    g.target.push_back(0);
    for (Aggregation aggregation : {Aggregation::Sum, Aggregation::Mean})
        for (Readout readout : {Readout::Sum, Readout::Mean, Readout::Sqrt})
        {
            GnnArchitecture a;
            a.nodeFeatures = 3;
            a.edgeConv = {{4}};
            a.head = {};
            a.outputs = 4;
            a.aggregation = aggregation;
            a.readout = readout;
            GnnNetwork network(a);
            network.initialize(3);
            std::vector<float> &p = network.parameters();
            const std::size_t headWeight = p.size() - 4 - 16;
            for (int r = 0; r < 4; ++r)
                for (int c = 0; c < 4; ++c)
                    p[headWeight + static_cast<std::size_t>(c * 4 + r)] = r == c ? 1.0f : 0.0f;
            for (std::size_t i = p.size() - 4; i < p.size(); ++i)
                p[i] = 0.0f;
            const Eigen::Map<const Eigen::MatrixXf> wSelf(p.data(), 4, 3), wNbr(p.data() + 12, 4, 3);
            const Eigen::Map<const Eigen::VectorXf> b(p.data() + 24, 4);

            Eigen::MatrixXf sums = Eigen::MatrixXf::Zero(5, 4);
            Eigen::VectorXf degree = Eigen::VectorXf::Zero(5);
            for (int e = 0; e < g.edges(); ++e)
            {
                const Eigen::VectorXf z = wSelf * g.features.row(g.target[e]).transpose() +
                                          wNbr * g.features.row(g.source[e]).transpose() + b;
                for (int i = 0; i < 4; ++i)
                    sums(g.target[e], i) +=
                        z[i] > 0 ? kSeluLambda * z[i] : kSeluLambda * kSeluAlpha * (std::exp(z[i]) - 1.0f);
                degree[g.target[e]] += 1.0f;
            }
            Eigen::VectorXf expected = Eigen::VectorXf::Zero(4);
            for (int v = 0; v < 5; ++v)
            {
                Eigen::VectorXf node = sums.row(v).transpose();
                if (aggregation == Aggregation::Mean)
                    node /= degree[v];
                expected += node;
            }
            if (readout == Readout::Mean)
                expected /= 5.0f;
            if (readout == Readout::Sqrt)
                expected /= std::sqrt(5.0f);
            float out[4];
            network.forward(g, nullptr, out);
            for (int i = 0; i < 4; ++i)
                EXPECT_NEAR(out[i], expected[i], 1e-5f)
                    << toString(aggregation) << " aggregation, " << toString(readout) << " readout";
        }
}

TEST(GnnNetwork, AggregationAndReadoutNamesRoundTrip)
{
    for (Aggregation a : {Aggregation::Sum, Aggregation::Mean})
        EXPECT_EQ(aggregationFromString(toString(a)), a);
    for (Readout r : {Readout::Sum, Readout::Mean, Readout::Sqrt})
        EXPECT_EQ(readoutFromString(toString(r)), r);
    EXPECT_ANY_THROW(aggregationFromString("max"));
    EXPECT_ANY_THROW(readoutFromString("Mean"));
}

TEST(GnnNetwork, SplitFirstLayerEqualsThePapersEdgeFunction)
{
    // One EdgeConv layer with a one-layer MLP: h_v' = sum_u selu(W [h_v; h_u - h_v] + b).
    GnnArchitecture a;
    a.nodeFeatures = 3;
    a.edgeConv = {{4}};
    a.head = {};
    a.outputs = 4;
    GnnNetwork network(a);
    network.initialize(3);
    // Make the head the identity so the output is the readout (the sum over nodes).
    std::vector<float> &p = network.parameters();
    const std::size_t headWeight = p.size() - 4 - 16;
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c)
            p[headWeight + static_cast<std::size_t>(c * 4 + r)] = r == c ? 1.0f : 0.0f;
    for (std::size_t i = p.size() - 4; i < p.size(); ++i)
        p[i] = 0.0f;
    const Eigen::Map<const Eigen::MatrixXf> wSelf(p.data(), 4, 3), wNbr(p.data() + 12, 4, 3);
    const Eigen::Map<const Eigen::VectorXf> b(p.data() + 24, 4);

    SplitMix64 rng(9);
    const WorkspaceGraph g = randomGraph(rng, 5, 3, 2);
    // W = [W1 W2] with W1 - W2 = W_self and W2 = W_nbr.
    const Eigen::MatrixXf w1 = wSelf + wNbr, w2 = wNbr;
    Eigen::VectorXf expected = Eigen::VectorXf::Zero(4);
    for (int e = 0; e < g.edges(); ++e)
    {
        const Eigen::VectorXf hv = g.features.row(g.target[e]).transpose();
        const Eigen::VectorXf hu = g.features.row(g.source[e]).transpose();
        const Eigen::VectorXf z = w1 * hv + w2 * (hu - hv) + b;
        for (int i = 0; i < 4; ++i)
            expected[i] += z[i] > 0 ? kSeluLambda * z[i] : kSeluLambda * kSeluAlpha * (std::exp(z[i]) - 1.0f);
    }
    float out[4];
    network.forward(g, nullptr, out);
    for (int i = 0; i < 4; ++i)
        EXPECT_NEAR(out[i], expected[i], 1e-5f);
}

TEST(GnnNetwork, SingleGraphInferenceMatchesTheBatchedForward)
{
    for (const auto &[aggregation, readout] :
         {std::pair{Aggregation::Sum, Readout::Sum}, std::pair{Aggregation::Mean, Readout::Mean},
          std::pair{Aggregation::Mean, Readout::Sqrt}})
    {
        SplitMix64 rng(5);
        GnnArchitecture architecture = smallArchitecture(false);
        architecture.aggregation = aggregation;
        architecture.readout = readout;
        GnnNetwork network(architecture);
        network.initialize(11);
        std::vector<WorkspaceGraph> graphs;
        GraphBatch batch;
        for (int g = 0; g < 4; ++g)
        {
            graphs.push_back(randomGraph(rng, 3 + 2 * g, 5, 2));
            batch.add(graphs.back());
        }
        const Eigen::MatrixXf batched = network.forward(batch);
        // Alternate sizes so the thread-local scratch is reused at different sizes.
        for (int repeat = 0; repeat < 2; ++repeat)
            for (int g = 3; g >= 0; --g)
            {
                float out[3];
                network.forward(graphs[static_cast<std::size_t>(g)], nullptr, out);
                for (int i = 0; i < 3; ++i)
                    EXPECT_NEAR(out[i], batched(g, i), 1e-5f) << "graph " << g;
            }
    }
}

TEST(GnnNetwork, InitialisationIsSeeded)
{
    GnnNetwork a(smallArchitecture(true)), b(smallArchitecture(true)), c(smallArchitecture(true));
    a.initialize(1);
    b.initialize(1);
    c.initialize(2);
    EXPECT_EQ(a.parameters(), b.parameters());
    EXPECT_NE(a.parameters(), c.parameters());
}

TEST(GnnNetwork, RejectsInconsistentArchitectures)
{
    GnnArchitecture a = smallArchitecture(false);
    a.edgeConv = {};
    EXPECT_ANY_THROW(GnnNetwork{a});
    a = smallArchitecture(false);
    a.globalInputs = 3; // inputs without a branch
    EXPECT_ANY_THROW(GnnNetwork{a});
    a = smallArchitecture(false);
    a.head = {0};
    EXPECT_ANY_THROW(GnnNetwork{a});
}
