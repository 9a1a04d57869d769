// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include "ompl_portfolio/scene/Scene.h"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace ompl_portfolio
{
    /// Which node features a graph carries (the paper's two schemas).
    enum class FeatureSchema
    {
        /// 8 per node: x, y, theta, width, height, one-hot {start, obstacle, goal}.
        Planar8,
        /// 13 per node: position (3), quaternion (4), AABB extents (3),
        /// one-hot {obstacle, active link, inactive link}.
        Spatial13
    };

    const char *toString(FeatureSchema schema);
    FeatureSchema featureSchemaFromString(const std::string &name);
    int featureCount(FeatureSchema schema);

    /// How to turn a scene into a graph.
    struct GraphOptions
    {
        FeatureSchema schema{FeatureSchema::Planar8};
        /// Each node receives edges from its k nearest other nodes (by position).
        int k{3};
    };

    /// A workspace graph: one node per workspace object, features normalised by the scene's
    /// bounds (positions to [0, 1] of the bounds, sizes by the bounds' largest side, angles by
    /// pi), so a scene at another scale gives the same graph. Edge i carries a message from
    /// node source[i] to node target[i].
    struct WorkspaceGraph
    {
        Eigen::MatrixXf features; ///< nodes x featureCount(schema), row-major use
        std::vector<int> source;
        std::vector<int> target;

        int nodes() const { return static_cast<int>(features.rows()); }
        int edges() const { return static_cast<int>(source.size()); }
    };

    /// Build the graph. Throws Error if an object does not fit the schema (e.g. an arm link in
    /// a Planar8 graph), the bounds are empty, or a feature is not finite.
    WorkspaceGraph buildGraph(const Scene &scene, const GraphOptions &options);
} // namespace ompl_portfolio
