// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_portfolio/problems/RigidBodySetup.h"

#include "ompl_portfolio/core/Error.h"
#include "ompl_portfolio/scene/MeshLoader.h"
#include "ompl_portfolio/scene/RigidBodySceneProvider.h"

#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/narrowphase/collision.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/base/spaces/SE3StateSpace.h>

#include <cmath>
#include <functional>

namespace ompl_portfolio
{
    namespace
    {
        bool isSe3(const ompl::base::StateSpacePtr &space, const std::string &who)
        {
            if (dynamic_cast<const ompl::base::SE3StateSpace *>(space.get()) != nullptr)
                return true;
            if (dynamic_cast<const ompl::base::SE2StateSpace *>(space.get()) != nullptr)
                return false;
            throw Error(who + ": expected an SE2StateSpace or SE3StateSpace, found '" + space->getName() +
                        "'");
        }

        void checkProblem(const RigidBodyProblem &problem)
        {
            const int axes = problem.se3 ? 3 : 2;
            for (int a = 0; a < axes; ++a)
                if (!(problem.volume.min()[a] < problem.volume.max()[a]))
                    throw Error("rigid body problem: volume.min." + std::string(1, "xyz"[a]) +
                                " must be less than volume.max." + std::string(1, "xyz"[a]));
            if (problem.se3 && (problem.start.axis.norm() == 0.0 || problem.goal.axis.norm() == 0.0))
                throw Error("rigid body problem: a rotation axis (start.axis / goal.axis) is zero");
            if (problem.longestValidSegmentFraction &&
                !(*problem.longestValidSegmentFraction > 0.0 && *problem.longestValidSegmentFraction <= 1.0))
                throw Error("rigid body problem: longest_valid_segment_fraction must be in (0, 1]");
        }
    } // namespace

    void setRigidBodyState(ompl::base::ScopedState<> &state, const RigidBodyPose &pose, bool se3)
    {
        if (se3)
        {
            auto *s = state->as<ompl::base::SE3StateSpace::StateType>();
            s->setXYZ(pose.position.x(), pose.position.y(), pose.position.z());
            const Eigen::Quaterniond q = pose.orientation();
            s->rotation().w = q.w();
            s->rotation().x = q.x();
            s->rotation().y = q.y();
            s->rotation().z = q.z();
        }
        else
        {
            auto *s = state->as<ompl::base::SE2StateSpace::StateType>();
            s->setXY(pose.position.x(), pose.position.y());
            s->setYaw(pose.theta);
        }
    }

    MeshValidityChecker::MeshValidityChecker(const ompl::base::SpaceInformationPtr &si,
                                             std::shared_ptr<const MeshBvh> robot,
                                             std::shared_ptr<const MeshBvh> world)
        : ompl::base::StateValidityChecker(si), robot_(std::move(robot)), world_(std::move(world)),
          se3_(isSe3(si->getStateSpace(), "mesh validity checker"))
    {
        if (!robot_ || !world_)
            throw Error("mesh validity checker: robot and world meshes are required");
    }

    bool MeshValidityChecker::isValid(const ompl::base::State *state) const
    {
        checks_.fetch_add(1, std::memory_order_relaxed);
        if (!si_->satisfiesBounds(state))
            return false;
        const fcl::CollisionRequestd request; // first contact only, no contact details
        fcl::CollisionResultd result;
        fcl::collide(robot_.get(), rigidBodyPose(state, se3_), world_.get(), fcl::Transform3d::Identity(),
                     request, result);
        return !result.isCollision();
    }

    RigidBodyPlanningContext makeRigidBodyContext(const RigidBodyProblem &problem)
    {
        checkProblem(problem);
        // As OMPL.app: the robot's frame is centred on its vertices, the world stays as read.
        return makeRigidBodyContext(problem, loadRobotBvh(problem), loadMesh(problem.worldMesh));
    }

    OctreeValidityChecker::OctreeValidityChecker(const ompl::base::SpaceInformationPtr &si,
                                                 std::shared_ptr<const fcl::CollisionGeometry<double>> robot,
                                                 std::shared_ptr<const OctreeCollisionModel> octree)
        : ompl::base::StateValidityChecker(si), robot_(std::move(robot)), octree_(std::move(octree)),
          se3_(isSe3(si->getStateSpace(), "octree validity checker"))
    {
        if (!robot_ || !octree_)
            throw Error("octree validity checker: robot geometry and octree are required");
    }

    bool OctreeValidityChecker::isValid(const ompl::base::State *state) const
    {
        checks_.fetch_add(1, std::memory_order_relaxed);
        if (!si_->satisfiesBounds(state))
            return false;
        return !octree_->collides(*robot_, rigidBodyPose(state, se3_));
    }

