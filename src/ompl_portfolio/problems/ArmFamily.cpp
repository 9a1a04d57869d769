// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_portfolio/problems/ArmFamily.h"

#include "ompl_portfolio/core/Error.h"
#include "../core/JsonNesting.h"
#include "JsonFields.h"
#include "ompl_portfolio/problems/Nav2dProblem.h"
#include "ompl_portfolio/robot/GroupStateSpace.h"
#include "ompl_portfolio/robot/RobotCollisionChecker.h"
#include "ompl_portfolio/scene/Octree.h"

#include <fcl/narrowphase/collision.h>
#include <nlohmann/json.hpp>
#include <ompl/base/ScopedState.h>
#include <ompl/base/goals/GoalState.h>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <mutex>
#include <set>

#ifndef OMPL_PORTFOLIO_ROBOTS_DIR
#define OMPL_PORTFOLIO_ROBOTS_DIR ""
#endif

namespace ompl_portfolio
{
    using nlohmann::ordered_json;
    using namespace json_fields;
    namespace fs = std::filesystem;

    namespace
    {
        /// RobotValidityChecker that counts its calls (the labeller records a planner's checks).
        class CountingRobotValidityChecker : public robot::RobotValidityChecker
        {
        public:
            using robot::RobotValidityChecker::RobotValidityChecker;
            bool isValid(const ompl::base::State *state) const override
            {
                checks_.fetch_add(1, std::memory_order_relaxed);
                return robot::RobotValidityChecker::isValid(state);
            }
            std::uint64_t checks() const { return checks_.load(std::memory_order_relaxed); }
            void resetChecks() { checks_.store(0, std::memory_order_relaxed); }

        private:
            mutable std::atomic<std::uint64_t> checks_{0};
        };

        const char *shapeName(robot::CollisionShape::Kind kind)
        {
            switch (kind)
            {
            case robot::CollisionShape::Kind::Box:
                return "box";
            case robot::CollisionShape::Kind::Cylinder:
                return "cylinder";
            case robot::CollisionShape::Kind::Sphere:
                return "sphere";
            case robot::CollisionShape::Kind::Mesh:
                return "mesh";
            }
            throw Error("arm problem: unknown obstacle shape");
        }

        ordered_json toJson(const Eigen::Vector3d &v)
        {
            return ordered_json::array({v.x(), v.y(), v.z()});
        }

        ordered_json obstacleToJson(const ArmObstacle &obstacle)
        {
            ordered_json j;
            j["name"] = obstacle.name;
            j["shape"] = shapeName(obstacle.kind);
            if (obstacle.kind == robot::CollisionShape::Kind::Mesh)
            {
                if (!obstacle.mesh)
                    throw Error("arm problem: mesh obstacle '" + obstacle.name + "' without triangles");
                j["scale"] = toJson(obstacle.size);
                ordered_json vertices = ordered_json::array(), triangles = ordered_json::array();
                for (const Eigen::Vector3d &v : obstacle.mesh->vertices)
                    vertices.push_back(toJson(v));
                for (const auto &t : obstacle.mesh->triangles)
                    triangles.push_back(ordered_json::array({t[0], t[1], t[2]}));
                j["vertices"] = std::move(vertices);
                j["triangles"] = std::move(triangles);
            }
            else if (obstacle.kind == robot::CollisionShape::Kind::Box)
                j["size"] = toJson(obstacle.size);
            else
                j["radius"] = obstacle.size.x();
            if (obstacle.kind == robot::CollisionShape::Kind::Cylinder)
                j["length"] = obstacle.size.y();
            j["position"] = toJson(obstacle.pose.position);
            const Eigen::Quaterniond &q = obstacle.pose.orientation;
            j["orientation"] = ordered_json::array({q.w(), q.x(), q.y(), q.z()});
            return j;
        }

        double positive(const ordered_json &j, const char *key, const std::string &path)
        {
            const double v = number(field(j, key, path), path + key);
            if (!(v > 0.0))
                throw Error("field '" + path + key + "' must be positive");
            return v;
        }

