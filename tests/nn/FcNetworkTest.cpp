// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_portfolio/core/SplitMix64.h"
#include "ompl_portfolio/nn/FcNetwork.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace ompl_portfolio;

namespace
{
    FcArchitecture smallArchitecture()
    {
        FcArchitecture a;
        a.gridInputs = 9;
        a.gridBranch = {5, 4};
        a.poseInputs = 6;
        a.poseBranch = {3, 2};
        a.trunk = {4, 3};
        a.outputs = 3;
        return a;
    }

    Eigen::MatrixXf randomMatrix(SplitMix64 &rng, int rows, int cols)
    {
        Eigen::MatrixXf m(rows, cols);
        for (int i = 0; i < m.size(); ++i)
            m.data()[i] = static_cast<float>(rng.uniform(-1.0, 1.0));
        return m;
    }

    float selu(float x)
    {
        return x > 0 ? kSeluLambda * x : kSeluLambda * kSeluAlpha * (std::exp(x) - 1.0f);
    }
} // namespace

// Every parameter's analytic gradient (both branches, the trunk, the output layer) against
// central finite differences of a weighted sum of the outputs.
TEST(FcNetwork, GradientMatchesFiniteDifferencesForEveryParameter)
{
    SplitMix64 rng(42);
    FcNetwork network(smallArchitecture());
    network.initialize(7);
    // Non-zero biases so their gradients are tested away from the initial point.
    for (float &p : network.parameters())
        p += static_cast<float>(rng.uniform(-0.1, 0.1));
    const Eigen::MatrixXf grids = randomMatrix(rng, 4, 9), poses = randomMatrix(rng, 4, 6);
    const Eigen::MatrixXf weights = randomMatrix(rng, 4, 3);

    std::vector<float> gradient(network.parameters().size(), 0.0f);
    network.backward(
        grids, poses, [&](const Eigen::MatrixXf &) { return weights; }, gradient);

    // Small enough that a perturbation rarely crosses SELU's kink at 0 (5e-4 does for this seed),
    // large enough for float rounding.
    const float eps = 1e-4f;
    for (std::size_t i = 0; i < network.parameters().size(); ++i)
    {
        float &p = network.parameters()[i];
        const float saved = p;
        p = saved + eps;
        const double plus = network.forward(grids, poses).cwiseProduct(weights).sum();
        p = saved - eps;
        const double minus = network.forward(grids, poses).cwiseProduct(weights).sum();
        p = saved;
        const double numeric = (plus - minus) / (2.0 * eps);
        EXPECT_NEAR(gradient[i], numeric, 3e-3 + 2e-2 * std::abs(numeric)) << "parameter " << i;
    }
    // 9*5+5 + 5*4+4 + 6*3+3 + 3*2+2 + 6*4+4 + 4*3+3 + 3*3+3
    EXPECT_EQ(network.parameters().size(), 50u + 24u + 21u + 8u + 28u + 15u + 12u);
}

// The documented layout and function, by hand: one layer per stack, identity-free weights.
TEST(FcNetwork, ComputesTheDocumentedFunction)
{
    FcArchitecture a;
    a.gridInputs = 2;
    a.gridBranch = {1};
    a.poseInputs = 1;
    a.poseBranch = {1};
    a.trunk = {};
    a.outputs = 1;
    FcNetwork network(a);
    // grid W (1x2), b; pose W (1x1), b; output W (1x2), b.
    network.parameters() = {0.5f, -1.0f, 0.25f, 2.0f, -0.5f, 1.5f, -3.0f, 0.125f};
    Eigen::MatrixXf grid(1, 2), pose(1, 1);
    grid << 1.0f, 2.0f;
    pose << 0.75f;
    const float g = selu(0.5f * 1.0f - 1.0f * 2.0f + 0.25f); // -1.25: the negative branch
    const float q = selu(2.0f * 0.75f - 0.5f);               // 1.0
    EXPECT_NEAR(network.forward(grid, pose)(0, 0), 1.5f * g - 3.0f * q + 0.125f, 1e-6f);
}

TEST(FcNetwork, InitialisationIsSeededAndBadShapesAreRejected)
{
    FcNetwork a(smallArchitecture()), b(smallArchitecture()), c(smallArchitecture());
    a.initialize(1);
    b.initialize(1);
    c.initialize(2);
    EXPECT_EQ(a.parameters(), b.parameters());
    EXPECT_NE(a.parameters(), c.parameters());

    FcArchitecture bad = smallArchitecture();
    bad.gridBranch = {};
    EXPECT_ANY_THROW(FcNetwork{bad});
    bad = smallArchitecture();
    bad.trunk = {0};
    EXPECT_ANY_THROW(FcNetwork{bad});
    EXPECT_ANY_THROW(a.forward(Eigen::MatrixXf::Zero(1, 8), Eigen::MatrixXf::Zero(1, 6)));
}
