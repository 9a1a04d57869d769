// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include "ompl_portfolio/geometry/OctreeCollisionModel.h"
#include "ompl_portfolio/scene/OctreeSegmentation.h"
#include "ompl_portfolio/scene/SceneProvider.h"

#include <memory>
#include <string>
#include <vector>

namespace ompl_portfolio
{
    /// The name the OctoMap scene provider is registered under (registerOctomapSceneProvider).
    inline constexpr const char *kOctomapSceneProviderName = "octomap";

    /// A workspace known only as an occupancy octree: the tree as collision geometry (for
    /// validity checkers) and the obstacles segmented from it (for the scene a predictor sees),
    /// made once and shared.
    struct OctreeWorld
    {
        std::string source; ///< the file it was read from, or a description
        std::shared_ptr<const OctreeCollisionModel> collision;
        std::vector<WorkspaceObject> obstacles;
        /// The octree's known space (occupied or free): bounds for a problem that gives none.
        Eigen::AlignedBox3d knownBounds;
    };

    /// Segments `octree` (segmentOctree) and wraps it for collision checking.
    std::shared_ptr<const OctreeWorld> makeOctreeWorld(std::shared_ptr<const octomap::OcTree> octree,
                                                       const SegmentationParameters &segmentation,
                                                       int dimension, std::string source);

    /// readOctree(path) + makeOctreeWorld. Errors as readOctree and segmentOctree.
    std::shared_ptr<const OctreeWorld> loadOctreeWorld(const std::string &path,
                                                       const SegmentationParameters &segmentation = {},
                                                       int dimension = 3);

    /// `scene` with its obstacles replaced by `obstacles`, which go before the first GoalPose
    /// object (after everything if there is none); dimension, bounds and an arm's robot query
    /// (Scene::robot) are kept. What OctomapSceneProvider makes of its robot's scene.
    Scene withObstacles(Scene scene, const std::vector<WorkspaceObject> &obstacles);

    /// The scene of a problem whose obstacles come from an octree: the moving objects come
    /// from `robot` (a provider for the same problems - e.g. a RigidBodySceneProvider with no
    /// obstacles gives the body at start and goal; an arm's provider its links), its obstacles
    /// are replaced by the octree's. The octree's obstacles go before the first GoalPose object
    /// (after everything if there is none), the order of RigidBodySceneProvider.
    class OctomapSceneProvider : public SceneProvider
    {
    public:
        /// Throws Error for a null world or robot.
        OctomapSceneProvider(std::shared_ptr<const OctreeWorld> world, SceneProviderPtr robot);

        Scene sceneFor(const ompl::base::ProblemDefinition &pdef) const override;

        const OctreeWorld &world() const { return *world_; }
        const std::shared_ptr<const OctreeWorld> &worldPtr() const { return world_; }

    private:
        std::shared_ptr<const OctreeWorld> world_;
        SceneProviderPtr robot_;
    };

    /// Registers (or replaces) `provider` as kOctomapSceneProviderName in sceneProviders(), so a
    /// PortfolioPlanner with `scene_provider = octomap` uses it.
    void registerOctomapSceneProvider(std::shared_ptr<const OctomapSceneProvider> provider);
} // namespace ompl_portfolio
