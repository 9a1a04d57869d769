// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_portfolio/eval/ObstacleAblation.h"

#include "ompl_portfolio/core/Error.h"
#include "ompl_portfolio/core/Svg.h"
#include "ompl_portfolio/scene/SceneSvg.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>

namespace ompl_portfolio
{
    namespace
    {
        std::vector<double> checkedScores(const RuntimePredictor &predictor, const Scene &scene,
                                          const std::string &which)
        {
            std::vector<double> scores = predictor.predict(scene);
            if (scores.size() != predictor.planners().size())
                throw Error("obstacle ablation: the predictor returned " + std::to_string(scores.size()) +
                            " scores for " + std::to_string(predictor.planners().size()) + " planners (" +
                            which + ")");
            for (std::size_t p = 0; p < scores.size(); ++p)
                if (!std::isfinite(scores[p]))
                    throw Error("obstacle ablation: non-finite score for planner '" +
                                predictor.planners()[p] + "' (" + which + ")");
            return scores;
        }

        /// Planner columns: the chosen planner, then the others in the whole scene's ranking.
        std::vector<std::size_t> columnOrder(const ObstacleAblation &a)
        {
            std::vector<std::size_t> order = rankingOf(a.baseline);
            std::stable_partition(order.begin(), order.end(), [&](std::size_t p) { return p == a.chosen; });
            return order;
        }

        std::string format(const char *pattern, double value)
        {
            char buffer[64];
            std::snprintf(buffer, sizeof buffer, pattern, value);
            return buffer;
        }

        /// `text` right-aligned in `width` characters.
        std::string column(const std::string &text, int width)
        {
            char buffer[128];
            std::snprintf(buffer, sizeof buffer, "%*s", width, text.c_str());
            return buffer;
        }

        const char *valueKey(const ObstacleAblation &a)
        {
            return a.predictsTime ? "predicted_s" : "probability";
        }

        std::string valueText(const ObstacleAblation &a, double score)
        {
            return a.predictsTime ? format("%.4g s", predictedValue(score, true))
                                  : format("P=%.3f", predictedValue(score, false));
        }

        /// The log ratio at which the colour scale saturates: the largest effect on the chosen
        /// planner, but at least ln 1.1, so effects of a few percent stay pale.
        double colourScaleLimit(const ObstacleAblation &a)
        {
            double limit = std::log(1.1);
            for (const ObstacleEffect &e : a.effects)
                limit = std::max(limit, std::fabs(e.scoreChange[a.chosen]));
            return limit;
        }
    } // namespace

    Scene withoutObstacle(const Scene &scene, std::size_t obstacle)
    {
        Scene reduced = scene;
        reduced.objects.clear();
        std::size_t seen = 0;
        bool removed = false;
        for (const WorkspaceObject &object : scene.objects)
        {
            if (object.kind == ObjectKind::Obstacle && seen++ == obstacle)
            {
                removed = true;
                continue;
            }
            reduced.objects.push_back(object);
        }
        if (!removed)
            throw Error("obstacle ablation: no obstacle " + std::to_string(obstacle) + " (the scene has " +
                        std::to_string(seen) + ")");
        return reduced;
    }

