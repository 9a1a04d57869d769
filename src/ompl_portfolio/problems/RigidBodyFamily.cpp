// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_portfolio/problems/RigidBodyFamily.h"

#include "ompl_portfolio/core/Error.h"
#include "../core/JsonNesting.h"
#include "JsonFields.h"
#include "ompl_portfolio/core/SplitMix64.h"
#include "ompl_portfolio/problems/Nav2dProblem.h"
#include "ompl_portfolio/problems/RigidBodySetup.h"
#include "ompl_portfolio/scene/MeshWriter.h"
#include "ompl_portfolio/scene/RigidBodySceneProvider.h"

#include <nlohmann/json.hpp>
#include <ompl/base/ScopedState.h>
#include <ompl/base/spaces/SE3StateSpace.h>

#include <cmath>
#include <cstdio>

namespace ompl_portfolio
{
    using nlohmann::ordered_json;
    using namespace json_fields;

    namespace
    {
        Eigen::Vector3d vector3(const ordered_json &j, const char *key, const std::string &path)
        {
            const auto v = numbers(field(j, key, path), 3, path + key);
            return {v[0], v[1], v[2]};
        }

        Eigen::Vector3d positiveSize(const ordered_json &j, const char *key, const std::string &path)
        {
            const Eigen::Vector3d size = vector3(j, key, path);
            if (!(size.minCoeff() > 0.0))
                throw Error("field '" + path + key + "' must hold positive side lengths");
            return size;
        }

        ordered_json toJson(const Eigen::Vector3d &v)
        {
            return ordered_json::array({v.x(), v.y(), v.z()});
        }

        ordered_json poseToJson(const RigidBodyPose &pose)
        {
            return {{"position", toJson(pose.position)}, {"theta", pose.theta}, {"axis", toJson(pose.axis)}};
        }

        RigidBodyPose poseFromJson(const ordered_json &j, const std::string &path)
        {
            RigidBodyPose pose;
            pose.position = vector3(j, "position", path + ".");
            const ordered_json &theta = field(j, "theta", path + ".");
            if (!theta.is_number() || !std::isfinite(theta.get<double>()))
                throw Error("field '" + path + ".theta' must be a finite number");
            pose.theta = theta.get<double>();
            pose.axis = vector3(j, "axis", path + ".");
            if (pose.axis.norm() == 0.0)
                throw Error("field '" + path + ".axis' must not be zero");
            return pose;
        }

        Eigen::Affine3d boxFrame(const RigidBodyBox &box)
        {
            return Eigen::Translation3d(box.center) * box.orientation.normalized();
        }

        TriangleMesh worldMeshOf(const std::vector<RigidBodyBox> &boxes)
        {
            TriangleMesh world;
            for (const RigidBodyBox &box : boxes)
                world.append(boxMesh(MeshBox{Eigen::Vector3d::Zero(), box.size, 0.0}), boxFrame(box));
            return world;
        }

        /// A uniformly distributed rotation from three uniform numbers (Shoemake 1992).
        Eigen::Quaterniond randomRotation(SplitMix64 &rng)
        {
            const double u1 = rng.unit(), u2 = rng.unit(), u3 = rng.unit();
            const double a = std::sqrt(1.0 - u1), b = std::sqrt(u1);
            return Eigen::Quaterniond(b * std::cos(2.0 * M_PI * u3), a * std::sin(2.0 * M_PI * u2),
                                      a * std::cos(2.0 * M_PI * u2), b * std::sin(2.0 * M_PI * u3));
        }

        RigidBodyPose poseOf(const Eigen::Vector3d &position, const Eigen::Quaterniond &rotation)
        {
            const Eigen::AngleAxisd angleAxis(rotation.normalized());
            RigidBodyPose pose;
            pose.position = position;
            pose.theta = angleAxis.angle();
            pose.axis = angleAxis.angle() == 0.0 ? Eigen::Vector3d::UnitZ() : angleAxis.axis();
            return pose;
        }
    } // namespace

    RigidBodyFamilyProblem::RigidBodyFamilyProblem(std::string id, RigidBodyProblem problem,
                                                   std::optional<Eigen::Vector3d> robotBox,
                                                   std::vector<RigidBodyBox> worldBoxes,
                                                   std::string generatorJson)
        : id_(std::move(id)), problem_(std::move(problem)), robotBox_(std::move(robotBox)),
          worldBoxes_(std::move(worldBoxes)), generatorJson_(std::move(generatorJson))
    {
        if (id_.empty())
            throw Error("rigid-body problem: empty id");
        const bool boxes = robotBox_.has_value();
        if (boxes == worldBoxes_.empty() ||
            (!boxes && (problem_.robotMesh.empty() || problem_.worldMesh.empty())))
            throw Error("rigid-body problem '" + id_ +
                        "': robot and world must both be boxes or both be mesh files");
    }