        /// Vertices beyond this per mesh obstacle make a line too large to be a problem line.
        constexpr std::size_t kMaxMeshVertices = 1'000'000;

        /// `vertices` ([x, y, z] lists) and `triangles` ([a, b, c] vertex indices) of a mesh obstacle.
        TriangleMesh meshFromJson(const ordered_json &j, const std::string &path)
        {
            const ordered_json &vertices = field(j, "vertices", path);
            const ordered_json &triangles = field(j, "triangles", path);
            if (!vertices.is_array() || !triangles.is_array() || triangles.empty())
                throw Error("field '" + path + "vertices' and '" + path +
                            "triangles' must be arrays, at least one triangle");
            if (vertices.size() > kMaxMeshVertices || triangles.size() > 2 * kMaxMeshVertices)
                throw Error("field '" + path + "vertices': more than " + std::to_string(kMaxMeshVertices) +
                            " vertices or twice as many triangles");
            TriangleMesh mesh;
            for (std::size_t i = 0; i < vertices.size(); ++i)
            {
                const auto v = numbers(vertices[i], 3, path + "vertices[" + std::to_string(i) + "]");
                mesh.vertices.emplace_back(v[0], v[1], v[2]);
            }
            for (std::size_t i = 0; i < triangles.size(); ++i)
            {
                const std::string where = path + "triangles[" + std::to_string(i) + "]";
                const auto t = numbers(triangles[i], 3, where);
                std::array<int, 3> triangle{};
                for (int c = 0; c < 3; ++c)
                {
                    if (!(t[c] >= 0.0 && t[c] < static_cast<double>(vertices.size()) &&
                          t[c] == std::floor(t[c])))
                        throw Error("field '" + where + "' must hold vertex indices below " +
                                    std::to_string(vertices.size()));
                    triangle[c] = static_cast<int>(t[c]);
                }
                mesh.triangles.push_back(triangle);
            }
            return mesh;
        }

        ArmObstacle obstacleFromJson(const ordered_json &j, const std::string &path)
        {
            if (!j.is_object())
                throw Error("field '" + path.substr(0, path.size() - 1) + "' must be an object");
            ArmObstacle obstacle;
            obstacle.name = text(j, "name", path);
            const std::string shape = text(j, "shape", path);
            if (shape == "box")
            {
                obstacle.kind = robot::CollisionShape::Kind::Box;
                const auto size = numbers(field(j, "size", path), 3, path + "size");
                obstacle.size = Eigen::Vector3d(size[0], size[1], size[2]);
                if (!(obstacle.size.minCoeff() > 0.0))
                    throw Error("field '" + path + "size' must hold positive side lengths");
            }
            else if (shape == "cylinder")
            {
                obstacle.kind = robot::CollisionShape::Kind::Cylinder;
                obstacle.size =
                    Eigen::Vector3d(positive(j, "radius", path), positive(j, "length", path), 0.0);
            }
            else if (shape == "sphere")
            {
                obstacle.kind = robot::CollisionShape::Kind::Sphere;
                obstacle.size = Eigen::Vector3d(positive(j, "radius", path), 0.0, 0.0);
            }
            else if (shape == "mesh")
            {
                obstacle.kind = robot::CollisionShape::Kind::Mesh;
                obstacle.mesh = std::make_shared<const TriangleMesh>(meshFromJson(j, path));
                const auto scale = numbers(field(j, "scale", path), 3, path + "scale");
                obstacle.size = Eigen::Vector3d(scale[0], scale[1], scale[2]);
                if (!(obstacle.size.cwiseAbs().minCoeff() > 0.0))
                    throw Error("field '" + path + "scale' must hold non-zero factors");
            }
            else
                throw Error("field '" + path +
                            "shape' must be \"box\", \"cylinder\", \"sphere\" or \"mesh\"");
            const auto p = numbers(field(j, "position", path), 3, path + "position");
            const auto q = numbers(field(j, "orientation", path), 4, path + "orientation");
            Eigen::Quaterniond rotation(q[0], q[1], q[2], q[3]);
            if (!(rotation.norm() > 1e-9))
                throw Error("field '" + path + "orientation' must not be zero");
            // A unit quaternion is kept bit for bit (so lines read back to the same bytes).
            if (std::abs(rotation.norm() - 1.0) > 1e-12)
                rotation.normalize();
            obstacle.pose.position = Eigen::Vector3d(p[0], p[1], p[2]);
            obstacle.pose.orientation = rotation;
            return obstacle;
        }

