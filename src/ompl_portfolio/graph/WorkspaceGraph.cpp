// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_portfolio/graph/WorkspaceGraph.h"

#include "ompl_portfolio/core/Error.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <queue>
#include <utility>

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
        /// Larger scenes are an error, not an hour of inference (and gigabytes of activations).
        constexpr int kMaxGraphNodes = 200000;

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

        /// Exact k nearest neighbours by squared distance, ties broken by the lower index: the
        /// same neighbours in the same order as sorting every other node by (distance, index)
        /// (what buildGraph did before, in quadratic time), found with a k-d tree whose nodes
        /// keep their bounding box and lowest index. Distances are always computed as
        /// (p[a] - p[v]).squaredNorm(), so the result is bit-identical, not merely close.
        class NeighbourTree
        {
        public:
            explicit NeighbourTree(const std::vector<Eigen::Vector3d> &points) : points_(points)
            {
                order_.resize(points.size());
                std::iota(order_.begin(), order_.end(), 0);
                if (!points.empty())
                    build(0, static_cast<int>(points.size()));
            }

            /// Up to k nearest other points of point v, nearest first.
            std::vector<int> nearest(int v, std::size_t k) const
            {
                Query q{points_[static_cast<std::size_t>(v)], v, k, {}};
                if (k > 0 && !nodes_.empty())
                    search(0, q);
                std::vector<int> result(q.best.size());
                for (std::size_t i = result.size(); i-- > 0; q.best.pop())
                    result[i] = q.best.top().second;
                return result;
            }

        private:
            static constexpr int kLeafSize = 8;
            using Candidate = std::pair<double, int>; // (squared distance, index), compared as such

            struct Node
            {
                Eigen::Vector3d lo, hi; ///< bounding box of the node's points
                int begin, end;         ///< its points: order_[begin, end)
                int minIndex;           ///< lowest point index in it
                int left{-1}, right{-1};
            };

            struct Query
            {
                Eigen::Vector3d p;
                int self;
                std::size_t k;
                std::priority_queue<Candidate> best; ///< the k best so far, worst on top
            };

            int build(int begin, int end)
            {
                Node node;
                node.begin = begin;
                node.end = end;
                node.lo = node.hi = points_[static_cast<std::size_t>(order_[static_cast<std::size_t>(begin)])];
                node.minIndex = order_[static_cast<std::size_t>(begin)];
                for (int i = begin; i < end; ++i)
                {
                    const int index = order_[static_cast<std::size_t>(i)];
                    node.lo = node.lo.cwiseMin(points_[static_cast<std::size_t>(index)]);
                    node.hi = node.hi.cwiseMax(points_[static_cast<std::size_t>(index)]);
                    node.minIndex = std::min(node.minIndex, index);
                }
                const int id = static_cast<int>(nodes_.size());
                nodes_.push_back(node);
                if (end - begin <= kLeafSize)
                    return id;
                int axis = 0;
                (node.hi - node.lo).maxCoeff(&axis);
                // Split at the median by (coordinate, index): equal coordinates put the lower
                // indices left, so a subtree of only higher indices can be skipped on a tie.
                const int middle = begin + (end - begin) / 2;
                std::nth_element(order_.begin() + begin, order_.begin() + middle, order_.begin() + end,
                                 [&](int a, int b)
                                 {
                                     const double pa = points_[static_cast<std::size_t>(a)][axis];
                                     const double pb = points_[static_cast<std::size_t>(b)][axis];
                                     return pa < pb || (pa == pb && a < b);
                                 });
                const int left = build(begin, middle);
                const int right = build(middle, end);
                nodes_[static_cast<std::size_t>(id)].left = left;
                nodes_[static_cast<std::size_t>(id)].right = right;
                return id;
            }

            /// A lower bound of the squared distance from q to any point in the node, shrunk by a
            /// margin so rounding in squaredNorm can never make a real candidate look farther.
            static double lowerBound(const Node &node, const Eigen::Vector3d &q)
            {
                double sum = 0.0;
                for (int a = 0; a < 3; ++a)
                {
                    const double gap = std::max({0.0, node.lo[a] - q[a], q[a] - node.hi[a]});
                    sum += gap * gap;
                }
                return sum * (1.0 - 1e-9);
            }

            bool canSkip(const Node &node, const Query &q) const
            {
                if (q.best.size() < q.k)
                    return false;
                const Candidate &worst = q.best.top();
                const double bound = lowerBound(node, q.p);
                // Farther than the k-th best, or at best as far and only with higher indices.
                return bound > worst.first || (bound >= worst.first && node.minIndex > worst.second);
            }

            void search(int id, Query &q) const
            {
                const Node &node = nodes_[static_cast<std::size_t>(id)];
                if (canSkip(node, q))
                    return;
                if (node.left < 0)
                {
                    for (int i = node.begin; i < node.end; ++i)
                    {
                        const int index = order_[static_cast<std::size_t>(i)];
                        if (index == q.self)
                            continue;
                        const Candidate c{(points_[static_cast<std::size_t>(index)] - q.p).squaredNorm(), index};
                        if (q.best.size() < q.k)
                            q.best.push(c);
                        else if (c < q.best.top())
                        {
                            q.best.pop();
                            q.best.push(c);
                        }
                    }
                    return;
                }
                // Nearer child first, so the far one is more often skipped.
                const Node &l = nodes_[static_cast<std::size_t>(node.left)];
                const Node &r = nodes_[static_cast<std::size_t>(node.right)];
                const bool leftFirst = lowerBound(l, q.p) <= lowerBound(r, q.p);
                search(leftFirst ? node.left : node.right, q);
                search(leftFirst ? node.right : node.left, q);
            }

            const std::vector<Eigen::Vector3d> &points_;
            std::vector<int> order_;
            std::vector<Node> nodes_;
        };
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

        if (scene.objects.size() > static_cast<std::size_t>(kMaxGraphNodes))
            throw Error("the scene has " + std::to_string(scene.objects.size()) +
                        " workspace objects; a workspace graph holds at most " + std::to_string(kMaxGraphNodes));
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
            {
                static const char *const planarNames[] = {"x", "y", "theta", "width", "height"};
                static const char *const spatialNames[] = {"x", "y", "z", "qw", "qx", "qy", "qz", "size_x", "size_y", "size_z"};
                int column = 0;
                while (std::isfinite(row(column)))
                    ++column;
                throw Error("workspace object '" + o.name + "' has a non-finite feature '" +
                            (planar ? planarNames[column] : spatialNames[column]) +
                            "' (its pose or size is too large for the scene's bounds)");
            }
        }

        // k nearest neighbours by normalised position; ties broken by index (deterministic).
        const NeighbourTree tree(positions);
        const std::size_t k = std::min<std::size_t>(static_cast<std::size_t>(options.k),
                                                    static_cast<std::size_t>(std::max(0, n - 1)));
        graph.source.reserve(static_cast<std::size_t>(n) * k);
        graph.target.reserve(static_cast<std::size_t>(n) * k);
        for (int v = 0; v < n; ++v)
            for (int neighbour : tree.nearest(v, k))
            {
                graph.source.push_back(neighbour);
                graph.target.push_back(v);
            }
        return graph;
    }
} // namespace ompl_portfolio