    ObstacleAblation ablateObstacles(const RuntimePredictor &predictor, const Scene &scene)
    {
        const std::size_t obstacles = scene.count(ObjectKind::Obstacle);
        if (obstacles == 0)
            throw Error("obstacle ablation: the scene has no obstacles to remove");
        // One prediction per obstacle on a scene of that size: quadratic, so bounded.
        constexpr std::size_t kMaxAblatedObstacles = 2000;
        if (obstacles > kMaxAblatedObstacles)
            throw Error("obstacle ablation: the scene has " + std::to_string(obstacles) +
                        " obstacles; explaining removes each in turn and is limited to " +
                        std::to_string(kMaxAblatedObstacles));
        ObstacleAblation a;
        a.planners = predictor.planners();
        a.predictsTime = predictor.predictsTime();
        a.baseline = checkedScores(predictor, scene, "whole scene");
        a.chosen = rankingOf(a.baseline).front();
        std::vector<const WorkspaceObject *> removedObjects;
        for (const WorkspaceObject &object : scene.objects)
            if (object.kind == ObjectKind::Obstacle)
                removedObjects.push_back(&object);
        for (std::size_t i = 0; i < obstacles; ++i)
        {
            ObstacleEffect e;
            e.obstacle = i;
            e.object = *removedObjects[i];
            e.scores =
                checkedScores(predictor, withoutObstacle(scene, i), "without obstacle " + std::to_string(i));
            for (std::size_t p = 0; p < e.scores.size(); ++p)
                e.scoreChange.push_back(e.scores[p] - a.baseline[p]);
            e.choice = rankingOf(e.scores).front();
            a.effects.push_back(std::move(e));
        }
        std::stable_sort(a.effects.begin(), a.effects.end(),
                         [&](const ObstacleEffect &x, const ObstacleEffect &y)
                         { return std::fabs(x.scoreChange[a.chosen]) > std::fabs(y.scoreChange[a.chosen]); });
        return a;
    }

    std::string obstacleAblationTable(const ObstacleAblation &a, const AblationSubject &subject)
    {
        const std::vector<std::size_t> columns = columnOrder(a);
        std::string t = "problem " + subject.problem + ", model " + subject.model + " (" +
                        (a.predictsTime ? "predicted time" : "classifier: probability of being fastest") +
                        ")\nwhole scene:";
        for (std::size_t p : columns)
            t += " " + a.planners[p] + " " + valueText(a, a.baseline[p]) +
                 (p == a.chosen ? " (chosen)," : ",");
        t.back() = '\n';
        t += "each obstacle removed in turn, largest effect on " + a.planners[a.chosen] + " first; " +
             (a.predictsTime ? "ratio = predicted time without / with the obstacle"
                             : "ratio = P(fastest) with / without the obstacle (> 1: less likely fastest)") +
             ", log = ln ratio\n\n";
        t += column("obstacle", 8) + column("x", 8) + column("y", 8) + column("width", 8) +
             column("height", 8);
        for (std::size_t p : columns)
        {
            char buffer[64];
            std::snprintf(buffer, sizeof buffer, " | %-17.17s", a.planners[p].c_str());
            t += buffer;
        }
        t += " | pick without\n" + std::string(40, ' ');
        for (std::size_t i = 0; i < columns.size(); ++i)
            t += " | " + column("ratio", 8) + column("log", 9);
        t += " |\n";
        for (const ObstacleEffect &e : a.effects)
        {
            t += format("%8.0f", static_cast<double>(e.obstacle)) +
                 format("%8.3f", e.object.pose.position.x()) + format("%8.3f", e.object.pose.position.y()) +
                 format("%8.3f", e.object.extents.x()) + format("%8.3f", e.object.extents.y());
            for (std::size_t p : columns)
                t += " | " + format("%8.3f", std::exp(e.scoreChange[p])) + format("%+9.3f", e.scoreChange[p]);
            t += " | " + a.planners[e.choice] + (e.choice == a.chosen ? "" : " (changed)") + "\n";
        }
        return t;
    }

