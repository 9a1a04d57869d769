// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_portfolio/robot/PlanningGroup.h"

#include "ompl_portfolio/core/Error.h"

#include <algorithm>

namespace ompl_portfolio::robot
{
    PlanningGroup::PlanningGroup(const RobotModel &model, std::string name,
                                 const std::vector<std::string> &jointNames)
        : name_(std::move(name))
    {
        if (jointNames.empty())
            throw Error(model.source() + ": planning group '" + name_ + "' has no joints");
        for (const auto &jointName : jointNames)
        {
            const int j = model.jointIndex(jointName);
            if (!model.joints()[j].movable())
                throw Error(model.source() + ": planning group '" + name_ + "': joint '" + jointName +
                            "' is fixed");
            if (std::find(joints_.begin(), joints_.end(), j) != joints_.end())
                throw Error(model.source() + ": planning group '" + name_ + "': joint '" + jointName +
                            "' repeated");
            joints_.push_back(j);
        }
    }

    std::vector<std::string> chainJoints(const RobotModel &model, const std::string &baseLink,
                                         const std::string &tipLink)
    {
        const int base = model.linkIndex(baseLink);
        int link = model.linkIndex(tipLink);
        std::vector<std::string> names;
        while (link != base)
        {
            const int j = model.links()[link].parentJoint;
            if (j < 0)
                throw Error(model.source() + ": chain: link '" + tipLink + "' does not descend from '" +
                            baseLink + "'");
            if (model.joints()[j].movable())
                names.push_back(model.joints()[j].name);
            link = model.joints()[j].parentLink;
        }
        std::reverse(names.begin(), names.end());
        return names;
    }
} // namespace ompl_portfolio::robot
