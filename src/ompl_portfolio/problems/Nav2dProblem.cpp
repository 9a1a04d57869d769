// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_portfolio/problems/Nav2dProblem.h"

#include "ompl_portfolio/core/Error.h"

#include "../core/JsonNesting.h"
#include "JsonFields.h"

#include <nlohmann/json.hpp>

#include <cmath>

namespace ompl_portfolio
{
    using nlohmann::ordered_json;

    namespace
    {
        /// Beyond this a problem is not a planning benchmark but a memory exhaustion attempt: the
        /// workspace graph, the occupancy grid and collision checking all grow with it.
        using json_fields::kMaxObstacles;
    } // namespace

    OrientedBox2D PlanarBox::toOrientedBox() const
    {
        return OrientedBox2D({pose.x, pose.y}, pose.theta, {0.5 * width, 0.5 * height});
    }

    PlanarBox Nav2dProblem::robotAt(const PlanarPose &pose) const
    {
        return PlanarBox{pose, robotWidth, robotHeight};
    }

    bool Nav2dProblem::collisionFree(const PlanarPose &pose) const
    {
        const OrientedBox2D block = robotAt(pose).toOrientedBox();
        for (const PlanarBox &obstacle : obstacles)
            if (block.intersects(obstacle.toOrientedBox()))
                return false;
        return true;
    }

    namespace
    {
        WorkspaceObject planarObject(std::string name, ObjectKind kind, const PlanarBox &box)
        {
            WorkspaceObject object;
            object.name = std::move(name);
            object.kind = kind;
            object.pose = Pose::planar(box.pose.x, box.pose.y, box.pose.theta);
            object.extents = Eigen::Vector3d(box.width, box.height, 0.0);
            object.shape = ShapeKind::Box;
            return object;
        }

        ordered_json poseToJson(const PlanarPose &p)
        {
            return ordered_json::array({p.x, p.y, p.theta});
        }

        // Field access that names the field in its error.
        const ordered_json &field(const ordered_json &object, const char *key, const std::string &path)
        {
            if (!object.is_object() || !object.contains(key))
                throw Error("missing field '" + path + key + "'");
            return object.at(key);
        }

        double number(const ordered_json &value, const std::string &path)
        {
            if (!value.is_number())
                throw Error("field '" + path + "' must be a number, found " + std::string(value.type_name()));
            const double v = value.get<double>();
            if (!std::isfinite(v))
                throw Error("field '" + path + "' is not finite");
            return v;
        }

        std::vector<double> numbers(const ordered_json &value, std::size_t count, const std::string &path)
        {
            if (!value.is_array() || value.size() != count)
                throw Error("field '" + path + "' must be an array of " + std::to_string(count) + " numbers");
            std::vector<double> result;
            for (std::size_t i = 0; i < count; ++i)
                result.push_back(number(value[i], path + "[" + std::to_string(i) + "]"));
            return result;
        }

        PlanarPose poseFromJson(const ordered_json &value, const std::string &path)
        {
            const auto v = numbers(value, 3, path);
            return PlanarPose{v[0], v[1], v[2]};
        }

        double positive(double v, const std::string &path)
        {
            if (!(v > 0.0))
                throw Error("field '" + path + "' must be positive");
            return v;
        }
    } // namespace

    Scene Nav2dProblem::scene() const
    {
        Scene scene;
        scene.dimension = 2;
        scene.bounds =
            Eigen::AlignedBox3d(Eigen::Vector3d(xMin, yMin, 0.0), Eigen::Vector3d(xMax, yMax, 0.0));
        scene.objects.push_back(planarObject("start", ObjectKind::StartPose, robotAt(start)));
        for (std::size_t i = 0; i < obstacles.size(); ++i)
            scene.objects.push_back(
                planarObject("obstacle" + std::to_string(i), ObjectKind::Obstacle, obstacles[i]));
        scene.objects.push_back(planarObject("goal", ObjectKind::GoalPose, robotAt(goal)));
        return scene;
    }

