// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_portfolio/problems/ArmMoveIt.h"

#include "ompl_portfolio/core/Error.h"
#include "ompl_portfolio/robot/MoveItYaml.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <optional>

namespace ompl_portfolio
{
    namespace
    {
        std::string number(double value)
        {
            char buffer[32];
            std::snprintf(buffer, sizeof buffer, "%.9g", value);
            return buffer;
        }

        /// Joints of `named` the model has, by model index; the others (and fixed joints) are
        /// named in `warnings`.
        std::map<int, double> byJoint(const robot::RobotModel &model,
                                      const std::vector<std::pair<std::string, double>> &named,
                                      const std::string &where, std::vector<std::string> &warnings)
        {
            std::map<int, double> result;
            for (const auto &[name, value] : named)
            {
                const int j = model.findJoint(name);
                if (j < 0)
                    warnings.push_back(where + ": robot '" + model.name() + "' has no joint '" + name +
                                       "', ignored");
                else if (model.joints()[j].type == robot::Joint::Type::Fixed)
                    warnings.push_back(where + ": joint '" + name + "' is fixed, ignored");
                else
                    result[j] = value;
            }
            return result;
        }

        void checkLimits(const robot::Joint &joint, double value, const std::string &where)
        {
            if (!std::isfinite(value))
                throw Error(where + ": joint '" + joint.name + "' is not a finite number");
            if (joint.type != robot::Joint::Type::Continuous &&
                (value < joint.lower - 1e-9 || value > joint.upper + 1e-9))
                throw Error(where + ": joint '" + joint.name + "' = " + number(value) +
                            " is outside its limits [" + number(joint.lower) + ", " + number(joint.upper) +
                            "]");
        }

        ArmObstacle obstacleOf(const robot::CollisionShape &shape, std::string name)
        {
            ArmObstacle obstacle;
            obstacle.name = std::move(name);
            obstacle.kind = shape.kind;
            obstacle.size = shape.size;
            obstacle.pose.position = shape.origin.translation();
            obstacle.pose.orientation = Eigen::Quaterniond(shape.origin.rotation()).normalized();
            return obstacle;
        }
    } // namespace

