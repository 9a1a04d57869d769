// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include "ompl_portfolio/robot/RobotModel.h"

#include <string>
#include <vector>

namespace ompl_portfolio::robot
{
    /// An ordered list of movable joints of a RobotModel: the dimensions a planner moves. The
    /// other joints keep the values of a full configuration given with it.
    class PlanningGroup
    {
    public:
        /// Throws ompl_portfolio::Error for an unknown, fixed or repeated joint, or an empty list.
        PlanningGroup(const RobotModel &model, std::string name, const std::vector<std::string> &jointNames);

        const std::string &name() const { return name_; }
        /// Indices into RobotModel::joints(), in group order.
        const std::vector<int> &jointIndices() const { return joints_; }
        std::size_t size() const { return joints_.size(); }

        /// Writes the group's values (size() of them) into a full configuration.
        void scatter(const double *groupValues, double *fullValues) const
        {
            for (std::size_t i = 0; i < joints_.size(); ++i)
                fullValues[joints_[i]] = groupValues[i];
        }

    private:
        std::string name_;
        std::vector<int> joints_;
    };

    /// The movable joints on the path from `baseLink` to `tipLink` (base first), as an SRDF
    /// `<chain>` defines a group. Throws when `tipLink` does not descend from `baseLink`.
    std::vector<std::string> chainJoints(const RobotModel &model, const std::string &baseLink,
                                         const std::string &tipLink);
} // namespace ompl_portfolio::robot
