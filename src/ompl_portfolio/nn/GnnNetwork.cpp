// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_portfolio/nn/GnnNetwork.h"

#include "ompl_portfolio/core/Error.h"
#include "ompl_portfolio/core/SplitMix64.h"
#include "Dense.h"
#include "ScratchPool.h"

#include <cmath>

namespace ompl_portfolio
{
    using dense::affine;
    using dense::ConstMatrixMap;
    using dense::MatrixMap;
    using dense::selu;

    /// A matrix inside the arena.
    struct View
    {
        float *data{nullptr};
        int rows{0}, cols{0};
        MatrixMap map() const { return MatrixMap(data, rows, cols); }
    };

    struct GnnNetwork::Trace
    {
        struct Layer
        {
            const float *input{nullptr};
            int inputWidth{0};
            View self, neighbour;        // per-node parts of the first linear map
            std::vector<View> pre, post; // per MLP layer, per edge
            View output;                 // per node
        };
        std::vector<Layer> layers;
        std::vector<View> globalPre, globalPost;
        View readout;
        View inverseDegree; ///< per node, mean aggregation only: 1 / in-degree (0 if none)
        View nodeWeight;    ///< per node, mean / sqrt readout only: its weight in the readout
        std::vector<View> headPre, headPost; // hidden layers
        View output;
        int nodes{0}, edges{0}, graphs{0};
    };

    std::string toString(Aggregation aggregation)
    {
        return aggregation == Aggregation::Mean ? "mean" : "sum";
    }

    std::string toString(Readout readout)
    {
        switch (readout)
        {
        case Readout::Mean:
            return "mean";
        case Readout::Sqrt:
            return "sqrt";
        case Readout::Sum:
            break;
        }
        return "sum";
    }

    Aggregation aggregationFromString(const std::string &text)
    {
        if (text == "sum")
            return Aggregation::Sum;
        if (text == "mean")
            return Aggregation::Mean;
        throw Error("unknown aggregation '" + text + "' (sum or mean)");
    }

    Readout readoutFromString(const std::string &text)
    {
        if (text == "sum")
            return Readout::Sum;
        if (text == "mean")
            return Readout::Mean;
        if (text == "sqrt")
            return Readout::Sqrt;
        throw Error("unknown readout '" + text + "' (sum, mean or sqrt)");
    }

    bool GnnArchitecture::operator==(const GnnArchitecture &o) const
    {
        return nodeFeatures == o.nodeFeatures && edgeConv == o.edgeConv && globalInputs == o.globalInputs &&
               globalBranch == o.globalBranch && head == o.head && outputs == o.outputs &&
               aggregation == o.aggregation && readout == o.readout;
    }

    void GraphBatch::add(const WorkspaceGraph &graph, const Eigen::VectorXf &globalInputs)
    {
        const int offset = static_cast<int>(features.rows());
        Eigen::MatrixXf stacked(offset + graph.nodes(), graph.features.cols());
        if (offset > 0)
        {
            if (features.cols() != graph.features.cols())
                throw Error("graph batch: graphs with different feature counts");
            stacked.topRows(offset) = features;
        }
        stacked.bottomRows(graph.nodes()) = graph.features;
        features = std::move(stacked);
        for (int e = 0; e < graph.edges(); ++e)
        {
            source.push_back(graph.source[static_cast<std::size_t>(e)] + offset);
            target.push_back(graph.target[static_cast<std::size_t>(e)] + offset);
        }
        nodeGraph.insert(nodeGraph.end(), static_cast<std::size_t>(graph.nodes()), graphs);
        if (globalInputs.size() > 0)
        {
            global.conservativeResize(graphs + 1, globalInputs.size());
            global.row(graphs) = globalInputs.transpose();
        }
        ++graphs;
    }