    std::shared_ptr<const ArmFamilyProblem>
    armProblemFromMoveIt(const std::string &id, const std::string &urdf, const std::string &srdf,
                         const std::string &sceneYaml, const std::string &requestYaml,
                         std::vector<std::string> *warnings)
    {
        std::vector<std::string> notes;
        const robot::MoveItPlanningScene scene =
            sceneYaml.empty() ? robot::MoveItPlanningScene() : robot::readPlanningSceneYaml(sceneYaml);
        const robot::MotionPlanRequest request = robot::readMotionPlanRequestYaml(requestYaml);
        notes.insert(notes.end(), scene.warnings.begin(), scene.warnings.end());
        notes.insert(notes.end(), request.warnings.begin(), request.warnings.end());
        const std::shared_ptr<const ArmRobot> robot = ArmRobot::load(urdf, srdf);
        const robot::RobotModel &model = robot->model;

        // The group.
        if (request.groupName.empty())
            throw Error(requestYaml + ": group_name: missing (the planning group of " + srdf + ")");
        const robot::SemanticDescription::Group *group = nullptr;
        std::string known;
        for (const auto &g : robot->semantics.groups)
        {
            if (g.name == request.groupName)
                group = &g;
            known += (known.empty() ? "" : ", ") + g.name;
        }
        if (group == nullptr)
            throw Error(requestYaml + ": group_name: '" + request.groupName + "' is not a group of " + srdf +
                        " (groups: " + (known.empty() ? "none" : known) + ")");

        // Start: the request's start state over the scene's robot state.
        const std::map<int, double> sceneJoints =
            byJoint(model, scene.jointPositions, sceneYaml + ": robot_state.joint_state", notes);
        const std::map<int, double> startJoints =
            byJoint(model, request.startJoints, requestYaml + ": start_state.joint_state", notes);
        const std::map<int, double> goalJoints = byJoint(
            model, request.goalJoints, requestYaml + ": goal_constraints[0].joint_constraints", notes);
        std::vector<double> start, goal;
        std::vector<std::string> noStart, noGoal;
        for (const std::string &name : group->joints)
        {
            const int j = model.findJoint(name);
            const robot::Joint &joint = model.joints()[j];
            if (auto s = startJoints.find(j); s != startJoints.end())
            {
                checkLimits(joint, s->second, requestYaml + ": start_state.joint_state");
                start.push_back(s->second);
            }
            else if (auto r = sceneJoints.find(j); r != sceneJoints.end())
            {
                checkLimits(joint, r->second, sceneYaml + ": robot_state.joint_state");
                start.push_back(r->second);
            }
            else
                noStart.push_back(name);
            if (auto g = goalJoints.find(j); g != goalJoints.end())
            {
                checkLimits(joint, g->second, requestYaml + ": goal_constraints[0].joint_constraints");
                goal.push_back(g->second);
            }
            else
                noGoal.push_back(name);
        }
        auto list = [](const std::vector<std::string> &names)
        {
            std::string result;
            for (const auto &n : names)
                result += (result.empty() ? "'" : ", '") + n + "'";
            return result;
        };
        if (!noStart.empty())
            throw Error(requestYaml + ": start_state.joint_state: no position for group '" + group->name +
                        "' joint" + (noStart.size() > 1 ? "s " : " ") + list(noStart) +
                        (sceneYaml.empty() ? std::string(" (and no planning scene)")
                                           : " (nor in " + sceneYaml + ": robot_state.joint_state)"));
        if (!noGoal.empty())
            throw Error(requestYaml + ": goal_constraints[0].joint_constraints: no position for group '" +
                        group->name + "' joint" + (noGoal.size() > 1 ? "s " : " ") + list(noGoal));

        // Base values: named joints outside the group, the request overriding the scene.
        std::map<int, double> others = sceneJoints;
        for (const auto &[j, value] : startJoints)
            others[j] = value;
        std::vector<std::pair<std::string, double>> baseValues;
        for (const auto &[j, value] : others)
        {
            const std::string &name = model.joints()[j].name;
            bool inGroup = false;
            for (const std::string &g : group->joints)
                inGroup = inGroup || g == name;
            if (inGroup)
                continue;
            checkLimits(model.joints()[j], value,
                        (startJoints.count(j) ? requestYaml + ": start_state.joint_state"
                                              : sceneYaml + ": robot_state.joint_state"));
            baseValues.emplace_back(name, value);
        }

        // Obstacles.
        std::vector<ArmObstacle> obstacles;
        for (const robot::MoveItCollisionObject &object : scene.objects)
        {
            for (std::size_t i = 0; i < object.shapes.size(); ++i)
            {
                const robot::CollisionShape &shape = object.shapes[i];
                if (shape.kind == robot::CollisionShape::Kind::Mesh)
                    throw Error(sceneYaml + ": world.collision_objects: object '" + object.id +
                                "' has a mesh; arm problems hold primitive obstacles only (box, cylinder, "
                                "sphere)");
                obstacles.push_back(obstacleOf(
                    shape, object.shapes.size() == 1 ? object.id : object.id + "/" + std::to_string(i)));
            }
        }

        if (!scene.allowedCollisions.empty())
        {
            std::string pairs;
            for (const auto &[a, b] : scene.allowedCollisions)
                pairs += (pairs.empty() ? "" : ", ") + a + " - " + b;
            notes.push_back(sceneYaml +
                            ": allowed_collision_matrix: " + std::to_string(scene.allowedCollisions.size()) +
                            " allowed pair(s) ignored (arm problems use the SRDF's disabled pairs and check "
                            "every obstacle): " +
                            pairs);
        }

        nlohmann::ordered_json generator;
        if (!sceneYaml.empty())
            generator["moveit_scene"] = std::filesystem::path(sceneYaml).filename().string();
        generator["moveit_request"] = std::filesystem::path(requestYaml).filename().string();
        std::shared_ptr<const ArmFamilyProblem> problem;
        try
        {
            problem = std::make_shared<const ArmFamilyProblem>(
                id, robot, group->name, std::move(baseValues), std::move(obstacles), std::move(start),
                std::move(goal), std::nullopt, generator.dump());
        }
        catch (const Error &e)
        {
            throw Error(requestYaml + ": " + e.what());
        }
        if (warnings != nullptr)
            warnings->insert(warnings->end(), notes.begin(), notes.end());
        return problem;
    }
} // namespace ompl_portfolio