    PlanningContext RigidBodyFamilyProblem::planningContext() const
    {
        const RigidBodyPlanningContext context =
            robotBox_
                ? makeRigidBodyContext(problem_,
                                       toBvh(boxMesh(MeshBox{Eigen::Vector3d::Zero(), *robotBox_, 0.0})),
                                       toBvh(worldMeshOf(worldBoxes_)))
                : makeRigidBodyContext(problem_);
        const auto checker = context.checker;
        return PlanningContext{context.si, context.pdef, [checker] { return checker->checks(); },
                               [checker] { checker->resetChecks(); }, {}};
    }

    SceneProviderPtr RigidBodyFamilyProblem::sceneProvider() const
    {
        if (!robotBox_)
            return makeMeshSceneProvider(problem_);
        std::vector<WorkspaceObject> world;
        for (std::size_t i = 0; i < worldBoxes_.size(); ++i)
        {
            WorkspaceObject object;
            object.name = "obstacle" + std::to_string(i);
            object.pose.position = worldBoxes_[i].center;
            object.pose.orientation = worldBoxes_[i].orientation.normalized();
            object.extents = worldBoxes_[i].size;
            world.push_back(std::move(object));
        }
        WorkspaceObject body;
        body.extents = *robotBox_;
        return std::make_shared<RigidBodySceneProvider>(problem_.se3, problem_.volume, std::move(world),
                                                        std::move(body));
    }

    Scene RigidBodyFamilyProblem::scene() const
    {
        return sceneProvider()->sceneFor(*planningContext().pdef);
    }

    std::string RigidBodyFamilyProblem::toJsonLine() const
    {
        ordered_json j;
        j["format"] = kProblemFormat;
        j["id"] = id_;
        j["family"] = family_;
        j["space"] = problem_.se3 ? "se3" : "se2";
        j["volume"] = {{"min", toJson(problem_.volume.min())}, {"max", toJson(problem_.volume.max())}};
        if (robotBox_)
            j["robot"] = {{"shape", "box"}, {"size", toJson(*robotBox_)}};
        else
            j["robot"] = {{"shape", "mesh"}, {"file", problem_.robotMesh}};
        if (!worldBoxes_.empty())
        {
            ordered_json boxes = ordered_json::array();
            for (const RigidBodyBox &box : worldBoxes_)
            {
                const Eigen::Quaterniond q = box.orientation.normalized();
                boxes.push_back({{"center", toJson(box.center)},
                                 {"orientation", ordered_json::array({q.w(), q.x(), q.y(), q.z()})},
                                 {"size", toJson(box.size)}});
            }
            j["world"] = {{"shape", "boxes"}, {"boxes", std::move(boxes)}};
        }
        else
            j["world"] = {{"shape", "mesh"}, {"file", problem_.worldMesh}};
        j["start"] = poseToJson(problem_.start);
        j["goal"] = poseToJson(problem_.goal);
        if (problem_.longestValidSegmentFraction)
            j["longest_valid_segment_fraction"] = *problem_.longestValidSegmentFraction;
        j["generator"] = ordered_json::parse(generatorJson_);
        return j.dump();
    }

    std::shared_ptr<const RigidBodyFamilyProblem>
    RigidBodyFamilyProblem::fromJsonLine(const std::string &line)
    {
        const ordered_json j = parseFamilyLine(line, kFamily);
        const std::string id = text(j, "id", "");

        RigidBodyProblem problem;
        const std::string space = text(j, "space", "");
        if (space != "se2" && space != "se3")
            throw Error("field 'space' must be \"se2\" or \"se3\"");
        problem.se3 = space == "se3";
        const ordered_json &volume = field(j, "volume", "");
        problem.volume =
            Eigen::AlignedBox3d(vector3(volume, "min", "volume."), vector3(volume, "max", "volume."));
        for (int a = 0; a < (problem.se3 ? 3 : 2); ++a)
            if (!(problem.volume.min()[a] < problem.volume.max()[a]))
                throw Error("field 'volume' must have min < max on each axis");

        std::optional<Eigen::Vector3d> robotBox;
        const ordered_json &robot = field(j, "robot", "");
        const std::string robotShape = text(robot, "shape", "robot.");
        if (robotShape == "box")
            robotBox = positiveSize(robot, "size", "robot.");
        else if (robotShape == "mesh")
            problem.robotMesh = text(robot, "file", "robot.");
        else
            throw Error("field 'robot.shape' must be \"box\" or \"mesh\"");

        std::vector<RigidBodyBox> worldBoxes;
        const ordered_json &world = field(j, "world", "");
        const std::string worldShape = text(world, "shape", "world.");
        if (worldShape == "boxes")
        {
            const ordered_json &boxes = field(world, "boxes", "world.");
            if (!boxes.is_array() || boxes.empty())
                throw Error("field 'world.boxes' must be a non-empty array");
            for (std::size_t i = 0; i < boxes.size(); ++i)
            {
                const std::string path = "world.boxes[" + std::to_string(i) + "].";
                RigidBodyBox box;
                box.center = vector3(boxes[i], "center", path);
                const auto q = numbers(field(boxes[i], "orientation", path), 4, path + "orientation");
                box.orientation = Eigen::Quaterniond(q[0], q[1], q[2], q[3]);
                if (box.orientation.norm() == 0.0)
                    throw Error("field '" + path + "orientation' must not be zero");
                box.size = positiveSize(boxes[i], "size", path);
                worldBoxes.push_back(box);
            }
        }
        else if (worldShape == "mesh")
            problem.worldMesh = text(world, "file", "world.");
        else
            throw Error("field 'world.shape' must be \"boxes\" or \"mesh\"");

        problem.start = poseFromJson(field(j, "start", ""), "start");
        problem.goal = poseFromJson(field(j, "goal", ""), "goal");
        if (j.contains("longest_valid_segment_fraction"))
        {
            const ordered_json &f = j["longest_valid_segment_fraction"];
            if (!f.is_number() || !(f.get<double>() > 0.0 && f.get<double>() <= 1.0))
                throw Error("field 'longest_valid_segment_fraction' must be a number in (0, 1]");
            problem.longestValidSegmentFraction = f.get<double>();
        }
        const ordered_json &generator = field(j, "generator", "");
        if (!generator.is_object())
            throw Error("field 'generator' must be an object");
        return std::make_shared<RigidBodyFamilyProblem>(id, std::move(problem), robotBox,
                                                        std::move(worldBoxes), generator.dump());
    }

