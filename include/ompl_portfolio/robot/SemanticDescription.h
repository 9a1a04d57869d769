// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include "ompl_portfolio/robot/PlanningGroup.h"
#include "ompl_portfolio/robot/RobotModel.h"

#include <string>
#include <utility>
#include <vector>

namespace ompl_portfolio::robot
{
    /// What this project reads of an SRDF file (TinyXML2): planning groups (`<group>` of `<chain>`
    /// and `<joint>` elements), named configurations (`<group_state>`) and the link pairs whose
    /// collisions are ignored (`<disable_collisions>`). Other elements (end effectors, virtual
    /// joints, passive joints) are skipped. Names are checked against the RobotModel.
    struct SemanticDescription
    {
        struct Group
        {
            std::string name;
            std::vector<std::string> joints; ///< movable joints, in order
        };
        struct GroupState
        {
            std::string name;
            std::string group;
            std::vector<std::pair<std::string, double>> values; ///< joint name -> value
        };

        std::string source;
        std::vector<Group> groups;
        std::vector<GroupState> states;
        std::vector<std::pair<std::string, std::string>> disabledCollisions; ///< link name pairs

        /// Reads an SRDF file. Throws ompl_portfolio::Error ("FILE:LINE: ...") on a missing or
        /// malformed file and on names the model does not have.
        static SemanticDescription fromFile(const std::string &path, const RobotModel &model);
        static SemanticDescription fromString(const std::string &xml, const std::string &source,
                                              const RobotModel &model);

        /// The named group as a PlanningGroup; throws listing the known groups when unknown.
        PlanningGroup planningGroup(const RobotModel &model, const std::string &name) const;

        /// `base` (a full configuration) with the named group state's values applied.
        std::vector<double> configuration(const RobotModel &model, const std::string &stateName,
                                          std::vector<double> base) const;
    };
} // namespace ompl_portfolio::robot