    GnnNetwork::GnnNetwork(GnnArchitecture architecture) : architecture_(std::move(architecture))
    {
        const GnnArchitecture &a = architecture_;
        if (a.nodeFeatures < 1 || a.edgeConv.empty() || a.outputs < 1 || a.globalInputs < 0 ||
            (a.globalInputs == 0) != a.globalBranch.empty())
            throw Error("inconsistent network architecture: node_features (" + std::to_string(a.nodeFeatures) +
                        "), edge_conv layers (" + std::to_string(a.edgeConv.size()) + ") and outputs (" +
                        std::to_string(a.outputs) + ") must be positive, and global_inputs (" +
                        std::to_string(a.globalInputs) + ") must be 0 exactly when global_branch (" +
                        std::to_string(a.globalBranch.size()) + " layers) is empty");
        int width = a.nodeFeatures;
        for (const auto &mlp : a.edgeConv)
        {
            if (mlp.empty())
                throw Error("an EdgeConv layer needs at least one MLP layer");
            for (int w : mlp)
                if (w < 1)
                    throw Error("layer widths must be positive");
            EdgeConvLayer layer;
            layer.inputs = width;
            layer.weightSelf = allocate(mlp[0], width);
            layer.weightNeighbour = allocate(mlp[0], width);
            layer.bias = allocate(mlp[0], 1);
            for (std::size_t j = 1; j < mlp.size(); ++j)
                layer.rest.push_back({allocate(mlp[j], mlp[j - 1]), allocate(mlp[j], 1)});
            layer.outputs = mlp.back();
            width = layer.outputs;
            readoutWidth_ += width;
            layers_.push_back(std::move(layer));
        }
        int branchWidth = a.globalInputs;
        for (int w : a.globalBranch)
        {
            if (w < 1)
                throw Error("layer widths must be positive");
            globalBranch_.push_back({allocate(w, branchWidth), allocate(w, 1)});
            branchWidth = w;
        }
        int headWidth = readoutWidth_ + (a.globalBranch.empty() ? 0 : a.globalBranch.back());
        for (int w : a.head)
        {
            if (w < 1)
                throw Error("layer widths must be positive");
            head_.push_back({allocate(w, headWidth), allocate(w, 1)});
            headWidth = w;
        }
        head_.push_back({allocate(a.outputs, headWidth), allocate(a.outputs, 1)});
    }

    GnnNetwork::Block GnnNetwork::allocate(int rows, int cols)
    {
        return dense::allocate(parameters_, rows, cols);
    }

    void GnnNetwork::initialize(std::uint64_t seed)
    {
        SplitMix64 rng(seed);
        for (const EdgeConvLayer &layer : layers_)
        {
            // theta's first map acts on [h_v; h_u - h_v] with fan-in 2d: draw W1, W2 and store
            // W_self = W1 - W2, W_nbr = W2, so the function's initial distribution is the paper's.
            dense::fillLeCunNormal(parameters_, layer.weightSelf, 2.0 * layer.inputs, rng);
            dense::fillLeCunNormal(parameters_, layer.weightNeighbour, 2.0 * layer.inputs, rng);
            for (std::size_t i = 0;
                 i < static_cast<std::size_t>(layer.weightSelf.rows * layer.weightSelf.cols); ++i)
                parameters_[layer.weightSelf.offset + i] -= parameters_[layer.weightNeighbour.offset + i];
            dense::zero(parameters_, layer.bias);
            for (const Dense &d : layer.rest)
                dense::initializeDense(parameters_, d, rng);
        }
        for (const auto *stack : {&globalBranch_, &head_})
            for (const Dense &d : *stack)
                dense::initializeDense(parameters_, d, rng);
    }

    std::size_t GnnNetwork::traceSize(int n, int e, int g) const
    {
        // Per-node scale factors (in-degree, readout weight) and per-graph node counts.
        std::size_t size = 2 * static_cast<std::size_t>(n) + static_cast<std::size_t>(g);
        for (const auto &mlp : architecture_.edgeConv)
        {
            size += 2 * static_cast<std::size_t>(n) * static_cast<std::size_t>(mlp[0]);
            for (int w : mlp)
                size += 2 * static_cast<std::size_t>(e) * static_cast<std::size_t>(w);
            size += static_cast<std::size_t>(n) * static_cast<std::size_t>(mlp.back());
        }
        for (int w : architecture_.globalBranch)
            size += 2 * static_cast<std::size_t>(g) * static_cast<std::size_t>(w);
        size +=
            static_cast<std::size_t>(g) *
            static_cast<std::size_t>(
                readoutWidth_ + (architecture_.globalBranch.empty() ? 0 : architecture_.globalBranch.back()));
        for (int w : architecture_.head)
            size += 2 * static_cast<std::size_t>(g) * static_cast<std::size_t>(w);
        size += static_cast<std::size_t>(g) * static_cast<std::size_t>(architecture_.outputs);
        return size;
    }