    namespace
    {
        /// The problem's SE(2) or SE(3) space with its volume as bounds, and its start and goal.
        template <typename Context, typename Checker>
        Context contextOf(
            const RigidBodyProblem &problem,
            const std::function<std::shared_ptr<Checker>(const ompl::base::SpaceInformationPtr &)> &checker)
        {
            checkProblem(problem);

            ompl::base::StateSpacePtr space;
            const int axes = problem.se3 ? 3 : 2;
            ompl::base::RealVectorBounds bounds(static_cast<unsigned>(axes));
            for (int a = 0; a < axes; ++a)
            {
                bounds.setLow(static_cast<unsigned>(a), problem.volume.min()[a]);
                bounds.setHigh(static_cast<unsigned>(a), problem.volume.max()[a]);
            }
            if (problem.se3)
            {
                auto se3 = std::make_shared<ompl::base::SE3StateSpace>();
                se3->setBounds(bounds);
                space = se3;
            }
            else
            {
                auto se2 = std::make_shared<ompl::base::SE2StateSpace>();
                se2->setBounds(bounds);
                space = se2;
            }

            Context context;
            context.si = std::make_shared<ompl::base::SpaceInformation>(space);
            context.checker = checker(context.si);
            context.si->setStateValidityChecker(context.checker);
            if (problem.longestValidSegmentFraction)
                context.si->setStateValidityCheckingResolution(*problem.longestValidSegmentFraction);
            context.si->setup();

            ompl::base::ScopedState<> start(space), goal(space);
            setRigidBodyState(start, problem.start, problem.se3);
            setRigidBodyState(goal, problem.goal, problem.se3);
            context.pdef = std::make_shared<ompl::base::ProblemDefinition>(context.si);
            context.pdef->setStartAndGoalStates(start, goal);
            return context;
        }
    } // namespace

    RigidBodyOctreeContext
    makeRigidBodyOctreeContext(const RigidBodyProblem &problem,
                               std::shared_ptr<const fcl::CollisionGeometry<double>> robot,
                               std::shared_ptr<const OctreeCollisionModel> octree)
    {
        return contextOf<RigidBodyOctreeContext, OctreeValidityChecker>(
            problem, [&](const ompl::base::SpaceInformationPtr &si)
            { return std::make_shared<OctreeValidityChecker>(si, robot, octree); });
    }

    std::shared_ptr<const MeshBvh> loadRobotBvh(const RigidBodyProblem &problem)
    {
        return toBvh(readRobotMesh(problem.robotMesh, !problem.se3).mesh);
    }

    RigidBodyPlanningContext makeRigidBodyContext(const RigidBodyProblem &problem,
                                                  std::shared_ptr<const MeshBvh> robot,
                                                  std::shared_ptr<const MeshBvh> world)
    {
        return contextOf<RigidBodyPlanningContext, MeshValidityChecker>(
            problem, [&](const ompl::base::SpaceInformationPtr &si)
            { return std::make_shared<MeshValidityChecker>(si, robot, world); });
    }

    namespace
    {
        /// The robot mesh's bounding box in the robot frame, its geometry centred on the box.
        WorkspaceObject robotBodyOf(const TriangleMesh &robot)
        {
            const Eigen::AlignedBox3d box = robot.bounds();
            WorkspaceObject body;
            body.name = "robot";
            body.pose.position = box.center();
            body.extents = box.sizes();
            body.shape = ShapeKind::Mesh;
            body.geometry = toBvh(robot.transformed(Eigen::Affine3d(Eigen::Translation3d(-box.center()))));
            return body;
        }
    } // namespace

    std::shared_ptr<OctomapSceneProvider> makeOctomapSceneProvider(const RigidBodyProblem &problem,
                                                                   std::shared_ptr<const OctreeWorld> world)
    {
        auto robot = std::make_shared<RigidBodySceneProvider>(
            problem.se3, problem.volume, std::vector<WorkspaceObject>{},
            robotBodyOf(readRobotMesh(problem.robotMesh, !problem.se3).mesh));
        return std::make_shared<OctomapSceneProvider>(std::move(world), std::move(robot));
    }

    std::shared_ptr<RigidBodySceneProvider> makeMeshSceneProvider(const RigidBodyProblem &problem)
    {
        return std::make_shared<RigidBodySceneProvider>(
            problem.se3, problem.volume, loadMeshObjects(problem.worldMesh, ObjectKind::Obstacle),
            robotBodyOf(readRobotMesh(problem.robotMesh, !problem.se3).mesh));
    }
} // namespace ompl_portfolio