    std::string obstacleAblationJson(const ObstacleAblation &a, const AblationSubject &subject)
    {
        nlohmann::ordered_json j;
        j["format"] = "ompl_portfolio.explain/1";
        j["problem"] = subject.problem;
        j["model"] = subject.model;
        if (!subject.picture.empty())
            j["svg"] = subject.picture;
        j["predicts"] = a.predictsTime ? "time" : "probability of being fastest";
        j["planners"] = a.planners;
        nlohmann::ordered_json whole = nlohmann::ordered_json::object();
        for (std::size_t p = 0; p < a.planners.size(); ++p)
            whole[a.planners[p]] = predictedValue(a.baseline[p], a.predictsTime);
        j[valueKey(a)] = whole;
        j["chosen"] = a.planners[a.chosen];
        j["sorted_by"] = "abs(log_change) of " + a.planners[a.chosen] + ", largest first";
        j["obstacles"] = nlohmann::ordered_json::array();
        for (const ObstacleEffect &e : a.effects)
        {
            nlohmann::ordered_json o;
            o["obstacle"] = e.obstacle;
            o["name"] = e.object.name;
            o["pose"] = {e.object.pose.position.x(), e.object.pose.position.y(), e.object.pose.yaw()};
            o["size"] = {e.object.extents.x(), e.object.extents.y()};
            o["pick_without"] = a.planners[e.choice];
            nlohmann::ordered_json planners = nlohmann::ordered_json::object();
            for (std::size_t p = 0; p < a.planners.size(); ++p)
                planners[a.planners[p]] = {{valueKey(a), predictedValue(e.scores[p], a.predictsTime)},
                                           {"ratio", std::exp(e.scoreChange[p])},
                                           {"log_change", e.scoreChange[p]}};
            o["planners"] = planners;
            j["obstacles"].push_back(o);
        }
        return j.dump(2);
    }

    std::string obstacleAblationSvg(const Scene &scene, const ObstacleAblation &a,
                                    const AblationSubject &subject)
    {
        const double width = 560.0, sceneTop = 64.0, sceneSize = 500.0;
        SvgWriter svg(width, sceneTop + sceneSize + 80.0);
        const std::string &chosen = a.planners[a.chosen];
        svg.text(width / 2, 22.0, "Obstacle ablation: " + subject.problem,
                 SvgTextStyle{15.0, TextAnchor::Middle, "#000000", true});
        svg.text(width / 2, 42.0,
                 subject.model + ": picks " + chosen + " (" + valueText(a, a.baseline[a.chosen]) + ")",
                 SvgTextStyle{12.0, TextAnchor::Middle});
        svg.text(width / 2, 58.0, "each obstacle filled by the effect of removing it on " + chosen,
                 SvgTextStyle{11.0, TextAnchor::Middle, "#444444"});

        const double limit = colourScaleLimit(a);
        SceneDrawing drawing;
        drawing.fills.assign(scene.objects.size(), "");
        drawing.labels.assign(scene.objects.size(), "");
        std::vector<std::size_t> objectOfObstacle;
        for (std::size_t i = 0; i < scene.objects.size(); ++i)
        {
            if (scene.objects[i].kind == ObjectKind::Obstacle)
                objectOfObstacle.push_back(i);
            else if (scene.objects[i].kind == ObjectKind::StartPose)
                drawing.labels[i] = "start";
            else if (scene.objects[i].kind == ObjectKind::GoalPose)
                drawing.labels[i] = "goal";
        }
        for (const ObstacleEffect &e : a.effects)
        {
            if (e.obstacle >= objectOfObstacle.size())
                throw Error("obstacle ablation picture: the scene has fewer obstacles than the ablation");
            const std::size_t i = objectOfObstacle[e.obstacle];
            drawing.fills[i] = divergingColour(e.scoreChange[a.chosen] / limit);
            drawing.labels[i] = std::to_string(e.obstacle);
        }
        drawSceneFromAbove(svg, scene, 20.0, sceneTop, width - 40.0, sceneSize, drawing);

        std::vector<ColourBarTick> ticks;
        for (double t : {-1.0, -0.5, 0.0, 0.5, 1.0})
            ticks.push_back({t, format("%.3gx", std::exp(t * limit))});
        const std::string title =
            a.predictsTime ? "predicted time of " + chosen + " without the obstacle / with it (blue: faster)"
                           : "P(" + chosen + " fastest) with the obstacle / without it (blue: more likely)";
        drawColourBar(svg, 80.0, sceneTop + sceneSize + 30.0, width - 160.0, 14.0, ticks, title);
        return svg.document();
    }
} // namespace ompl_portfolio