    void GnnNetwork::forwardTrace(const float *features, int n, const int *source, const int *target, int e,
                                  const int *nodeGraph, int g, const float *global, float *arena,
                                  Trace &t) const
    {
        auto carve = [&arena](int rows, int cols)
        {
            View v{arena, rows, cols};
            arena += static_cast<std::size_t>(rows) * static_cast<std::size_t>(cols);
            return v;
        };
        auto param = [this](const Block &b)
        { return ConstMatrixMap(parameters_.data() + b.offset, b.rows, b.cols); };
        t.nodes = n;
        t.edges = e;
        t.graphs = g;
        t.layers.resize(layers_.size());
        const int branchWidth = architecture_.globalBranch.empty() ? 0 : architecture_.globalBranch.back();
        // The readout is carved first so each layer can add its node sums straight into it.
        t.readout = carve(g, readoutWidth_ + branchWidth);
        MatrixMap readout = t.readout.map();
        readout.setZero();
        // Scale factors of the mean aggregation and the mean / sqrt readout. With sums none are
        // computed and the sums below run unscaled, exactly as before the options existed.
        t.inverseDegree = {};
        t.nodeWeight = {};
        if (architecture_.aggregation == Aggregation::Mean)
        {
            t.inverseDegree = carve(n, 1);
            float *inverse = t.inverseDegree.data;
            std::fill_n(inverse, n, 0.0f);
            for (int i = 0; i < e; ++i)
                inverse[target[i]] += 1.0f;
            for (int v = 0; v < n; ++v)
                inverse[v] = inverse[v] > 0.0f ? 1.0f / inverse[v] : 0.0f;
        }
        if (architecture_.readout != Readout::Sum)
        {
            t.nodeWeight = carve(n, 1);
            float *counts = carve(g, 1).data;
            std::fill_n(counts, g, 0.0f);
            for (int v = 0; v < n; ++v)
                counts[nodeGraph[v]] += 1.0f;
            const bool mean = architecture_.readout == Readout::Mean;
            for (int v = 0; v < n; ++v)
            {
                const float c = counts[nodeGraph[v]];
                t.nodeWeight.data[v] = mean ? 1.0f / c : 1.0f / std::sqrt(c);
            }
        }

        const float *input = features;
        int inputWidth = architecture_.nodeFeatures;
        int readoutOffset = 0;
        for (std::size_t l = 0; l < layers_.size(); ++l)
        {
            const EdgeConvLayer &layer = layers_[l];
            Trace::Layer &tl = t.layers[l];
            tl.input = input;
            tl.inputWidth = inputWidth;
            const ConstMatrixMap h(input, n, inputWidth);
            const int first = layer.weightSelf.rows;
            tl.self = carve(n, first);
            tl.neighbour = carve(n, first);
            affine(tl.self.map(), h, param(layer.weightSelf), param(layer.bias));
            tl.neighbour.map().noalias() = h * param(layer.weightNeighbour).transpose();

            const std::size_t depth = 1 + layer.rest.size();
            tl.pre.resize(depth);
            tl.post.resize(depth);
            tl.pre[0] = carve(e, first);
            MatrixMap z0 = tl.pre[0].map();
            const MatrixMap self = tl.self.map(), neighbour = tl.neighbour.map();
            for (int i = 0; i < e; ++i)
                z0.row(i) = self.row(target[i]) + neighbour.row(source[i]);
            tl.post[0] = carve(e, first);
            tl.post[0].map() = z0.unaryExpr(&selu);
            for (std::size_t j = 1; j < depth; ++j)
            {
                const Dense &d = layer.rest[j - 1];
                tl.pre[j] = carve(e, d.weight.rows);
                affine(tl.pre[j].map(), tl.post[j - 1].map(), param(d.weight), param(d.bias));
                tl.post[j] = carve(e, d.weight.rows);
                tl.post[j].map() = tl.pre[j].map().unaryExpr(&selu);
            }
            tl.output = carve(n, layer.outputs);
            MatrixMap out = tl.output.map();
            out.setZero();
            const MatrixMap messages = tl.post[depth - 1].map();
            for (int i = 0; i < e; ++i)
                out.row(target[i]) += messages.row(i);
            if (t.inverseDegree.data)
                for (int v = 0; v < n; ++v)
                    out.row(v) *= t.inverseDegree.data[v];
            if (t.nodeWeight.data)
                for (int v = 0; v < n; ++v)
                    readout.row(nodeGraph[v]).segment(readoutOffset, layer.outputs) +=
                        t.nodeWeight.data[v] * out.row(v);
            else
                for (int v = 0; v < n; ++v)
                    readout.row(nodeGraph[v]).segment(readoutOffset, layer.outputs) += out.row(v);
            readoutOffset += layer.outputs;
            input = tl.output.data;
            inputWidth = layer.outputs;
        }

        t.globalPre.resize(globalBranch_.size());
        t.globalPost.resize(globalBranch_.size());
        const float *branchInput = global;
        int branchInputWidth = architecture_.globalInputs;
        for (std::size_t j = 0; j < globalBranch_.size(); ++j)
        {
            const Dense &d = globalBranch_[j];
            t.globalPre[j] = carve(g, d.weight.rows);
            affine(t.globalPre[j].map(), ConstMatrixMap(branchInput, g, branchInputWidth), param(d.weight),
                   param(d.bias));
            t.globalPost[j] = carve(g, d.weight.rows);
            t.globalPost[j].map() = t.globalPre[j].map().unaryExpr(&selu);
            branchInput = t.globalPost[j].data;
            branchInputWidth = d.weight.rows;
        }
        if (!globalBranch_.empty())
            readout.rightCols(branchWidth) = t.globalPost.back().map();

        t.headPre.resize(head_.size() - 1);
        t.headPost.resize(head_.size() - 1);
        View x = t.readout;
        for (std::size_t j = 0; j + 1 < head_.size(); ++j)
        {
            const Dense &d = head_[j];
            t.headPre[j] = carve(g, d.weight.rows);
            affine(t.headPre[j].map(), x.map(), param(d.weight), param(d.bias));
            t.headPost[j] = carve(g, d.weight.rows);
            t.headPost[j].map() = t.headPre[j].map().unaryExpr(&selu);
            x = t.headPost[j];
        }
        t.output = carve(g, architecture_.outputs);
        affine(t.output.map(), x.map(), param(head_.back().weight), param(head_.back().bias));
    }

