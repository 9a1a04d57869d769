// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include "ompl_portfolio/scene/Scene.h"

namespace ompl_portfolio::test
{
    /// A box obstacle named "box" with its centre, full extents and a yaw about z.
    inline WorkspaceObject boxObject(const Eigen::Vector3d &centre, const Eigen::Vector3d &extents,
                                     double yaw = 0.0)
    {
        WorkspaceObject object;
        object.name = "box";
        object.pose.position = centre;
        object.pose.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
        object.extents = extents;
        return object;
    }
} // namespace ompl_portfolio::test