    RigidBodyBoxGenerator::RigidBodyBoxGenerator(RigidBodyBoxParameters parameters)
        : parameters_(std::move(parameters))
    {
        const RigidBodyBoxParameters &p = parameters_;
        if (!(p.workspace > 0) || !(p.robotSize.minCoeff() > 0) || p.minObstacles < 1 ||
            p.maxObstacles < p.minObstacles || !(p.obstacleSizeMin > 0) ||
            p.obstacleSizeMax < p.obstacleSizeMin || !(p.endMargin >= 0) || 2 * p.endMargin >= p.workspace ||
            p.placementAttempts < 1)
            throw Error("rigid-body generator: parameters out of range");
    }

    RigidBodyFamilyProblem RigidBodyBoxGenerator::generate(std::uint64_t seed, std::uint64_t index) const
    {
        const RigidBodyBoxParameters &p = parameters_;
        // One stream per (seed, index): a problem never depends on how many came before it.
        SplitMix64 rng(seed * 0x9e3779b97f4a7c15ULL ^ (index + 0x51ed270b27a1f3c5ULL));
        rng.next();
        std::vector<RigidBodyBox> boxes(
            static_cast<std::size_t>(rng.integer(p.minObstacles, p.maxObstacles)));
        for (RigidBodyBox &box : boxes)
        {
            box.center = Eigen::Vector3d(rng.uniform(0.25, 0.75) * p.workspace, rng.uniform(0.0, p.workspace),
                                         rng.uniform(0.0, p.workspace));
            box.orientation = randomRotation(rng);
            box.size = Eigen::Vector3d(rng.uniform(p.obstacleSizeMin, p.obstacleSizeMax),
                                       rng.uniform(p.obstacleSizeMin, p.obstacleSizeMax),
                                       rng.uniform(p.obstacleSizeMin, p.obstacleSizeMax));
        }
        RigidBodyProblem problem;
        problem.se3 = true;
        problem.volume = Eigen::AlignedBox3d(Eigen::Vector3d::Zero(), Eigen::Vector3d::Constant(p.workspace));
        const auto world = toBvh(worldMeshOf(boxes));
        const auto robot = toBvh(boxMesh(MeshBox{Eigen::Vector3d::Zero(), p.robotSize, 0.0}));
        const RigidBodyPlanningContext context = makeRigidBodyContext(problem, robot, world);
        // Start near x = 0, goal near x = workspace, each redrawn until the robot touches no box.
        auto place = [&](double x)
        {
            RigidBodyPose pose;
            for (int attempt = 0; attempt < p.placementAttempts; ++attempt)
            {
                pose =
                    poseOf(Eigen::Vector3d(x, rng.uniform(0.0, p.workspace), rng.uniform(0.0, p.workspace)),
                           randomRotation(rng));
                ompl::base::ScopedState<> state(context.si);
                setRigidBodyState(state, pose, true);
                if (context.checker->isValid(state.get()))
                    break;
            }
            return pose;
        };
        problem.start = place(p.endMargin);
        problem.goal = place(p.workspace - p.endMargin);
        char id[64];
        std::snprintf(id, sizeof id, "rigid-body-s%llu-%06llu", static_cast<unsigned long long>(seed),
                      static_cast<unsigned long long>(index));
        const ordered_json generator = {{"name", "rigid-body-boxes"}, {"seed", seed}, {"index", index}};
        return RigidBodyFamilyProblem(id, std::move(problem), p.robotSize, std::move(boxes),
                                      generator.dump());
    }
} // namespace ompl_portfolio
