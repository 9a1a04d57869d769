// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_portfolio/core/Error.h"
#include "ompl_portfolio/graph/WorkspaceGraph.h"
#include "ompl_portfolio/problems/Nav2dGenerator.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <utility>

using namespace ompl_portfolio;

namespace
{
    Scene scaled(Scene scene, double factor)
    {
        scene.bounds = Eigen::AlignedBox3d(scene.bounds.min() * factor, scene.bounds.max() * factor);
        for (WorkspaceObject &o : scene.objects)
        {
            o.pose.position *= factor;
            o.extents *= factor;
        }
        return scene;
    }
} // namespace

TEST(WorkspaceGraph, OneNodePerObjectWithThePapersPlanarFeatures)
{
    const Nav2dProblem problem = Nav2dGenerator().generate(5, 3);
    const Scene scene = problem.scene();
    const WorkspaceGraph graph = buildGraph(scene, GraphOptions{});
    ASSERT_EQ(graph.nodes(), static_cast<int>(problem.obstacles.size()) + 2);
    ASSERT_EQ(graph.features.cols(), 8);
    // Node 0 is the start, the last node the goal (Nav2dProblem::scene order).
    EXPECT_FLOAT_EQ(graph.features(0, 5), 1.0f);
    EXPECT_FLOAT_EQ(graph.features(graph.nodes() - 1, 7), 1.0f);
    for (int v = 1; v + 1 < graph.nodes(); ++v)
        EXPECT_FLOAT_EQ(graph.features(v, 6), 1.0f);
    for (int v = 0; v < graph.nodes(); ++v)
        EXPECT_FLOAT_EQ(graph.features.row(v).tail(3).sum(), 1.0f);
    EXPECT_NEAR(graph.features(0, 0), problem.start.x / 0.9, 1e-6);
    EXPECT_NEAR(graph.features(0, 2), problem.start.theta / M_PI, 1e-6);
    EXPECT_NEAR(graph.features(0, 3), problem.robotWidth / 0.9, 1e-6);
}

TEST(WorkspaceGraph, EachNodeReceivesEdgesFromItsKNearestOthers)
{
    const Scene scene = Nav2dGenerator().generate(5, 8).scene();
    for (int k : {1, 3, 20})
    {
        const WorkspaceGraph graph = buildGraph(scene, GraphOptions{FeatureSchema::Planar8, k});
        const int n = graph.nodes();
        const int expectedPerNode = std::min(k, n - 1);
        ASSERT_EQ(graph.edges(), n * expectedPerNode);
        std::vector<std::set<int>> sources(static_cast<std::size_t>(n));
        for (int e = 0; e < graph.edges(); ++e)
        {
            EXPECT_NE(graph.source[e], graph.target[e]) << "self loop";
            sources[static_cast<std::size_t>(graph.target[e])].insert(graph.source[e]);
        }
        for (int v = 0; v < n; ++v)
        {
            ASSERT_EQ(static_cast<int>(sources[static_cast<std::size_t>(v)].size()), expectedPerNode);
            // No node outside the chosen set is nearer than the farthest chosen one.
            const Eigen::Vector3d pv = scene.objects[static_cast<std::size_t>(v)].pose.position;
            double farthest = 0.0;
            for (int u : sources[static_cast<std::size_t>(v)])
                farthest = std::max(farthest,
                                    (scene.objects[static_cast<std::size_t>(u)].pose.position - pv).norm());
            for (int u = 0; u < n; ++u)
            {
                if (u != v && !sources[static_cast<std::size_t>(v)].count(u))
                {
                    EXPECT_GE((scene.objects[static_cast<std::size_t>(u)].pose.position - pv).norm(),
                              farthest - 1e-12);
                }
            }
        }
    }
}

TEST(WorkspaceGraph, FeaturesDoNotDependOnTheWorkspaceScale)
{
    const Scene scene = Nav2dGenerator().generate(11, 0).scene();
    const WorkspaceGraph a = buildGraph(scene, GraphOptions{});
    const WorkspaceGraph b = buildGraph(scaled(scene, 7.5), GraphOptions{});
    ASSERT_EQ(a.features.rows(), b.features.rows());
    EXPECT_LT((a.features - b.features).cwiseAbs().maxCoeff(), 1e-6f);
    EXPECT_EQ(a.source, b.source);
    EXPECT_EQ(a.target, b.target);
}

