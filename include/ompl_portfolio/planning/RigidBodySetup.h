// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include "ompl_portfolio/problems/RigidBodyProblem.h"
#include "ompl_portfolio/scene/SceneProvider.h"
#include "ompl_portfolio/scene/TriangleMesh.h"

#include <ompl/base/ProblemDefinition.h>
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

    /// The OMPL objects of one mesh problem, ready for any geometric planner.
    struct RigidBodyPlanningContext
    {
        ompl::base::SpaceInformationPtr si;
        ompl::base::ProblemDefinitionPtr pdef;
        std::shared_ptr<MeshValidityChecker> checker;
    };

    /// SE(2) (x, y of the volume) or SE(3) space with the problem's volume as bounds, the mesh
    /// validity checker over the loaded meshes, the problem's motion resolution if it has one,
    /// and a problem definition with its start and goal. Throws Error for an empty volume, a
    /// zero SE(3) rotation axis, a resolution outside (0, 1] or a mesh that does not load.
    RigidBodyPlanningContext makeRigidBodyContext(const RigidBodyProblem &problem);

    /// The workspace of a mesh problem: one obstacle per connected part of the world mesh
    /// (loadMeshObjects) and the robot at the problem definition's start states (StartPose) and
    /// goal state (GoalPose). Robot objects are the robot mesh's bounding box: pose = the state's
    /// pose times the box centre in the robot frame, extents = its size, geometry = the robot BVH
    /// in that frame. For SE(2) the scene is planar (dimension 2): positions at z = 0, yaw only,
    /// extents.z() = 0, as in Nav2dProblem::scene(); for SE(3) it is the full pose.
    class MeshSceneProvider : public SceneProvider
    {
    public:
        /// Loads both meshes; throws Error like loadMeshObjects.
        explicit MeshSceneProvider(const RigidBodyProblem &problem);

        /// From objects already loaded: `world` as loadMeshObjects gives it, `robotBody` the
        /// robot's bounding box in the robot frame (pose = box centre, extents, geometry centred on
        /// it), `volume` the bounds of the robot frame's origin.
        MeshSceneProvider(std::vector<WorkspaceObject> world, WorkspaceObject robotBody,
                          const Eigen::AlignedBox3d &volume, bool se3);

        /// Throws Error if the space is not the problem's SE(2) / SE(3) space, there is no start
        /// state, or the goal is not an ompl::base::GoalState.
        Scene sceneFor(const ompl::base::ProblemDefinition &pdef) const override;

    private:
        WorkspaceObject robotAt(const ompl::base::State *state, std::string name, ObjectKind kind) const;

        bool se3_;
        Eigen::AlignedBox3d volume_;
        std::vector<WorkspaceObject> world_;
        /// The robot's bounding box in the robot frame, its geometry centred on the box.
        WorkspaceObject robot_;
    };
} // namespace ompl_portfolio
