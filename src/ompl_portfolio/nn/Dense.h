// SPDX-License-Identifier: BSD-3-Clause
#pragma once

// The dense building blocks every network here is made of (private to the library): SELU, the
// affine map on row-major batches (one example per row) and their backward passes, and the
// flat parameter vector's allocation and initialisation.

#include "ompl_portfolio/core/SplitMix64.h"
#include "ompl_portfolio/nn/DenseLayer.h"

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <vector>

namespace ompl_portfolio::dense
{
    using MatrixMap = Eigen::Map<Eigen::MatrixXf>;
    using ConstMatrixMap = Eigen::Map<const Eigen::MatrixXf>;

    inline float selu(float x)
    {
        return x > 0.0f ? kSeluLambda * x : kSeluLambda * kSeluAlpha * (std::exp(x) - 1.0f);
    }

    inline float seluDerivative(float x)
    {
        return x > 0.0f ? kSeluLambda : kSeluLambda * kSeluAlpha * std::exp(x);
    }

    /// Y = X W^T + 1 b^T
    template <typename Out, typename In>
    void affine(Out &&y, const In &x, const ConstMatrixMap &w, const ConstMatrixMap &b)
    {
        y.noalias() = x * w.transpose();
        y.rowwise() += b.col(0).transpose();
    }

    /// For Y = X W^T + b: adds dLoss/dW and dLoss/db into `gradW`, `gradB`, returns dLoss/dX.
    template <typename In>
    Eigen::MatrixXf affineBackward(const Eigen::MatrixXf &dy, const In &x, const ConstMatrixMap &w,
                                   MatrixMap gradW, MatrixMap gradB)
    {
        gradW.noalias() += dy.transpose() * x;
        gradB.col(0) += dy.colwise().sum().transpose();
        return Eigen::MatrixXf(dy * w);
    }

    /// dLoss/d(pre-activation) from dLoss/d(SELU output).
    template <typename Pre> Eigen::MatrixXf throughSelu(const Eigen::MatrixXf &dy, const Pre &pre)
    {
        return Eigen::MatrixXf(dy.cwiseProduct(pre.unaryExpr(&seluDerivative)));
    }

    /// Appends a zero block of rows x cols to `parameters`.
    inline ParameterBlock allocate(std::vector<float> &parameters, int rows, int cols)
    {
        ParameterBlock block{parameters.size(), rows, cols};
        parameters.resize(parameters.size() + static_cast<std::size_t>(rows) * static_cast<std::size_t>(cols),
                          0.0f);
        return block;
    }

    inline DenseLayer allocateDense(std::vector<float> &parameters, int outputs, int inputs)
    {
        const ParameterBlock weight = allocate(parameters, outputs, inputs);
        return {weight, allocate(parameters, outputs, 1)};
    }

    inline ConstMatrixMap view(const std::vector<float> &parameters, const ParameterBlock &b)
    {
        return ConstMatrixMap(parameters.data() + b.offset, b.rows, b.cols);
    }

    inline MatrixMap view(std::vector<float> &parameters, const ParameterBlock &b)
    {
        return MatrixMap(parameters.data() + b.offset, b.rows, b.cols);
    }

    /// Normal weights with variance 1 / fanIn (LeCun, the SELU initialisation).
    inline void fillLeCunNormal(std::vector<float> &parameters, const ParameterBlock &b, double fanIn,
                                SplitMix64 &rng)
    {
        const double sigma = 1.0 / std::sqrt(fanIn);
        for (std::size_t i = 0; i < static_cast<std::size_t>(b.rows) * static_cast<std::size_t>(b.cols); ++i)
            parameters[b.offset + i] = static_cast<float>(sigma * rng.normal());
    }

    inline void zero(std::vector<float> &parameters, const ParameterBlock &b)
    {
        std::fill_n(parameters.begin() + static_cast<long>(b.offset), b.rows * b.cols, 0.0f);
    }

    /// LeCun-normal weights (fan-in = the layer's inputs), zero bias.
    inline void initializeDense(std::vector<float> &parameters, const DenseLayer &d, SplitMix64 &rng)
    {
        fillLeCunNormal(parameters, d.weight, d.weight.cols, rng);
        zero(parameters, d.bias);
    }
} // namespace ompl_portfolio::dense
