// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_portfolio/scene/SceneSvg.h"

#include "ompl_portfolio/core/Error.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace ompl_portfolio
{
    std::vector<SvgPoint> planarCorners(const WorkspaceObject &object)
    {
        const double c = std::cos(object.pose.yaw()), s = std::sin(object.pose.yaw());
        const double hx = 0.5 * object.extents.x(), hy = 0.5 * object.extents.y();
        const double px = object.pose.position.x(), py = object.pose.position.y();
        std::vector<SvgPoint> corners;
        for (const auto &[u, v] : {std::pair{-hx, -hy}, {hx, -hy}, {hx, hy}, {-hx, hy}})
            corners.push_back({px + c * u - s * v, py + s * u + c * v});
        return corners;
    }

    std::vector<SvgPoint> projectedOutline(const WorkspaceObject &object, int axisA, int axisB)
    {
        std::vector<SvgPoint> points;
        for (int corner = 0; corner < 8; ++corner)
        {
            const Eigen::Vector3d local(corner & 1 ? 0.5 : -0.5, corner & 2 ? 0.5 : -0.5,
                                        corner & 4 ? 0.5 : -0.5);
            const Eigen::Vector3d p =
                object.pose.position + object.pose.orientation * local.cwiseProduct(object.extents);
            points.push_back({p[axisA], p[axisB]});
        }
        std::sort(points.begin(), points.end(),
                  [](const SvgPoint &a, const SvgPoint &b)
                  { return a.x < b.x || (a.x == b.x && a.y < b.y); });
        // Andrew's monotone chain.
        auto cross = [](const SvgPoint &o, const SvgPoint &a, const SvgPoint &b)
        { return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x); };
        std::vector<SvgPoint> hull;
        for (int pass = 0; pass < 2; ++pass)
        {
            const std::size_t base = hull.size();
            for (const SvgPoint &p : points)
            {
                while (hull.size() >= base + 2 && cross(hull[hull.size() - 2], hull.back(), p) <= 0.0)
                    hull.pop_back();
                hull.push_back(p);
            }
            hull.pop_back();
            std::reverse(points.begin(), points.end());
        }
        return hull;
    }

    namespace
    {
        /// The outline of an object seen from above: its rotated rectangle in a planar scene, the
        /// convex hull of its box's projected corners (counter-clockwise) in a 3D one.
        std::vector<SvgPoint> outlineFromAbove(const WorkspaceObject &object, int dimension)
        {
            return dimension == 2 ? planarCorners(object) : projectedOutline(object, 0, 1);
        }

        /// Height of an object's top face (its box's highest corner): what a view from above sees first.
        double topOf(const WorkspaceObject &object)
        {
            const Eigen::Matrix3d r = object.pose.orientation.toRotationMatrix();
            return object.pose.position.z() + 0.5 * (r.cwiseAbs() * object.extents).z();
        }
    } // namespace

    void drawSceneFromAbove(SvgWriter &svg, const Scene &scene, double left, double top, double width,
                            double height, const SceneDrawing &drawing)
    {
        const std::size_t n = scene.objects.size();
        if (!drawing.fills.empty() && drawing.fills.size() != n)
            throw Error("scene drawing: " + std::to_string(drawing.fills.size()) + " fills for " +
                        std::to_string(n) + " objects");
        if (!drawing.labels.empty() && drawing.labels.size() != n)
            throw Error("scene drawing: " + std::to_string(drawing.labels.size()) + " labels for " +
                        std::to_string(n) + " objects");

        double xMin = scene.bounds.min().x(), xMax = scene.bounds.max().x();
        double yMin = scene.bounds.min().y(), yMax = scene.bounds.max().y();
        std::vector<std::vector<SvgPoint>> corners;
        for (const WorkspaceObject &object : scene.objects)
        {
            corners.push_back(outlineFromAbove(object, scene.dimension));
            for (const SvgPoint &p : corners.back())
            {
                xMin = std::min(xMin, p.x);
                xMax = std::max(xMax, p.x);
                yMin = std::min(yMin, p.y);
                yMax = std::max(yMax, p.y);
            }
        }
        const double margin = 0.02 * std::max(xMax - xMin, yMax - yMin);
        xMin -= margin;
        xMax += margin;
        yMin -= margin;
        yMax += margin;
        if (!(xMax > xMin && yMax > yMin))
            throw Error("scene drawing: the scene covers no area");
        const double scale = std::min(width / (xMax - xMin), height / (yMax - yMin));
        const double offsetX = left + 0.5 * (width - scale * (xMax - xMin));
        const double offsetY = top + 0.5 * (height - scale * (yMax - yMin));
        const auto toSvg = [&](const SvgPoint &p) -> SvgPoint {
            return {offsetX + scale * (p.x - xMin), offsetY + scale * (yMax - p.y)};
        };

        svg.rect(offsetX, offsetY, scale * (xMax - xMin), scale * (yMax - yMin),
                 SvgStyle{"#fbfbfb", "#cccccc", 0.8, 1.0, ""});
        const SvgPoint low = toSvg({scene.bounds.min().x(), scene.bounds.max().y()});
        const SvgPoint high = toSvg({scene.bounds.max().x(), scene.bounds.min().y()});
        svg.rect(low.x, low.y, high.x - low.x, high.y - low.y, SvgStyle{"none", "#999999", 0.8, 1.0, "4 3"});

        // Lower objects first, so a higher one is drawn over what it covers (planar: in order).
        std::vector<std::size_t> order(n);
        std::iota(order.begin(), order.end(), std::size_t{0});
        if (scene.dimension == 3)
            std::stable_sort(order.begin(), order.end(),
                             [&](std::size_t a, std::size_t b)
                             { return topOf(scene.objects[a]) < topOf(scene.objects[b]); });
        for (std::size_t i : order)
        {
            const WorkspaceObject &object = scene.objects[i];
            const bool body = object.kind == ObjectKind::StartPose || object.kind == ObjectKind::GoalPose;
            std::string fill = object.kind == ObjectKind::StartPose || object.kind == ObjectKind::ActiveLink
                                   ? "#59a14f"
                               : object.kind == ObjectKind::GoalPose     ? "#8e5ea2"
                               : object.kind == ObjectKind::InactiveLink ? "#4e79a7"
                                                                         : "#a0a0a0";
            if (!drawing.fills.empty() && !drawing.fills[i].empty())
                fill = drawing.fills[i];
            std::vector<SvgPoint> points;
            SvgPoint centre{0.0, 0.0};
            for (const SvgPoint &p : corners[i])
            {
                points.push_back(toSvg(p));
                centre.x += points.back().x / static_cast<double>(corners[i].size());
                centre.y += points.back().y / static_cast<double>(corners[i].size());
            }
            svg.polygon(points, SvgStyle{fill, body ? "#222222" : "#444444", 0.8, body ? 0.85 : 1.0, ""});

            std::string label = object.kind == ObjectKind::StartPose  ? "start"
                                : object.kind == ObjectKind::GoalPose ? "goal"
                                                                      : "";
            if (!drawing.labels.empty())
                label = drawing.labels[i];
            if (label.empty())
                continue;
            if (body)
            {
                // The body is small: its label goes beside it, inside the view.
                double topY = points.front().y, bottomY = points.front().y;
                for (const SvgPoint &p : points)
                {
                    topY = std::min(topY, p.y);
                    bottomY = std::max(bottomY, p.y);
                }
                const bool above = centre.y > offsetY + 0.5 * scale * (yMax - yMin); // towards the middle
                svg.text(centre.x, above ? topY - 4.0 : bottomY + 12.0, label,
                         SvgTextStyle{10.0, TextAnchor::Middle, "#222222", false, 0.0, true});
            }
            else
                svg.text(centre.x, centre.y + 4.0, label,
                         SvgTextStyle{11.0, TextAnchor::Middle, "#000000", true, 0.0, true});
        }
    }
} // namespace ompl_portfolio