TEST(WorkspaceGraph, RejectsObjectsTheSchemaCannotEncode)
{
    Scene scene = Nav2dGenerator().generate(1, 1).scene();
    scene.objects[1].kind = ObjectKind::ActiveLink;
    EXPECT_THROW(buildGraph(scene, GraphOptions{}), Error);

    Scene spatial = Nav2dGenerator().generate(1, 1).scene();
    EXPECT_THROW(buildGraph(spatial, GraphOptions{FeatureSchema::Spatial13, 4}), Error); // start/goal nodes

    Scene broken = Nav2dGenerator().generate(1, 1).scene();
    broken.objects[0].extents.x() = std::numeric_limits<double>::quiet_NaN();
    EXPECT_THROW(buildGraph(broken, GraphOptions{}), Error);

    Scene empty = Nav2dGenerator().generate(1, 1).scene();
    empty.bounds = Eigen::AlignedBox3d();
    EXPECT_THROW(buildGraph(empty, GraphOptions{}), Error);
}

TEST(WorkspaceGraph, SpatialSchemaHasThirteenFeatures)
{
    Scene scene;
    scene.dimension = 3;
    scene.bounds = Eigen::AlignedBox3d(Eigen::Vector3d(-1, -1, 0), Eigen::Vector3d(1, 1, 2));
    for (int i = 0; i < 6; ++i)
    {
        WorkspaceObject o;
        o.name = "o" + std::to_string(i);
        o.kind = i < 2 ? ObjectKind::ActiveLink : (i < 3 ? ObjectKind::InactiveLink : ObjectKind::Obstacle);
        o.pose.position = Eigen::Vector3d(0.1 * i, -0.2 * i, 0.3 * i);
        o.pose.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(0.3 * i, Eigen::Vector3d::UnitX()));
        o.extents = Eigen::Vector3d(0.1, 0.2, 0.3);
        scene.objects.push_back(o);
    }
    const WorkspaceGraph graph = buildGraph(scene, GraphOptions{FeatureSchema::Spatial13, 4});
    ASSERT_EQ(graph.features.cols(), 13);
    EXPECT_EQ(graph.edges(), 6 * 4);
    EXPECT_FLOAT_EQ(graph.features(0, 11), 1.0f);
    EXPECT_FLOAT_EQ(graph.features(2, 12), 1.0f);
    EXPECT_FLOAT_EQ(graph.features(5, 10), 1.0f);
    EXPECT_NEAR(graph.features.row(4).segment(3, 4).norm(), 1.0f, 1e-6);
}

namespace
{
    /// The k-NN edges as buildGraph computed them before the k-d tree: every other node sorted
    /// by (squared distance, index), the first k kept. The reference the tree must match exactly.
    std::vector<std::pair<int, int>> bruteForceEdges(const Scene &scene, int k)
    {
        const Eigen::Vector3d lo = scene.bounds.min(), span = scene.bounds.sizes();
        std::vector<Eigen::Vector3d> positions;
        for (const WorkspaceObject &o : scene.objects)
        {
            Eigen::Vector3d p = o.pose.position - lo;
            for (int a = 0; a < 3; ++a)
                p[a] = span[a] > 0.0 ? p[a] / span[a] : 0.0;
            positions.push_back(p);
        }
        std::vector<std::pair<int, int>> edges;
        const int n = static_cast<int>(positions.size());
        for (int v = 0; v < n; ++v)
        {
            std::vector<int> order;
            for (int u = 0; u < n; ++u)
                if (u != v)
                    order.push_back(u);
            const auto pv = positions[static_cast<std::size_t>(v)];
            std::sort(order.begin(), order.end(),
                      [&](int a, int b)
                      {
                          const double da = (positions[static_cast<std::size_t>(a)] - pv).squaredNorm();
                          const double db = (positions[static_cast<std::size_t>(b)] - pv).squaredNorm();
                          return da < db || (da == db && a < b);
                      });
            for (int j = 0; j < std::min(k, n - 1); ++j)
                edges.emplace_back(order[static_cast<std::size_t>(j)], v);
        }
        return edges;
    }

    std::vector<std::pair<int, int>> edgesOf(const WorkspaceGraph &graph)
    {
        std::vector<std::pair<int, int>> edges;
        for (int e = 0; e < graph.edges(); ++e)
            edges.emplace_back(graph.source[static_cast<std::size_t>(e)], graph.target[static_cast<std::size_t>(e)]);
        return edges;
    }

    /// A planar scene with obstacles at the given positions (unit boxes).
    Scene sceneAt(const std::vector<Eigen::Vector2d> &points)
    {
        Scene scene;
        scene.dimension = 2;
        scene.bounds = Eigen::AlignedBox3d(Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1, 1, 0));
        for (std::size_t i = 0; i < points.size(); ++i)
        {
            WorkspaceObject o;
            o.name = "obstacle" + std::to_string(i);
            o.kind = ObjectKind::Obstacle;
            o.pose = Pose::planar(points[i].x(), points[i].y(), 0.0);
            o.extents = Eigen::Vector3d(0.01, 0.01, 0.0);
            scene.objects.push_back(o);
        }
        return scene;
    }
} // namespace