    Eigen::MatrixXf GnnNetwork::forward(const GraphBatch &batch) const
    {
        const int n = static_cast<int>(batch.features.rows()), e = static_cast<int>(batch.source.size());
        if (batch.features.cols() != architecture_.nodeFeatures)
            throw Error("graph has " + std::to_string(batch.features.cols()) +
                        " node features, the network expects " + std::to_string(architecture_.nodeFeatures));
        std::vector<float> arena(traceSize(n, e, batch.graphs));
        Trace trace;
        forwardTrace(batch.features.data(), n, batch.source.data(), batch.target.data(), e,
                     batch.nodeGraph.data(), batch.graphs, batch.global.data(), arena.data(), trace);
        return trace.output.map();
    }

    void GnnNetwork::forward(const WorkspaceGraph &graph, const float *globalInputs, float *out) const
    {
        if (graph.features.cols() != architecture_.nodeFeatures)
            throw Error("graph has " + std::to_string(graph.features.cols()) +
                        " node features, the network expects " + std::to_string(architecture_.nodeFeatures));
        forward(graph.features.data(), graph.nodes(), graph.source.data(), graph.target.data(), graph.edges(),
                globalInputs, out);
    }

    void GnnNetwork::forward(const float *features, int n, const int *source, const int *target, int e,
                             const float *globalInputs, float *out) const
    {
        // Scratch that only grows, shared by all threads (ScratchPool.h): after the largest
        // graph has been seen once, inference allocates nothing, in a new thread neither.
        struct Scratch
        {
            std::vector<float> arena;
            std::vector<int> nodeGraph;
            Trace trace;
        };
        static ScratchPool<Scratch> pool;
        const auto scratch = pool.take();
        std::vector<float> &arena = scratch->arena;
        std::vector<int> &nodeGraph = scratch->nodeGraph;
        const std::size_t size = traceSize(n, e, 1);
        if (arena.size() < size)
            arena.resize(size);
        if (nodeGraph.size() < static_cast<std::size_t>(n))
            nodeGraph.resize(static_cast<std::size_t>(n), 0);
        forwardTrace(features, n, source, target, e, nodeGraph.data(), 1, globalInputs, arena.data(),
                     scratch->trace);
        std::copy_n(scratch->trace.output.data, architecture_.outputs, out);
    }

