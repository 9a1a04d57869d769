// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include "ompl_portfolio/core/Svg.h"
#include "ompl_portfolio/scene/Scene.h"

#include <string>
#include <vector>

namespace ompl_portfolio
{
    /// What to change from the default look of a planar scene drawing (obstacles grey, the body
    /// at its start green and at its goal purple, each labelled "start" / "goal").
    struct SceneDrawing
    {
        /// [object] fill colour (SVG paint); an empty vector or entry keeps the default.
        std::vector<std::string> fills;
        /// [object] label at the object's centre (start and goal: beside the box); an empty
        /// vector keeps the defaults, an empty entry draws no label.
        std::vector<std::string> labels;
    };

    /// Draws a scene seen from above into the rectangle (left, top, width, height) of `svg`,
    /// workspace x right and y up, scaled uniformly and centred: every object as its rotated box
    /// (a 3D scene: the outline of its box projected onto the floor, lower objects first; arm
    /// links green when active, blue otherwise), and the scene's bounds (where the body's centre
    /// may go) as a dashed outline. The view covers the bounds and every object. Throws Error for
    /// fills/labels of the wrong size.
    void drawSceneFromAbove(SvgWriter &svg, const Scene &scene, double left, double top, double width,
                            double height, const SceneDrawing &drawing = {});

    /// The four corners of an object's box in the workspace plane (x, y), counter-clockwise.
    std::vector<SvgPoint> planarCorners(const WorkspaceObject &object);

    /// The outline of an object's 3D box projected onto workspace axes (axisA, axisB) (0 = x,
    /// 1 = y, 2 = z): the convex hull of its eight projected corners, counter-clockwise.
    std::vector<SvgPoint> projectedOutline(const WorkspaceObject &object, int axisA, int axisB);
} // namespace ompl_portfolio
