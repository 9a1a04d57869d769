// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_portfolio/core/Error.h"
#include "ompl_portfolio/graph/WorkspaceGraph.h"
#include "ompl_portfolio/problems/Nav2dGenerator.h"

#include <gtest/gtest.h>

#include <set>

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