        std::vector<double> jointVector(const ordered_json &j, const char *key, std::size_t n)
        {
            return numbers(field(j, key, ""), n, key);
        }

        void checkInLimits(const robot::RobotModel &model, const robot::PlanningGroup &group,
                           const std::vector<double> &values, const std::string &what)
        {
            if (values.size() != group.size())
                throw Error("field '" + what + "' has " + std::to_string(values.size()) + " values, group '" +
                            group.name() + "' has " + std::to_string(group.size()) + " joints");
            for (std::size_t i = 0; i < values.size(); ++i)
            {
                const robot::Joint &joint = model.joints()[group.jointIndices()[i]];
                if (!std::isfinite(values[i]))
                    throw Error("field '" + what + "' must hold finite numbers");
                if (joint.type != robot::Joint::Type::Continuous &&
                    (values[i] < joint.lower - 1e-9 || values[i] > joint.upper + 1e-9))
                    throw Error("field '" + what + "[" + std::to_string(i) +
                                "]' = " + std::to_string(values[i]) + " is outside the limits of joint '" +
                                joint.name + "' [" + std::to_string(joint.lower) + ", " +
                                std::to_string(joint.upper) + "]");
            }
        }

        /// An arm problem's allowed collisions as the checker takes them: the SRDF's disabled
        /// pairs plus the allowed link - link pairs, and the allowed (link, obstacle index) contacts.
        struct ArmAllowances
        {
            std::vector<std::pair<std::string, std::string>> disabledPairs;
            std::vector<std::pair<int, std::size_t>> contacts;
        };

        ArmAllowances armAllowances(const robot::SemanticDescription &semantics,
                                    const robot::RobotModel &model, const std::vector<ArmObstacle> &obstacles,
                                    const std::vector<std::pair<std::string, std::string>> &allowedCollisions)
        {
            ArmAllowances result{semantics.disabledCollisions, {}};
            for (const auto &[link, other] : allowedCollisions)
            {
                if (model.findLink(other) >= 0)
                    result.disabledPairs.emplace_back(link, other);
                for (std::size_t k = 0; k < obstacles.size(); ++k)
                    if (obstacles[k].name == other)
                        result.contacts.emplace_back(model.linkIndex(link), k);
            }
            return result;
        }
    } // namespace

    std::string resolveRobotFile(const std::string &path)
    {
        if (path.empty())
            throw Error("empty robot file name");
        const fs::path given(path);
        if (given.is_absolute())
        {
            if (!fs::exists(given))
                throw Error("robot file '" + path + "' does not exist");
            return path;
        }
        std::vector<fs::path> places{fs::current_path()};
        if (const char *env = std::getenv("OMPL_PORTFOLIO_ROBOT_PATH"))
        {
            const std::string dirs(env);
            for (std::size_t begin = 0; begin <= dirs.size();)
            {
                const std::size_t end = std::min(dirs.find(':', begin), dirs.size());
                if (end > begin)
                    places.emplace_back(dirs.substr(begin, end - begin));
                begin = end + 1;
            }
        }
        if (*OMPL_PORTFOLIO_ROBOTS_DIR)
            places.emplace_back(OMPL_PORTFOLIO_ROBOTS_DIR);
        std::string tried;
        for (const fs::path &place : places)
        {
            const fs::path candidate = place / given;
            if (fs::exists(candidate))
                return candidate.string();
            tried += (tried.empty() ? "" : ", ") + place.string();
        }
        throw Error("robot file '" + path + "' not found (looked in " + tried + ")");
    }

