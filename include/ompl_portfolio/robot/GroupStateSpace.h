// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include "ompl_portfolio/robot/PlanningGroup.h"
#include "ompl_portfolio/robot/RobotCollisionChecker.h"
#include "ompl_portfolio/robot/RobotModel.h"

#include <ompl/base/StateValidityChecker.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SO2StateSpace.h>
#include <ompl/base/StateSpace.h>

#include <memory>
#include <vector>

namespace ompl_portfolio::robot
{
    /// OMPL state space of a planning group: the bounded joints (revolute, prismatic) as one
    /// RealVectorStateSpace with the URDF limits, followed by one SO2StateSpace per continuous
    /// joint (sampling in [-pi, pi), interpolation and distance wrap around). Converts states to
    /// and from group values in group order.
    class GroupStateSpace : public ompl::base::CompoundStateSpace
    {
    public:
        /// MotionBenchMaker's motion-check resolution: 0.005 of the space's maximum extent.
        static constexpr double kDefaultLongestValidSegmentFraction = 0.005;

        GroupStateSpace(const RobotModel &model, const PlanningGroup &group,
                        double longestValidSegmentFraction = kDefaultLongestValidSegmentFraction);

        std::size_t groupSize() const { return slots_.size(); }
        /// Writes groupSize() values in group order. Does not allocate.
        void copyToGroupValues(const ompl::base::State *state, double *values) const;
        void setFromGroupValues(ompl::base::State *state, const double *values) const;

        /// Default projection (for KPIECE1, SBL, STRIDE, ProjEST...): the values of the first two
        /// bounded group joints, cells 1/20 of their ranges, as MoveIt's configurations of the
        /// Fetch and Panda arms project onto `joints(shoulder_pan, shoulder_lift)`.
        void registerProjections() override;

    private:
        /// Where group joint i lives: component 0 index `index`, or SO(2) component `index`.
        struct Slot
        {
            bool continuous;
            unsigned int index;
        };
        std::vector<Slot> slots_;
        bool hasBounded_ = false;
    };

    /// StateValidityChecker of a GroupStateSpace: the group's values over a full base
    /// configuration, tested by a RobotCollisionChecker. Thread-safe; no allocation per check
    /// once a thread has warmed up.
    class RobotValidityChecker : public ompl::base::StateValidityChecker
    {
    public:
        RobotValidityChecker(const ompl::base::SpaceInformationPtr &si,
                             std::shared_ptr<const RobotCollisionChecker> checker, PlanningGroup group,
                             std::vector<double> baseConfiguration);

        bool isValid(const ompl::base::State *state) const override;

    private:
        const GroupStateSpace *space_;
        std::shared_ptr<const RobotCollisionChecker> checker_;
        PlanningGroup group_;
        std::vector<double> base_;
    };
} // namespace ompl_portfolio::robot
