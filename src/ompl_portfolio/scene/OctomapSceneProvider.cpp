// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_portfolio/scene/OctomapSceneProvider.h"

#include "ompl_portfolio/core/Error.h"
#include "ompl_portfolio/scene/Octree.h"

#include <octomap/OcTree.h>

#include <algorithm>

namespace ompl_portfolio
{
    std::shared_ptr<const OctreeWorld> makeOctreeWorld(std::shared_ptr<const octomap::OcTree> octree,
                                                       const SegmentationParameters &segmentation,
                                                       int dimension, std::string source)
    {
        if (!octree)
            throw Error("octree world: no octree");
        auto world = std::make_shared<OctreeWorld>();
        world->source = std::move(source);
        try
        {
            world->obstacles = segmentOctree(*octree, segmentation, dimension);
        }
        catch (const Error &e)
        {
            throw Error("octree '" + world->source + "': " + e.what());
        }
        double x0, y0, z0, x1, y1, z1;
        octree->getMetricMin(x0, y0, z0);
        octree->getMetricMax(x1, y1, z1);
        if (octree->size() > 0)
            world->knownBounds =
                Eigen::AlignedBox3d(Eigen::Vector3d(x0, y0, z0), Eigen::Vector3d(x1, y1, z1));
        world->collision = std::make_shared<const OctreeCollisionModel>(std::move(octree));
        return world;
    }

    std::shared_ptr<const OctreeWorld>
    loadOctreeWorld(const std::string &path, const SegmentationParameters &segmentation, int dimension)
    {
        return makeOctreeWorld(readOctree(path), segmentation, dimension, path);
    }

    OctomapSceneProvider::OctomapSceneProvider(std::shared_ptr<const OctreeWorld> world,
                                               SceneProviderPtr robot)
        : world_(std::move(world)), robot_(std::move(robot))
    {
        if (!world_ || !robot_)
            throw Error("octomap scene provider: an octree world and a robot provider are required");
    }

    Scene withObstacles(Scene scene, const std::vector<WorkspaceObject> &obstacles)
    {
        std::vector<WorkspaceObject> objects;
        bool placed = false;
        for (WorkspaceObject &object : scene.objects)
        {
            if (object.kind == ObjectKind::Obstacle)
                continue;
            if (object.kind == ObjectKind::GoalPose && !placed)
            {
                objects.insert(objects.end(), obstacles.begin(), obstacles.end());
                placed = true;
            }
            objects.push_back(std::move(object));
        }
        if (!placed)
            objects.insert(objects.end(), obstacles.begin(), obstacles.end());
        scene.objects = std::move(objects);
        return scene; // dimension, bounds and an arm's robot query stay the robot's
    }

    Scene OctomapSceneProvider::sceneFor(const ompl::base::ProblemDefinition &pdef) const
    {
        return withObstacles(robot_->sceneFor(pdef), world_->obstacles);
    }

    void registerOctomapSceneProvider(std::shared_ptr<const OctomapSceneProvider> provider)
    {
        if (!provider)
            throw Error("registerOctomapSceneProvider: no provider");
        sceneProviders().set(kOctomapSceneProviderName, std::move(provider));
    }
} // namespace ompl_portfolio