    std::shared_ptr<const ArmRobot> ArmRobot::load(const std::string &urdf, const std::string &srdf)
    {
        static std::mutex mutex;
        static std::map<std::pair<std::string, std::string>, std::shared_ptr<const ArmRobot>> cache;
        const std::string urdfFile = resolveRobotFile(urdf), srdfFile = resolveRobotFile(srdf);
        const auto key = std::make_pair(fs::weakly_canonical(urdfFile).string() + "|" + urdf,
                                        fs::weakly_canonical(srdfFile).string() + "|" + srdf);
        std::lock_guard<std::mutex> lock(mutex);
        auto found = cache.find(key);
        if (found != cache.end())
            return found->second;
        robot::RobotModel model = robot::RobotModel::fromUrdfFile(urdfFile);
        robot::SemanticDescription semantics = robot::SemanticDescription::fromFile(srdfFile, model);
        auto robot =
            std::make_shared<const ArmRobot>(ArmRobot{urdf, srdf, std::move(model), std::move(semantics)});
        cache.emplace(key, robot);
        return robot;
    }

    ArmFamilyProblem::ArmFamilyProblem(std::string id, std::shared_ptr<const ArmRobot> robot,
                                       std::string group,
                                       std::vector<std::pair<std::string, double>> baseValues,
                                       std::vector<ArmObstacle> obstacles, std::vector<double> start,
                                       std::vector<double> goal,
                                       std::optional<double> longestValidSegmentFraction,
                                       std::string generatorJson,
                                       std::vector<std::pair<std::string, std::string>> allowedCollisions)
        : id_(std::move(id)), robot_(std::move(robot)),
          group_(robot_ ? robot_->semantics.planningGroup(robot_->model, group)
                        : throw Error("arm problem: no robot")),
          baseValues_(std::move(baseValues)), obstacles_(std::move(obstacles)), start_(std::move(start)),
          goal_(std::move(goal)), longestValidSegmentFraction_(longestValidSegmentFraction),
          generatorJson_(std::move(generatorJson)), allowedCollisions_(std::move(allowedCollisions))
    {
        if (id_.empty())
            throw Error("arm problem: empty id");
        const robot::RobotModel &model = robot_->model;
        base_ = model.defaultConfiguration();
        for (const auto &[name, value] : baseValues_)
        {
            const int j = model.findJoint(name);
            if (j < 0)
                throw Error("field 'base_configuration': robot '" + model.name() + "' has no joint '" + name +
                            "'");
            const robot::Joint &joint = model.joints()[j];
            if (!std::isfinite(value) || (joint.type != robot::Joint::Type::Continuous &&
                                          (value < joint.lower - 1e-9 || value > joint.upper + 1e-9)))
                throw Error("field 'base_configuration." + name + "' = " + std::to_string(value) +
                            " is outside the joint's limits");
            base_[j] = value;
        }
        checkInLimits(model, group_, start_, "start");
        checkInLimits(model, group_, goal_, "goal");
        for (std::size_t i = 0; i < allowedCollisions_.size(); ++i)
        {
            const auto &[first, second] = allowedCollisions_[i];
            const std::string where = "field 'allowed_collisions[" + std::to_string(i) + "]': ";
            if (model.findLink(first) < 0)
                throw Error(where + "robot '" + model.name() + "' has no link '" + first + "'");
            bool known = model.findLink(second) >= 0;
            for (const ArmObstacle &obstacle : obstacles_)
                known = known || obstacle.name == second;
            if (!known)
                throw Error(where + "'" + second + "' is neither a link of robot '" + model.name() +
                            "' nor an obstacle");
        }
        if (longestValidSegmentFraction_ &&
            !(*longestValidSegmentFraction_ > 0.0 && *longestValidSegmentFraction_ <= 1.0))
            throw Error("field 'longest_valid_segment_fraction' must be a number in (0, 1]");
    }

    std::vector<double> ArmFamilyProblem::fullConfiguration(const std::vector<double> &groupValues) const
    {
        if (groupValues.size() != group_.size())
            throw Error("arm problem '" + id_ + "': " + std::to_string(groupValues.size()) +
                        " group values, expected " + std::to_string(group_.size()));
        std::vector<double> full = base_;
        group_.scatter(groupValues.data(), full.data());
        return full;
    }