    Eigen::MatrixXf
    GnnNetwork::backward(const GraphBatch &batch,
                         const std::function<Eigen::MatrixXf(const Eigen::MatrixXf &)> &outputGradient,
                         std::vector<float> &gradient) const
    {
        const int n = static_cast<int>(batch.features.rows()), e = static_cast<int>(batch.source.size());
        const int g = batch.graphs;
        if (gradient.size() != parameters_.size())
            throw Error("gradient buffer has the wrong size");
        std::vector<float> arena(traceSize(n, e, g));
        Trace t;
        forwardTrace(batch.features.data(), n, batch.source.data(), batch.target.data(), e,
                     batch.nodeGraph.data(), g, batch.global.data(), arena.data(), t);
        const Eigen::MatrixXf output = t.output.map();

        auto param = [this](const Block &b)
        { return ConstMatrixMap(parameters_.data() + b.offset, b.rows, b.cols); };
        auto grad = [&gradient](const Block &b)
        { return MatrixMap(gradient.data() + b.offset, b.rows, b.cols); };
        // dY -> (accumulate dW, db), return dX, for Y = X W^T + b.
        auto affineBackward = [&](const Eigen::MatrixXf &dy, const Eigen::MatrixXf &x, const Dense &d)
        { return dense::affineBackward(dy, x, param(d.weight), grad(d.weight), grad(d.bias)); };
        auto throughSelu = [](const Eigen::MatrixXf &dy, const MatrixMap &pre)
        { return dense::throughSelu(dy, pre); };

        // Head.
        Eigen::MatrixXf dx = outputGradient(output);
        for (std::size_t j = head_.size(); j-- > 0;)
        {
            const Eigen::MatrixXf x =
                j == 0 ? Eigen::MatrixXf(t.readout.map()) : Eigen::MatrixXf(t.headPost[j - 1].map());
            dx = affineBackward(dx, x, head_[j]);
            if (j > 0)
                dx = throughSelu(dx, t.headPre[j - 1].map());
        }
        const Eigen::MatrixXf dReadout = dx;

        // Global branch.
        if (!globalBranch_.empty())
        {
            Eigen::MatrixXf db = dReadout.rightCols(architecture_.globalBranch.back());
            for (std::size_t j = globalBranch_.size(); j-- > 0;)
            {
                db = throughSelu(db, t.globalPre[j].map());
                const Eigen::MatrixXf x =
                    j == 0 ? Eigen::MatrixXf(batch.global) : Eigen::MatrixXf(t.globalPost[j - 1].map());
                db = affineBackward(db, x, globalBranch_[j]);
            }
        }

        // EdgeConv layers, last to first.
        int readoutOffset = readoutWidth_;
        Eigen::MatrixXf dNext; // dLoss/d(this layer's output) coming from the layer above
        for (std::size_t l = layers_.size(); l-- > 0;)
        {
            const EdgeConvLayer &layer = layers_[l];
            const Trace::Layer &tl = t.layers[l];
            readoutOffset -= layer.outputs;
            Eigen::MatrixXf dOut = dNext.size() ? dNext : Eigen::MatrixXf::Zero(n, layer.outputs);
            for (int v = 0; v < n; ++v)
            {
                const auto dRow = dReadout.row(batch.nodeGraph[static_cast<std::size_t>(v)])
                                      .segment(readoutOffset, layer.outputs);
                if (t.nodeWeight.data)
                    dOut.row(v) += t.nodeWeight.data[v] * dRow;
                else
                    dOut.row(v) += dRow;
            }
            // Through the mean: each message reaches its target's output scaled by 1 / in-degree.
            if (t.inverseDegree.data)
                for (int v = 0; v < n; ++v)
                    dOut.row(v) *= t.inverseDegree.data[v];
            Eigen::MatrixXf ds(e, layer.outputs);
            for (int i = 0; i < e; ++i)
                ds.row(i) = dOut.row(batch.target[static_cast<std::size_t>(i)]);
            for (std::size_t j = tl.pre.size(); j-- > 1;)
            {
                ds = throughSelu(ds, tl.pre[j].map());
                ds = affineBackward(ds, tl.post[j - 1].map(), layer.rest[j - 1]);
            }
            const Eigen::MatrixXf dz = throughSelu(ds, tl.pre[0].map());
            Eigen::MatrixXf dSelf = Eigen::MatrixXf::Zero(n, dz.cols()),
                            dNeighbour = Eigen::MatrixXf::Zero(n, dz.cols());
            for (int i = 0; i < e; ++i)
            {
                dSelf.row(batch.target[static_cast<std::size_t>(i)]) += dz.row(i);
                dNeighbour.row(batch.source[static_cast<std::size_t>(i)]) += dz.row(i);
            }
            const ConstMatrixMap h(tl.input, n, tl.inputWidth);
            grad(layer.weightSelf).noalias() += dSelf.transpose() * h;
            grad(layer.bias).col(0) += dSelf.colwise().sum().transpose();
            grad(layer.weightNeighbour).noalias() += dNeighbour.transpose() * h;
            if (l > 0)
                dNext = dSelf * param(layer.weightSelf) + dNeighbour * param(layer.weightNeighbour);
        }
        return output;
    }
} // namespace ompl_portfolio
