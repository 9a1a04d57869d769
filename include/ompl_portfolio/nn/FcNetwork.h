// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include "ompl_portfolio/nn/DenseLayer.h"

#include <Eigen/Core>

#include <cstdint>
#include <functional>
#include <vector>

namespace ompl_portfolio
{
    /// Shape of the paper's fully-connected baseline (modelled on Ichter et al. 2018): the
    /// occupancy grid through one fully-connected branch, the start and goal poses through
    /// another, both branches' outputs concatenated into a fully-connected trunk, then a linear
    /// output layer. SELU after every layer but the output.
    ///
    /// @par References
    /// Odense, Gupta, Macready: "Neural-Guided Runtime Prediction of Planners for Improved
    /// Motion and Task Planning with Graph Neural Networks" (baseline sizes: grid 512, 256;
    /// start/goal 100, 50; trunk 400, 200).
    struct FcArchitecture
    {
        int gridInputs{32 * 32};
        std::vector<int> gridBranch{512, 256};
        int poseInputs{6};
        std::vector<int> poseBranch{100, 50};
        std::vector<int> trunk{400, 200}; ///< hidden widths; the output layer comes after them
        int outputs{4};

        bool operator==(const FcArchitecture &other) const;
    };

    /// The network's parameters in one flat vector, and forward / backward passes on batches
    /// (one example per row). Parameter layout: the grid branch's layers, the pose branch's,
    /// the trunk's hidden layers, the output layer; each W (outputs x inputs, column-major), b.
    class FcNetwork
    {
    public:
        explicit FcNetwork(FcArchitecture architecture);

        const FcArchitecture &architecture() const { return architecture_; }
        std::vector<float> &parameters() { return parameters_; }
        const std::vector<float> &parameters() const { return parameters_; }

        /// LeCun-normal weights (variance 1 / fan-in, the SELU initialisation), zero biases.
        void initialize(std::uint64_t seed);

        /// Outputs (examples x outputs) for `grids` (examples x gridInputs) and `poses`
        /// (examples x poseInputs).
        Eigen::MatrixXf forward(const Eigen::MatrixXf &grids, const Eigen::MatrixXf &poses) const;

        /// Forward and backward: given dLoss/dOutput (examples x outputs), adds dLoss/dParameters
        /// into `gradient` (same size as parameters()) and returns the outputs.
        Eigen::MatrixXf
        backward(const Eigen::MatrixXf &grids, const Eigen::MatrixXf &poses,
                 const std::function<Eigen::MatrixXf(const Eigen::MatrixXf &)> &outputGradient,
                 std::vector<float> &gradient) const;

        /// Every intermediate of one forward pass.
        struct Trace;

    private:
        void forwardTrace(const Eigen::MatrixXf &grids, const Eigen::MatrixXf &poses, Trace &trace) const;

        FcArchitecture architecture_;
        std::vector<DenseLayer> gridBranch_, poseBranch_, trunk_; ///< trunk_ ends with the output layer
        std::vector<float> parameters_;
    };
} // namespace ompl_portfolio