    std::string toJsonLine(const Nav2dProblem &problem)
    {
        ordered_json j;
        j["format"] = kProblemFormat;
        j["id"] = problem.id;
        j["family"] = problem.family;
        j["bounds"] = {{"min", {problem.xMin, problem.yMin}}, {"max", {problem.xMax, problem.yMax}}};
        j["robot"] = {{"shape", "box"}, {"size", {problem.robotWidth, problem.robotHeight}}};
        j["start"] = poseToJson(problem.start);
        j["goal"] = poseToJson(problem.goal);
        ordered_json obstacles = ordered_json::array();
        for (const PlanarBox &box : problem.obstacles)
            obstacles.push_back({{"pose", poseToJson(box.pose)}, {"size", {box.width, box.height}}});
        j["obstacles"] = std::move(obstacles);
        j["generator"] = ordered_json::parse(problem.generatorJson);
        return j.dump();
    }

    Nav2dProblem problemFromJsonLine(const std::string &line)
    {
        requireJsonNesting(line);
        ordered_json j;
        try
        {
            j = ordered_json::parse(line);
        }
        catch (const nlohmann::json::exception &e) // parse errors, and numbers beyond a double's range
        {
            throw Error(std::string("not valid JSON (") + e.what() + ")");
        }
        if (!j.is_object())
            throw Error("a problem line must be a JSON object");
        const ordered_json &format = field(j, "format", "");
        if (!format.is_string() || format.get<std::string>() != kProblemFormat)
            throw Error("field 'format' must be \"" + std::string(kProblemFormat) + "\", found " +
                        format.dump());

        Nav2dProblem p;
        const ordered_json &id = field(j, "id", "");
        if (!id.is_string() || id.get<std::string>().empty())
            throw Error("field 'id' must be a non-empty string");
        p.id = id.get<std::string>();
        // Ids go into line-oriented logs (OMPL's benchmark log, progress lines): no control characters.
        for (std::size_t i = 0; i < p.id.size(); ++i)
            if (static_cast<unsigned char>(p.id[i]) < 0x20 || p.id[i] == '\x7f')
                throw Error("field 'id' holds a control character at position " + std::to_string(i));
        const ordered_json &family = field(j, "family", "");
        if (!family.is_string())
            throw Error("field 'family' must be a string");
        p.family = family.get<std::string>();

        const ordered_json &bounds = field(j, "bounds", "");
        const auto lo = numbers(field(bounds, "min", "bounds."), 2, "bounds.min");
        const auto hi = numbers(field(bounds, "max", "bounds."), 2, "bounds.max");
        if (!(lo[0] < hi[0] && lo[1] < hi[1]))
            throw Error("field 'bounds' must have min < max on each axis");
        p.xMin = lo[0];
        p.yMin = lo[1];
        p.xMax = hi[0];
        p.yMax = hi[1];

        const ordered_json &robot = field(j, "robot", "");
        const ordered_json &shape = field(robot, "shape", "robot.");
        if (!shape.is_string() || shape.get<std::string>() != "box")
            throw Error("field 'robot.shape' must be \"box\"");
        const auto size = numbers(field(robot, "size", "robot."), 2, "robot.size");
        p.robotWidth = positive(size[0], "robot.size[0]");
        p.robotHeight = positive(size[1], "robot.size[1]");

        p.start = poseFromJson(field(j, "start", ""), "start");
        p.goal = poseFromJson(field(j, "goal", ""), "goal");

        const ordered_json &obstacles = field(j, "obstacles", "");
        if (!obstacles.is_array())
            throw Error("field 'obstacles' must be an array");
        if (obstacles.size() > kMaxObstacles)
            throw Error("field 'obstacles' holds " + std::to_string(obstacles.size()) +
                        " obstacles; a problem holds at most " + std::to_string(kMaxObstacles));
        for (std::size_t i = 0; i < obstacles.size(); ++i)
        {
            const std::string path = "obstacles[" + std::to_string(i) + "]";
            PlanarBox box;
            box.pose = poseFromJson(field(obstacles[i], "pose", path + "."), path + ".pose");
            const auto s = numbers(field(obstacles[i], "size", path + "."), 2, path + ".size");
            box.width = positive(s[0], path + ".size[0]");
            box.height = positive(s[1], path + ".size[1]");
            p.obstacles.push_back(box);
        }
        const ordered_json &generator = field(j, "generator", "");
        if (!generator.is_object())
            throw Error("field 'generator' must be an object");
        p.generatorJson = generator.dump();
        return p;
    }
} // namespace ompl_portfolio
