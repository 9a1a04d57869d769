// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_portfolio/graph/WorkspaceGraph.h"

#include "ompl_portfolio/core/Error.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace ompl_portfolio
{
    const char *toString(FeatureSchema schema)
    {
        return schema == FeatureSchema::Planar8 ? "planar8" : "spatial13";
    }

    FeatureSchema featureSchemaFromString(const std::string &name)
    {
        if (name == "planar8")
            return FeatureSchema::Planar8;
        if (name == "spatial13")
            return FeatureSchema::Spatial13;
        throw Error("unknown feature schema '" + name + "' (known: planar8, spatial13)");
    }

    int featureCount(FeatureSchema schema)
    {
        return schema == FeatureSchema::Planar8 ? 8 : 13;
    }

    namespace
    {
        int planarSlot(ObjectKind kind)
        {
            switch (kind)
            {
            case ObjectKind::StartPose:
                return 5;
            case ObjectKind::Obstacle:
                return 6;
            case ObjectKind::GoalPose:
                return 7;
            default:
                throw Error(std::string("a planar8 graph has no node type for '") + toString(kind) + "'");
            }
        }

        int spatialSlot(ObjectKind kind)
        {
            switch (kind)
            {
            case ObjectKind::Obstacle:
                return 10;
            case ObjectKind::ActiveLink:
                return 11;
            case ObjectKind::InactiveLink:
                return 12;
            default:
                throw Error(std::string("a spatial13 graph has no node type for '") + toString(kind) + "'");
            }
        }
    } // namespace

    WorkspaceGraph buildGraph(const Scene &scene, const GraphOptions &options)
    {
        if (options.k < 1)
            throw Error("graph k must be at least 1, got " + std::to_string(options.k));
        const Eigen::Vector3d lo = scene.bounds.min(), span = scene.bounds.sizes();
        const bool planar = options.schema == FeatureSchema::Planar8;
        const double scale = planar ? std::max(span.x(), span.y()) : span.maxCoeff();
        if (scene.bounds.isEmpty() || !(scale > 0.0))
            throw Error("scene bounds are empty; cannot normalise graph features");

        const int n = static_cast<int>(scene.objects.size());
        WorkspaceGraph graph;
        graph.features = Eigen::MatrixXf::Zero(n, featureCount(options.schema));
        std::vector<Eigen::Vector3d> positions(static_cast<std::size_t>(n));
        for (int i = 0; i < n; ++i)
        {
            const WorkspaceObject &o = scene.objects[static_cast<std::size_t>(i)];
            // Positions relative to the bounds; a degenerate axis (z of a planar scene) maps to 0.
            Eigen::Vector3d p = o.pose.position - lo;
            for (int a = 0; a < 3; ++a)
                p[a] = span[a] > 0.0 ? p[a] / span[a] : 0.0;
            positions[static_cast<std::size_t>(i)] = p;
            auto row = graph.features.row(i);
            if (planar)
            {
                row(0) = static_cast<float>(p.x());
                row(1) = static_cast<float>(p.y());
                row(2) = static_cast<float>(o.pose.yaw() / M_PI);
                row(3) = static_cast<float>(o.extents.x() / scale);
                row(4) = static_cast<float>(o.extents.y() / scale);
                row(planarSlot(o.kind)) = 1.0f;
            }
            else
            {
                const Eigen::Quaterniond q = o.pose.orientation.normalized();
                row(0) = static_cast<float>(p.x());
                row(1) = static_cast<float>(p.y());
                row(2) = static_cast<float>(p.z());
                row(3) = static_cast<float>(q.w());
                row(4) = static_cast<float>(q.x());
                row(5) = static_cast<float>(q.y());
                row(6) = static_cast<float>(q.z());
                for (int a = 0; a < 3; ++a)
                    row(7 + a) = static_cast<float>(o.extents[a] / scale);
                row(spatialSlot(o.kind)) = 1.0f;
            }
            if (!row.allFinite())
                throw Error("workspace object '" + o.name + "' has a non-finite feature");
        }

        // k nearest neighbours by normalised position; ties broken by index (deterministic).
        std::vector<int> order;
        for (int v = 0; v < n; ++v)
        {
            order.resize(static_cast<std::size_t>(n));
            std::iota(order.begin(), order.end(), 0);
            order.erase(order.begin() + v);
            const auto &pv = positions[static_cast<std::size_t>(v)];
            const std::size_t k = std::min<std::size_t>(static_cast<std::size_t>(options.k), order.size());
            std::partial_sort(order.begin(), order.begin() + static_cast<long>(k), order.end(),
                              [&](int a, int b)
                              {
                                  const double da =
                                      (positions[static_cast<std::size_t>(a)] - pv).squaredNorm();
                                  const double db =
                                      (positions[static_cast<std::size_t>(b)] - pv).squaredNorm();
                                  return da < db || (da == db && a < b);
                              });
            for (std::size_t j = 0; j < k; ++j)
            {
                graph.source.push_back(order[j]);
                graph.target.push_back(v);
            }
        }
        return graph;
    }
} // namespace ompl_portfolio
