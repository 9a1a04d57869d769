// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_portfolio/problems/ArmPicture.h"

#include "ompl_portfolio/core/Svg.h"
#include "ompl_portfolio/robot/RobotCollisionChecker.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

namespace ompl_portfolio
{
    namespace
    {
        /// A shape to draw: primitive and its pose in the root frame.
        struct Drawn
        {
            robot::CollisionShape shape; ///< origin = pose in the root frame
            SvgStyle style;
        };

        using Point2 = std::array<double, 2>;

        /// Convex hull (Andrew's monotone chain), counter-clockwise.
        std::vector<Point2> hull(std::vector<Point2> points)
        {
            std::sort(points.begin(), points.end());
            points.erase(std::unique(points.begin(), points.end()), points.end());
            if (points.size() < 3)
                return points;
            auto cross = [](const Point2 &o, const Point2 &a, const Point2 &b)
            { return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]); };
            std::vector<Point2> h(2 * points.size());
            std::size_t k = 0;
            for (const Point2 &p : points)
            {
                while (k >= 2 && cross(h[k - 2], h[k - 1], p) <= 0)
                    --k;
                h[k++] = p;
            }
            for (std::size_t i = points.size() - 1, t = k + 1; i-- > 0;)
            {
                while (k >= t && cross(h[k - 2], h[k - 1], points[i]) <= 0)
                    --k;
                h[k++] = points[i];
            }
            h.resize(k - 1);
            return h;
        }

        /// One projection: world axes (a, b) onto the panel, b up.
        struct Panel
        {
            int a, b;
            double left, top, width, height;
            double minA, minB, scale;
            SvgPoint map(double u, double v) const
            {
                return {left + (u - minA) * scale, top + height - (v - minB) * scale};
            }
        };

        void draw(SvgWriter &svg, const Panel &panel, const Drawn &d)
        {
            const robot::CollisionShape &s = d.shape;
            if (s.kind == robot::CollisionShape::Kind::Sphere)
            {
                const Eigen::Vector3d c = s.origin.translation();
                const SvgPoint p = panel.map(c[panel.a], c[panel.b]);
                svg.circle(p.x, p.y, s.size.x() * panel.scale, d.style);
                return;
            }
            const Eigen::AlignedBox3d bounds = robot::RobotCollisionChecker::localBounds(s);
            std::vector<Point2> corners;
            for (int corner = 0; corner < 8; ++corner)
            {
                const Eigen::Vector3d w =
                    s.origin * bounds.corner(static_cast<Eigen::AlignedBox3d::CornerType>(corner));
                corners.push_back({w[panel.a], w[panel.b]});
            }
            std::vector<SvgPoint> polygon;
            for (const Point2 &p : hull(corners))
                polygon.push_back(panel.map(p[0], p[1]));
            svg.polygon(polygon, d.style);
        }

        void addRobot(std::vector<Drawn> &out, const ArmFamilyProblem &problem,
                      const std::vector<double> &groupValues, const SvgStyle &style)
        {
            const robot::RobotModel &model = problem.robot().model;
            const auto poses = model.forwardKinematics(problem.fullConfiguration(groupValues));
            for (std::size_t l = 0; l < model.links().size(); ++l)
                for (const robot::CollisionShape &shape : model.links()[l].shapes)
                {
                    Drawn d{shape, style};
                    d.shape.origin = poses[l] * shape.origin;
                    out.push_back(d);
                }
        }
    } // namespace

    std::string armProblemSvg(const ArmFamilyProblem &problem)
    {
        SvgStyle obstacle{"#b0b0b0", "#505050", 0.8, 0.7, ""};
        SvgStyle start{"#2ca02c", "#1b5e1b", 0.8, 0.45, ""};
        SvgStyle goal{"#9467bd", "#4b2c6b", 0.8, 0.45, ""};
        std::vector<Drawn> shapes;
        for (const ArmObstacle &o : problem.obstacles())
            shapes.push_back({o.collisionShape(), obstacle});
        addRobot(shapes, problem, problem.start(), start);
        addRobot(shapes, problem, problem.goal(), goal);

        // One scale for both panels, from the extent of everything drawn.
        Eigen::AlignedBox3d extent;
        for (const Drawn &d : shapes)
        {
            const Eigen::AlignedBox3d bounds = robot::RobotCollisionChecker::localBounds(d.shape);
            const Eigen::Vector3d centre = d.shape.origin * bounds.center();
            const Eigen::Vector3d reach = d.shape.origin.linear().cwiseAbs() * (0.5 * bounds.sizes());
            extent.extend(centre - reach);
            extent.extend(centre + reach);
        }
        extent.extend(Eigen::Vector3d(-0.3, -0.3, 0.0));
        const double margin = 20.0, panelSize = 360.0, header = 34.0;
        const Eigen::Vector3d size = extent.sizes();
        const double scale = panelSize / std::max({size.x(), size.y(), size.z()});
        const Panel top{
            0,    1, margin, header, size.x() * scale, size.y() * scale, extent.min().x(), extent.min().y(),
            scale};
        const Panel side{0,
                         2,
                         2 * margin + top.width,
                         header,
                         size.x() * scale,
                         size.z() * scale,
                         extent.min().x(),
                         extent.min().z(),
                         scale};
        SvgWriter svg(3 * margin + top.width + side.width,
                      header + std::max(top.height, side.height) + 2 * margin);
        svg.text(margin, 16, problem.id(),
                 SvgTextStyle{12.0, TextAnchor::Start, "#000000", true, 0.0, false});
        svg.text(margin, 30, "top (x right, y up)", SvgTextStyle{10.0});
        svg.text(side.left, 30, "side (x right, z up); grey obstacles, green start, purple goal",
                 SvgTextStyle{10.0});
        for (const Panel *panel : {&top, &side})
        {
            svg.rect(panel->left, panel->top, panel->width, panel->height,
                     SvgStyle{"none", "#cccccc", 0.5, 1.0, "3 2"});
            svg.beginClippedGroup(panel->left, panel->top, panel->width, panel->height);
            for (const Drawn &d : shapes)
                draw(svg, *panel, d);
            const SvgPoint origin = panel->map(0.0, 0.0);
            svg.circle(origin.x, origin.y, 2.5, SvgStyle{"#d62728", "none", 1.0, 1.0, ""});
            svg.endGroup();
        }
        return svg.document();
    }
} // namespace ompl_portfolio