TEST(WorkspaceGraph, NeighboursAreExactlyThoseOfTheFullSortOnGeneratedProblems)
{
    for (std::uint64_t index = 0; index < 40; ++index)
    {
        const Scene scene = Nav2dGenerator().generate(11, index).scene();
        for (int k : {1, 3, 5, 64})
            EXPECT_EQ(edgesOf(buildGraph(scene, GraphOptions{FeatureSchema::Planar8, k})), bruteForceEdges(scene, k))
                << "problem " << index << ", k " << k;
    }
}

TEST(WorkspaceGraph, TiesAndDuplicatesKeepTheIndexOrder)
{
    std::vector<Eigen::Vector2d> lattice, duplicates, clustered;
    for (int i = 0; i < 12; ++i)
        for (int j = 0; j < 12; ++j)
            lattice.emplace_back(0.1 * i, 0.1 * j); // many equal distances
    for (int i = 0; i < 150; ++i)
        duplicates.emplace_back(i % 3 == 0 ? 0.5 : 0.25, 0.5); // many identical points
    std::uint64_t state = 7;
    for (int i = 0; i < 300; ++i)
    {
        state = state * 6364136223846793005ULL + 1442695040888963407ULL;
        const double r = static_cast<double>(state >> 11) / 9007199254740992.0;
        clustered.emplace_back(i < 290 ? 0.5 + 1e-9 * r : r, i < 290 ? 0.5 : 1.0 - r); // a tight cluster
    }
    for (const auto *points : {&lattice, &duplicates, &clustered})
        for (int k : {1, 4, 9})
        {
            const Scene scene = sceneAt(*points);
            EXPECT_EQ(edgesOf(buildGraph(scene, GraphOptions{FeatureSchema::Planar8, k})), bruteForceEdges(scene, k))
                << points->size() << " points, k " << k;
        }
}

TEST(WorkspaceGraph, TenThousandObstaclesBuildAndTooManyAreAClearError)
{
    std::vector<Eigen::Vector2d> points;
    std::uint64_t state = 3;
    for (int i = 0; i < 10000; ++i)
    {
        state = state * 6364136223846793005ULL + 1442695040888963407ULL;
        points.emplace_back(static_cast<double>(state >> 40) / 16777216.0, static_cast<double>((state >> 16) & 0xffffff) / 16777216.0);
    }
    const WorkspaceGraph graph = buildGraph(sceneAt(points), GraphOptions{});
    EXPECT_EQ(graph.nodes(), 10000);
    EXPECT_EQ(graph.edges(), 30000);
    // Spot check against the full sort for a few nodes (the full reference would be quadratic).
    const auto edges = edgesOf(graph);
    for (int v : {0, 4999, 9999})
    {
        const Eigen::Vector3d pv(points[static_cast<std::size_t>(v)].x(), points[static_cast<std::size_t>(v)].y(), 0.0);
        std::vector<std::pair<double, int>> all;
        for (int u = 0; u < 10000; ++u)
            if (u != v)
                all.emplace_back((Eigen::Vector3d(points[static_cast<std::size_t>(u)].x(), points[static_cast<std::size_t>(u)].y(), 0.0) - pv).squaredNorm(), u);
        std::sort(all.begin(), all.end());
        for (int j = 0; j < 3; ++j)
            EXPECT_EQ(edges[static_cast<std::size_t>(3 * v + j)], std::make_pair(all[static_cast<std::size_t>(j)].second, v));
    }

    Scene huge = sceneAt({});
    huge.objects.resize(200001, sceneAt(std::vector<Eigen::Vector2d>{Eigen::Vector2d(0.5, 0.5)}).objects.front());
    const std::string message = [&]
    {
        try
        {
            buildGraph(huge, GraphOptions{});
        }
        catch (const Error &e)
        {
            return std::string(e.what());
        }
        return std::string("no error");
    }();
    EXPECT_EQ(message, "the scene has 200001 workspace objects; a workspace graph holds at most 200000");
}

TEST(WorkspaceGraph, NonFiniteFeatureNamesTheObjectAndTheFeature)
{
    Scene scene = sceneAt(std::vector<Eigen::Vector2d>{Eigen::Vector2d(0.5, 0.5), Eigen::Vector2d(0.5, 1e300)});
    try
    {
        buildGraph(scene, GraphOptions{});
        FAIL() << "built";
    }
    catch (const Error &e)
    {
        EXPECT_EQ(std::string(e.what()), "workspace object 'obstacle1' has a non-finite feature 'y' (its pose or size is "
                                         "too large for the scene's bounds)");
    }
}
