// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include "ompl_portfolio/graph/WorkspaceGraph.h"
#include "ompl_portfolio/nn/DenseLayer.h"

#include <Eigen/Core>

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace ompl_portfolio
{
    /// How an EdgeConv layer combines the messages arriving at a node.
    enum class Aggregation
    {
        Sum,  ///< the paper's: h_v' = sum of the messages
        Mean, ///< the sum divided by the node's in-degree (k, or fewer in small graphs)
    };

    /// How the readout combines a graph's nodes (per EdgeConv layer).
    enum class Readout
    {
        Sum,  ///< the paper's: sum over the graph's nodes
        Mean, ///< the sum divided by the graph's node count
        Sqrt, ///< the sum divided by the square root of the node count
    };

    std::string toString(Aggregation aggregation);
    std::string toString(Readout readout);
    /// Parse "sum" / "mean" (aggregation), "sum" / "mean" / "sqrt" (readout); throws Error.
    Aggregation aggregationFromString(const std::string &text);
    Readout readoutFromString(const std::string &text);

    /// Shape of the runtime-prediction network (the paper's model, sizes configurable).
    ///
    /// EdgeConv layer l: h_v' = sum (or mean, `aggregation`) over edges (u -> v) of
    /// theta_l(h_v, h_u - h_v), theta_l an MLP
    /// with SELU after every layer. Its first linear map W [h_v; h_u - h_v] + b is evaluated as
    /// (W_self h_v + b) + W_nbr h_u with W_self = W_1 - W_2 and W_nbr = W_2 (the same function,
    /// parametrised so the per-node part is computed once per node instead of once per edge).
    /// Readout: the sum (or mean, or sum / sqrt(nodes): `readout`) over nodes of every EdgeConv
    /// layer's output, concatenated, plus an
    /// optional fully-connected branch for per-graph inputs (e.g. start/goal joint vectors),
    /// then a fully-connected head (SELU between layers, linear output).
    ///
    /// @par References
    /// Odense, Gupta, Macready: "Neural-Guided Runtime Prediction of Planners for Improved
    /// Motion and Task Planning with Graph Neural Networks"; Wang et al. 2019, "Dynamic Graph
    /// CNN" (EdgeConv).
    struct GnnArchitecture
    {
        int nodeFeatures{8};
        /// Widths of each EdgeConv layer's MLP, e.g. {{512, 512}, {256, 256}} (the paper's).
        std::vector<std::vector<int>> edgeConv{{64, 64}, {32, 32}};
        /// Per-graph inputs and the widths of their branch (empty: no branch).
        int globalInputs{0};
        std::vector<int> globalBranch;
        /// Hidden widths of the head; the output layer comes after them.
        std::vector<int> head{64};
        int outputs{4};
        /// Sums are the paper's choice; summing k messages per node and every node of a graph
        /// multiplies the activations' scale by up to k per layer and by the node count, which
        /// SELU's self-normalisation (it assumes unit-variance inputs) does not undo: with sums
        /// the paper-size network does not train (README). Model files without these fields
        /// are sums; trainGnn() defaults to means.
        Aggregation aggregation{Aggregation::Sum};
        Readout readout{Readout::Sum};

        bool operator==(const GnnArchitecture &other) const;
    };

    /// A batch of graphs stacked into one block-diagonal graph.
    struct GraphBatch
    {
        Eigen::MatrixXf features; ///< all nodes x nodeFeatures (already normalised)
        std::vector<int> source, target;
        std::vector<int> nodeGraph; ///< graph index of each node
        Eigen::MatrixXf global;     ///< graphs x globalInputs (may be 0 columns)
        int graphs{0};

        void add(const WorkspaceGraph &graph, const Eigen::VectorXf &globalInputs = {});
    };

    /// The network's parameters in one flat vector, views into it per layer, and forward /
    /// backward passes. Inference (`forward` on one graph) allocates nothing once its
    /// thread-local scratch has grown to the largest graph seen, and is thread-safe.
    class GnnNetwork
    {
    public:
        explicit GnnNetwork(GnnArchitecture architecture);

        const GnnArchitecture &architecture() const { return architecture_; }
        std::vector<float> &parameters() { return parameters_; }
        const std::vector<float> &parameters() const { return parameters_; }

        /// LeCun-normal weights (variance 1 / fan-in, the SELU initialisation), zero biases.
        void initialize(std::uint64_t seed);

        /// Outputs (graphs x outputs) for a batch: logits or predicted values.
        Eigen::MatrixXf forward(const GraphBatch &batch) const;

        /// Outputs for one graph into `out` (size outputs). No allocation after warm-up.
        void forward(const WorkspaceGraph &graph, const float *globalInputs, float *out) const;
        /// The same on raw arrays: `features` is nodes x nodeFeatures, column-major.
        void forward(const float *features, int nodes, const int *source, const int *target, int edges,
                     const float *globalInputs, float *out) const;

        /// Forward and backward: given dLoss/dOutput for the batch (graphs x outputs), adds
        /// dLoss/dParameters into `gradient` (same size as parameters()) and returns the outputs.
        Eigen::MatrixXf
        backward(const GraphBatch &batch,
                 const std::function<Eigen::MatrixXf(const Eigen::MatrixXf &)> &outputGradient,
                 std::vector<float> &gradient) const;

        using Block = ParameterBlock;
        using Dense = DenseLayer;
        struct EdgeConvLayer
        {
            Block weightSelf, weightNeighbour, bias;
            std::vector<Dense> rest; ///< the MLP's further layers
            int inputs, outputs;
        };
        /// Every intermediate of one forward pass, as views into one float arena.
        struct Trace;

    private:
        Block allocate(int rows, int cols);
        std::size_t traceSize(int nodes, int edges, int graphs) const;
        void forwardTrace(const float *features, int nodes, const int *source, const int *target, int edges,
                          const int *nodeGraph, int graphs, const float *global, float *arena,
                          Trace &trace) const;

        GnnArchitecture architecture_;
        std::vector<EdgeConvLayer> layers_;
        std::vector<Dense> globalBranch_;
        std::vector<Dense> head_;
        std::vector<float> parameters_;
        int readoutWidth_{0};
    };
} // namespace ompl_portfolio
