// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_portfolio/nn/FcNetwork.h"

#include "ompl_portfolio/core/Error.h"
#include "ompl_portfolio/core/SplitMix64.h"
#include "Dense.h"

namespace ompl_portfolio
{
    namespace
    {
        /// Pre- and post-activation of each layer of a stack of dense layers.
        struct StackTrace
        {
            std::vector<Eigen::MatrixXf> pre, post;
        };

        /// Runs `layers` on `x`, SELU after each layer except the last when `linearLast`.
        void stackForward(const std::vector<DenseLayer> &layers, const std::vector<float> &parameters,
                          const Eigen::MatrixXf &x, bool linearLast, StackTrace &t)
        {
            t.pre.resize(layers.size());
            t.post.resize(layers.size());
            const Eigen::MatrixXf *input = &x;
            for (std::size_t j = 0; j < layers.size(); ++j)
            {
                const DenseLayer &d = layers[j];
                t.pre[j].resize(input->rows(), d.weight.rows);
                dense::affine(t.pre[j], *input, dense::view(parameters, d.weight),
                              dense::view(parameters, d.bias));
                if (linearLast && j + 1 == layers.size())
                    t.post[j] = t.pre[j];
                else
                    t.post[j] = t.pre[j].unaryExpr(&dense::selu);
                input = &t.post[j];
            }
        }

        /// Backward through a stack from dLoss/d(its last output); returns dLoss/d(its input).
        Eigen::MatrixXf stackBackward(const std::vector<DenseLayer> &layers,
                                      const std::vector<float> &parameters, const Eigen::MatrixXf &x,
                                      bool linearLast, const StackTrace &t, Eigen::MatrixXf dy,
                                      std::vector<float> &gradient)
        {
            for (std::size_t j = layers.size(); j-- > 0;)
            {
                if (!(linearLast && j + 1 == layers.size()))
                    dy = dense::throughSelu(dy, t.pre[j]);
                const DenseLayer &d = layers[j];
                dy = dense::affineBackward(dy, j == 0 ? x : t.post[j - 1], dense::view(parameters, d.weight),
                                           dense::view(gradient, d.weight), dense::view(gradient, d.bias));
            }
            return dy;
        }
    } // namespace

    struct FcNetwork::Trace
    {
        StackTrace grid, pose, trunk;
        Eigen::MatrixXf joined; ///< the two branches' outputs side by side
    };

    bool FcArchitecture::operator==(const FcArchitecture &o) const
    {
        return gridInputs == o.gridInputs && gridBranch == o.gridBranch && poseInputs == o.poseInputs &&
               poseBranch == o.poseBranch && trunk == o.trunk && outputs == o.outputs;
    }

    FcNetwork::FcNetwork(FcArchitecture architecture) : architecture_(std::move(architecture))
    {
        const FcArchitecture &a = architecture_;
        if (a.gridInputs < 1 || a.poseInputs < 1 || a.outputs < 1 || a.gridBranch.empty() ||
            a.poseBranch.empty())
            throw Error(
                "inconsistent network architecture: inputs, outputs and both branches must be non-empty");
        auto stack = [this](const std::vector<int> &widths, int inputs, std::vector<DenseLayer> &layers)
        {
            for (int w : widths)
            {
                if (w < 1)
                    throw Error("layer widths must be positive");
                layers.push_back(dense::allocateDense(parameters_, w, inputs));
                inputs = w;
            }
            return inputs;
        };
        stack(a.gridBranch, a.gridInputs, gridBranch_);
        stack(a.poseBranch, a.poseInputs, poseBranch_);
        const int trunkWidth = stack(a.trunk, a.gridBranch.back() + a.poseBranch.back(), trunk_);
        trunk_.push_back(dense::allocateDense(parameters_, a.outputs, trunkWidth));
    }

    void FcNetwork::initialize(std::uint64_t seed)
    {
        SplitMix64 rng(seed);
        for (const auto *layers : {&gridBranch_, &poseBranch_, &trunk_})
            for (const DenseLayer &d : *layers)
                dense::initializeDense(parameters_, d, rng);
    }

    void FcNetwork::forwardTrace(const Eigen::MatrixXf &grids, const Eigen::MatrixXf &poses, Trace &t) const
    {
        const FcArchitecture &a = architecture_;
        if (grids.cols() != a.gridInputs || poses.cols() != a.poseInputs || grids.rows() != poses.rows())
            throw Error("fully-connected network: inputs of " + std::to_string(grids.cols()) +
                        " grid cells and " + std::to_string(poses.cols()) +
                        " pose values, the network expects " + std::to_string(a.gridInputs) + " and " +
                        std::to_string(a.poseInputs));
        stackForward(gridBranch_, parameters_, grids, false, t.grid);
        stackForward(poseBranch_, parameters_, poses, false, t.pose);
        t.joined.resize(grids.rows(), a.gridBranch.back() + a.poseBranch.back());
        t.joined << t.grid.post.back(), t.pose.post.back();
        stackForward(trunk_, parameters_, t.joined, true, t.trunk);
    }

    Eigen::MatrixXf FcNetwork::forward(const Eigen::MatrixXf &grids, const Eigen::MatrixXf &poses) const
    {
        Trace t;
        forwardTrace(grids, poses, t);
        return t.trunk.post.back();
    }

    Eigen::MatrixXf
    FcNetwork::backward(const Eigen::MatrixXf &grids, const Eigen::MatrixXf &poses,
                        const std::function<Eigen::MatrixXf(const Eigen::MatrixXf &)> &outputGradient,
                        std::vector<float> &gradient) const
    {
        if (gradient.size() != parameters_.size())
            throw Error("gradient buffer has the wrong size");
        Trace t;
        forwardTrace(grids, poses, t);
        const Eigen::MatrixXf &output = t.trunk.post.back();
        const Eigen::MatrixXf dJoined =
            stackBackward(trunk_, parameters_, t.joined, true, t.trunk, outputGradient(output), gradient);
        const int gridWidth = architecture_.gridBranch.back();
        stackBackward(gridBranch_, parameters_, grids, false, t.grid, dJoined.leftCols(gridWidth), gradient);
        stackBackward(poseBranch_, parameters_, poses, false, t.pose,
                      dJoined.rightCols(architecture_.poseBranch.back()), gradient);
        return output;
    }
} // namespace ompl_portfolio