    PlanningContext ArmFamilyProblem::planningContext() const
    {
        return makeContext(obstacles_, nullptr);
    }

    PlanningContext
    ArmFamilyProblem::octreePlanningContext(std::shared_ptr<const OctreeCollisionModel> octree,
                                            bool keepObstacles) const
    {
        if (!octree)
            throw Error("arm problem '" + id_ + "': octree planning context without an octree");
        return makeContext(keepObstacles ? obstacles_ : std::vector<ArmObstacle>{}, std::move(octree));
    }

    PlanningContext ArmFamilyProblem::makeContext(const std::vector<ArmObstacle> &obstacles,
                                                  std::shared_ptr<const OctreeCollisionModel> octree) const
    {
        const robot::RobotModel &model = robot_->model;
        auto space = std::make_shared<robot::GroupStateSpace>(
            model, group_,
            longestValidSegmentFraction_.value_or(
                robot::GroupStateSpace::kDefaultLongestValidSegmentFraction));
        auto si = std::make_shared<ompl::base::SpaceInformation>(space);
        std::vector<robot::CollisionShape> shapes;
        for (const ArmObstacle &obstacle : obstacles)
            shapes.push_back(obstacle.collisionShape());
        const ArmAllowances allowed = armAllowances(robot_->semantics, model, obstacles, allowedCollisions_);
        auto collision = std::make_shared<const robot::RobotCollisionChecker>(
            model, allowed.disabledPairs, shapes, group_.jointIndices(), std::move(octree), allowed.contacts);
        auto checker = std::make_shared<CountingRobotValidityChecker>(si, collision, group_, base_);
        si->setStateValidityChecker(checker);
        si->setup();

        auto pdef = std::make_shared<ompl::base::ProblemDefinition>(si);
        ompl::base::ScopedState<> start(si), goal(si);
        space->setFromGroupValues(start.get(), start_.data());
        space->setFromGroupValues(goal.get(), goal_.data());
        pdef->addStartState(start);
        auto goalState = std::make_shared<ompl::base::GoalState>(si);
        goalState->setState(goal);
        pdef->setGoal(goalState);

        const std::shared_ptr<const ArmRobot> robot = robot_;
        const std::vector<int> moving = group_.jointIndices();
        const robot::PlanningGroup group = group_;
        const std::vector<double> base = base_;
        const std::vector<std::pair<std::string, std::string>> allowedPairs = allowedCollisions_;
        auto describe = [robot, moving, obstacles, group, base, space, collision,
                         allowedPairs](const ompl::base::State *state)
        {
            std::vector<double> values(group.size()), full = base;
            space->copyToGroupValues(state, values.data());
            group.scatter(values.data(), full.data());
            std::string what = describeArmCollision(*robot, moving, obstacles, full, allowedPairs);
            if (what.empty() && collision->octree())
            {
                const std::string link = collision->linkInOctree(full);
                if (!link.empty())
                    what = link + " and octree";
            }
            return what;
        };
        return PlanningContext{si, pdef, [checker] { return checker->checks(); },
                               [checker] { checker->resetChecks(); }, describe};
    }

    std::shared_ptr<OctomapSceneProvider>
    ArmFamilyProblem::octomapSceneProvider(std::shared_ptr<const OctreeWorld> world, bool keepObstacles) const
    {
        if (!world)
            throw Error("arm problem '" + id_ + "': octomap scene provider without an octree world");
        if (keepObstacles && !obstacles_.empty())
        {
            // A world of both, as a MoveIt PlanningScene's collision objects beside its octomap.
            auto both = std::make_shared<OctreeWorld>(*world);
            both->obstacles.clear();
            for (WorkspaceObject &object : scene().objects)
                if (object.kind == ObjectKind::Obstacle)
                    both->obstacles.push_back(std::move(object));
            both->obstacles.insert(both->obstacles.end(), world->obstacles.begin(), world->obstacles.end());
            world = std::move(both);
        }
        return std::make_shared<OctomapSceneProvider>(
            std::move(world),
            std::make_shared<ArmSceneProvider>(robot_->model, group_, base_, std::vector<ArmObstacle>{}));
    }

