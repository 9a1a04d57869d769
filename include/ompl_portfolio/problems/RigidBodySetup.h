// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include "ompl_portfolio/geometry/OctreeCollisionModel.h"
#include "ompl_portfolio/problems/RigidBodyProblem.h"
#include "ompl_portfolio/scene/OctomapSceneProvider.h"
#include "ompl_portfolio/scene/RigidBodySceneProvider.h"
#include "ompl_portfolio/scene/TriangleMesh.h"

#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateValidityChecker.h>

#include <atomic>
#include <cstdint>
#include <memory>
#include <vector>

namespace ompl_portfolio
{
    /// Collision of the robot mesh at the state's pose against the world mesh (FCL, BVH against
    /// BVH), plus the state space's bounds of the robot frame's origin; SE(2) states place the
    /// robot at z = 0 turned about z. Counts its calls like BlockValidityChecker. isValid is
    /// thread-safe: every query has its own FCL state, and FCL reads OBBRSS models in place
    /// (other BV types it would transform, i.e. modify).
    ///
    /// Meshes are surfaces, as in OMPL.app: a robot entirely inside a closed obstacle (or an
    /// obstacle entirely inside the robot) touches no triangle and counts as valid. The motion
    /// resolution keeps a path from jumping into such a pose from a valid one.
    class MeshValidityChecker : public ompl::base::StateValidityChecker
    {
    public:
        /// `si` must hold an SE2StateSpace or an SE3StateSpace; throws Error otherwise.
        MeshValidityChecker(const ompl::base::SpaceInformationPtr &si, std::shared_ptr<const MeshBvh> robot,
                            std::shared_ptr<const MeshBvh> world);

        bool isValid(const ompl::base::State *state) const override;

        std::uint64_t checks() const { return checks_.load(std::memory_order_relaxed); }
        void resetChecks() { checks_.store(0, std::memory_order_relaxed); }

    private:
        std::shared_ptr<const MeshBvh> robot_;
        std::shared_ptr<const MeshBvh> world_;
        bool se3_;
        mutable std::atomic<std::uint64_t> checks_{0};
    };

    /// Collision of the robot (any FCL geometry: a box primitive, a mesh BVH) at the state's pose
    /// against an occupancy octree (OctreeCollisionModel: only occupied voxels collide), plus the
    /// state space's bounds; SE(2) states place the robot at z = 0 turned about z. Counts its
    /// calls like MeshValidityChecker; isValid is thread-safe.
    class OctreeValidityChecker : public ompl::base::StateValidityChecker
    {
    public:
        /// `si` must hold an SE2StateSpace or an SE3StateSpace; throws Error otherwise or for a
        /// null robot or octree.
        OctreeValidityChecker(const ompl::base::SpaceInformationPtr &si,
                              std::shared_ptr<const fcl::CollisionGeometry<double>> robot,
                              std::shared_ptr<const OctreeCollisionModel> octree);

        bool isValid(const ompl::base::State *state) const override;

        std::uint64_t checks() const { return checks_.load(std::memory_order_relaxed); }
        void resetChecks() { checks_.store(0, std::memory_order_relaxed); }

    private:
        std::shared_ptr<const fcl::CollisionGeometry<double>> robot_;
        std::shared_ptr<const OctreeCollisionModel> octree_;
        bool se3_;
        mutable std::atomic<std::uint64_t> checks_{0};
    };

    /// The OMPL objects of one mesh problem, ready for any geometric planner.
    struct RigidBodyPlanningContext
    {
        ompl::base::SpaceInformationPtr si;
        ompl::base::ProblemDefinitionPtr pdef;
        std::shared_ptr<MeshValidityChecker> checker;
    };

    /// SE(2) (x, y of the volume) or SE(3) space with the problem's volume as bounds, the mesh
    /// validity checker over the meshes placed as OMPL.app places them (readTriangleMesh's frame,
    /// the robot centred by readRobotMesh), the problem's motion resolution if it has one,
    /// and a problem definition with its start and goal. Throws Error for an empty volume, a
    /// zero SE(3) rotation axis, a resolution outside (0, 1] or a mesh that does not load.
    RigidBodyPlanningContext makeRigidBodyContext(const RigidBodyProblem &problem);
    /// The same with the robot's and the world's collision geometry given (e.g. generated boxes)
    /// instead of loaded from the problem's mesh files.
    RigidBodyPlanningContext makeRigidBodyContext(const RigidBodyProblem &problem,
                                                  std::shared_ptr<const MeshBvh> robot,
                                                  std::shared_ptr<const MeshBvh> world);

    /// Writes `pose` into a state of an SE3StateSpace (`se3`) or an SE2StateSpace (x, y, theta).
    void setRigidBodyState(ompl::base::ScopedState<> &state, const RigidBodyPose &pose, bool se3);

    /// The OMPL objects of a rigid-body problem planned against an octree.
    struct RigidBodyOctreeContext
    {
        ompl::base::SpaceInformationPtr si;
        ompl::base::ProblemDefinitionPtr pdef;
        std::shared_ptr<OctreeValidityChecker> checker;
    };

    /// As makeRigidBodyContext, the world being the octree: the problem's `worldMesh` is not
    /// used. Throws Error as makeRigidBodyContext.
    RigidBodyOctreeContext
    makeRigidBodyOctreeContext(const RigidBodyProblem &problem,
                               std::shared_ptr<const fcl::CollisionGeometry<double>> robot,
                               std::shared_ptr<const OctreeCollisionModel> octree);

    /// The robot of a mesh problem (`robotMesh`, centred as OMPL.app centres it) as collision
    /// geometry.
    std::shared_ptr<const MeshBvh> loadRobotBvh(const RigidBodyProblem &problem);

    /// The scene of a problem planned against an octree: the world's segmented obstacles and
    /// the robot mesh's bounding box at the start and goal (as makeMeshSceneProvider does for a
    /// world mesh). Throws Error like readRobotMesh.
    std::shared_ptr<OctomapSceneProvider> makeOctomapSceneProvider(const RigidBodyProblem &problem,
                                                                   std::shared_ptr<const OctreeWorld> world);

    /// The scene of a mesh problem: the world mesh's connected parts (loadMeshObjects) and the
    /// robot mesh's bounding box at the start and goal. Throws Error like loadMeshObjects.
    std::shared_ptr<RigidBodySceneProvider> makeMeshSceneProvider(const RigidBodyProblem &problem);
} // namespace ompl_portfolio