    SceneProviderPtr ArmFamilyProblem::sceneProvider() const
    {
        return std::make_shared<ArmSceneProvider>(robot_->model, group_, base_, obstacles_);
    }

    Scene ArmFamilyProblem::scene() const
    {
        return armScene(robot_->model, group_, base_, obstacles_, start_, goal_);
    }

    std::string ArmFamilyProblem::toJsonLine() const
    {
        ordered_json j;
        j["format"] = kProblemFormat;
        j["id"] = id_;
        j["family"] = family_;
        j["robot"] = {{"urdf", robot_->urdf}, {"srdf", robot_->srdf}};
        j["group"] = group_.name();
        ordered_json base = ordered_json::object();
        for (const auto &[name, value] : baseValues_)
            base[name] = value;
        j["base_configuration"] = std::move(base);
        ordered_json obstacles = ordered_json::array();
        for (const ArmObstacle &obstacle : obstacles_)
            obstacles.push_back(obstacleToJson(obstacle));
        j["obstacles"] = std::move(obstacles);
        if (!allowedCollisions_.empty())
        {
            ordered_json allowed = ordered_json::array();
            for (const auto &[a, b] : allowedCollisions_)
                allowed.push_back(ordered_json::array({a, b}));
            j["allowed_collisions"] = std::move(allowed);
        }
        j["start"] = start_;
        j["goal"] = goal_;
        if (longestValidSegmentFraction_)
            j["longest_valid_segment_fraction"] = *longestValidSegmentFraction_;
        j["generator"] = ordered_json::parse(generatorJson_);
        return j.dump();
    }

    std::shared_ptr<const ArmFamilyProblem> ArmFamilyProblem::fromJsonLine(const std::string &line)
    {
        const ordered_json j = parseFamilyLine(line, kFamily);
        const std::string id = text(j, "id", "");
        const ordered_json &robotField = field(j, "robot", "");
        const std::string urdf = text(robotField, "urdf", "robot.");
        const std::string srdf = text(robotField, "srdf", "robot.");
        std::shared_ptr<const ArmRobot> robot;
        try
        {
            robot = ArmRobot::load(urdf, srdf);
        }
        catch (const Error &e)
        {
            throw Error(std::string("field 'robot': ") + e.what());
        }
        const std::string group = text(j, "group", "");

        std::vector<std::pair<std::string, double>> baseValues;
        if (j.contains("base_configuration"))
        {
            const ordered_json &base = j["base_configuration"];
            if (!base.is_object())
                throw Error("field 'base_configuration' must be an object of joint name -> value");
            for (auto it = base.begin(); it != base.end(); ++it)
                baseValues.emplace_back(it.key(), number(it.value(), "base_configuration." + it.key()));
        }
        std::vector<ArmObstacle> obstacles;
        const ordered_json &list = field(j, "obstacles", "");
        if (!list.is_array())
            throw Error("field 'obstacles' must be an array");
        if (list.size() > kMaxObstacles)
            throw Error("field 'obstacles' holds " + std::to_string(list.size()) +
                        " obstacles; a problem holds at most " + std::to_string(kMaxObstacles));
        for (std::size_t i = 0; i < list.size(); ++i)
            obstacles.push_back(obstacleFromJson(list[i], "obstacles[" + std::to_string(i) + "]."));

        std::vector<std::pair<std::string, std::string>> allowed;
        if (j.contains("allowed_collisions"))
        {
            const ordered_json &pairs = j["allowed_collisions"];
            if (!pairs.is_array())
                throw Error("field 'allowed_collisions' must be an array of [name, name] pairs");
            for (std::size_t i = 0; i < pairs.size(); ++i)
            {
                const ordered_json &pair = pairs[i];
                if (!pair.is_array() || pair.size() != 2 || !pair[0].is_string() || !pair[1].is_string())
                    throw Error("field 'allowed_collisions[" + std::to_string(i) + "]' must be [name, name]");
                allowed.emplace_back(pair[0].get<std::string>(), pair[1].get<std::string>());
            }
        }
        std::optional<double> fraction;
        if (j.contains("longest_valid_segment_fraction"))
            fraction = number(j["longest_valid_segment_fraction"], "longest_valid_segment_fraction");
        const ordered_json &generator = field(j, "generator", "");
        if (!generator.is_object())
            throw Error("field 'generator' must be an object");
        try
        {
            return std::make_shared<ArmFamilyProblem>(
                id, robot, group, std::move(baseValues), std::move(obstacles), jointVector(j, "start", 0),
                jointVector(j, "goal", 0), fraction, generator.dump(), std::move(allowed));
        }
        catch (const Error &e)
        {
            const std::string what = e.what();
            // PlanningGroup and the SRDF name the group; say which field it came from.
            if (what.find("field '") == std::string::npos)
                throw Error("field 'group': " + what);
            throw;
        }
    }

    std::shared_ptr<const OctreeWorld> senseArmWorld(const ArmFamilyProblem &problem,
                                                     const SensingParameters &sensing, double resolution,
                                                     double selfFilterPadding,
                                                     const SegmentationParameters &segmentation)
    {
        std::vector<DepthScan> scans = senseScene(problem.scene(), sensing);
        robot::removeRobotPoints(scans, problem.robot().model, problem.fullConfiguration(problem.start()),
                                 selfFilterPadding);
        return makeOctreeWorld(octreeFromScans(scans, resolution), segmentation, 3,
                               "sensed arm problem '" + problem.id() + "'");
    }

    std::string
    describeArmCollision(const ArmRobot &robot, const std::vector<int> &movingJoints,
                         const std::vector<ArmObstacle> &obstacles, const std::vector<double> &full,
                         const std::vector<std::pair<std::string, std::string>> &allowedCollisions)
    {
        const robot::RobotModel &model = robot.model;
        const ArmAllowances allowed = armAllowances(robot.semantics, model, obstacles, allowedCollisions);
        std::set<std::pair<int, std::size_t>> skipped(allowed.contacts.begin(), allowed.contacts.end());
        const std::vector<Eigen::Isometry3d> poses = model.forwardKinematics(full);
        auto collide = [](const robot::CollisionShape &a, const Eigen::Isometry3d &poseA,
                          const robot::CollisionShape &b, const Eigen::Isometry3d &poseB)
        {
            const fcl::CollisionObjectd oa(robot::RobotCollisionChecker::makeGeometry(a), poseA);
            const fcl::CollisionObjectd ob(robot::RobotCollisionChecker::makeGeometry(b), poseB);
            fcl::CollisionRequestd request;
            fcl::CollisionResultd result;
            return fcl::collide(&oa, &ob, request, result) > 0;
        };
        for (std::size_t l = 0; l < model.links().size(); ++l)
            for (const robot::CollisionShape &shape : model.links()[l].shapes)
                for (std::size_t k = 0; k < obstacles.size(); ++k)
                {
                    const ArmObstacle &obstacle = obstacles[k];
                    if (skipped.count({static_cast<int>(l), k}))
                        continue;
                    const robot::CollisionShape other = obstacle.collisionShape();
                    if (collide(shape, poses[l] * shape.origin, other, other.origin))
                        return model.links()[l].name + " and " + obstacle.name;
                }
        std::vector<robot::CollisionShape> none;
        const robot::RobotCollisionChecker checker(model, allowed.disabledPairs, none, movingJoints);
        for (const auto &[first, second] : checker.selfCheckedLinkPairs())
            for (const robot::CollisionShape &a : model.links()[first].shapes)
                for (const robot::CollisionShape &b : model.links()[second].shapes)
                    if (collide(a, poses[first] * a.origin, b, poses[second] * b.origin))
                        return model.links()[first].name + " and " + model.links()[second].name;
        return "";
    }
} // namespace ompl_portfolio
