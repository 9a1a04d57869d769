// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_portfolio/robot/GroupStateSpace.h"

#include "ompl_portfolio/core/Error.h"

#include <ompl/base/ProjectionEvaluator.h>
#include <ompl/base/SpaceInformation.h>

#include <algorithm>

namespace ompl_portfolio::robot
{
    GroupStateSpace::GroupStateSpace(const RobotModel &model, const PlanningGroup &group,
                                     double longestValidSegmentFraction)
    {
        setName("Group_" + group.name());
        unsigned int bounded = 0;
        for (int j : group.jointIndices())
            if (model.joints()[j].type != Joint::Type::Continuous)
                ++bounded;
        hasBounded_ = bounded > 0;
        if (hasBounded_)
        {
            auto rv = std::make_shared<ompl::base::RealVectorStateSpace>(bounded);
            ompl::base::RealVectorBounds bounds(bounded);
            unsigned int k = 0;
            for (int j : group.jointIndices())
            {
                const Joint &joint = model.joints()[j];
                if (joint.type == Joint::Type::Continuous)
                    continue;
                if (!(joint.lower < joint.upper))
                    throw Error(model.source() + ": group '" + group.name() + "': joint '" + joint.name +
                                "' has an empty range");
                bounds.setLow(k, joint.lower);
                bounds.setHigh(k, joint.upper);
                rv->setDimensionName(k, joint.name);
                ++k;
            }
            rv->setBounds(bounds);
            addSubspace(rv, 1.0);
        }
        unsigned int bk = 0, ck = hasBounded_ ? 1 : 0;
        for (int j : group.jointIndices())
        {
            if (model.joints()[j].type == Joint::Type::Continuous)
            {
                auto so2 = std::make_shared<ompl::base::SO2StateSpace>();
                so2->setName(model.joints()[j].name);
                addSubspace(so2, 1.0);
                slots_.push_back({true, ck++});
            }
            else
                slots_.push_back({false, bk++});
        }
        lock();
        if (!(longestValidSegmentFraction > 0.0 && longestValidSegmentFraction <= 1.0))
            throw Error("GroupStateSpace: longest valid segment fraction " +
                        std::to_string(longestValidSegmentFraction) + " not in (0, 1]");
        setLongestValidSegmentFraction(longestValidSegmentFraction);
    }

    void GroupStateSpace::copyToGroupValues(const ompl::base::State *state, double *values) const
    {
        const auto *c = state->as<ompl::base::CompoundState>();
        for (std::size_t i = 0; i < slots_.size(); ++i)
            values[i] = slots_[i].continuous
                            ? c->as<ompl::base::SO2StateSpace::StateType>(slots_[i].index)->value
                            : c->as<ompl::base::RealVectorStateSpace::StateType>(0)->values[slots_[i].index];
    }

    void GroupStateSpace::setFromGroupValues(ompl::base::State *state, const double *values) const
    {
        auto *c = state->as<ompl::base::CompoundState>();
        for (std::size_t i = 0; i < slots_.size(); ++i)
        {
            if (slots_[i].continuous)
            {
                auto *so2 = c->as<ompl::base::SO2StateSpace::StateType>(slots_[i].index);
                so2->value = values[i];
                getSubspace(slots_[i].index)->enforceBounds(so2); // wraps into [-pi, pi)
            }
            else
                c->as<ompl::base::RealVectorStateSpace::StateType>(0)->values[slots_[i].index] = values[i];
        }
    }

    namespace
    {
        /// The first `dimension` values of the space's RealVectorStateSpace component.
        class BoundedJointProjection : public ompl::base::ProjectionEvaluator
        {
        public:
            BoundedJointProjection(const ompl::base::StateSpace *space,
                                   std::shared_ptr<ompl::base::RealVectorStateSpace> joints, unsigned int dimension)
                : ompl::base::ProjectionEvaluator(space), joints_(std::move(joints)), dimension_(dimension)
            {
            }
            unsigned int getDimension() const override { return dimension_; }
            void defaultCellSizes() override
            {
                cellSizes_.resize(dimension_);
                const ompl::base::RealVectorBounds &bounds = joints_->getBounds();
                for (unsigned int i = 0; i < dimension_; ++i)
                    cellSizes_[i] = (bounds.high[i] - bounds.low[i]) / 20.0;
            }
            void project(const ompl::base::State *state, Eigen::Ref<Eigen::VectorXd> projection) const override
            {
                const auto *values =
                    state->as<ompl::base::CompoundState>()->as<ompl::base::RealVectorStateSpace::StateType>(0);
                for (unsigned int i = 0; i < dimension_; ++i)
                    projection[i] = values->values[i];
            }

        private:
            std::shared_ptr<ompl::base::RealVectorStateSpace> joints_;
            unsigned int dimension_;
        };
    } // namespace

    void GroupStateSpace::registerProjections()
    {
        if (!hasBounded_)
            return;
        auto joints = std::static_pointer_cast<ompl::base::RealVectorStateSpace>(getSubspace(0));
        registerDefaultProjection(
            std::make_shared<BoundedJointProjection>(this, joints, std::min(2u, joints->getDimension())));
    }

    RobotValidityChecker::RobotValidityChecker(const ompl::base::SpaceInformationPtr &si,
                                               std::shared_ptr<const RobotCollisionChecker> checker,
                                               PlanningGroup group, std::vector<double> baseConfiguration)
        : ompl::base::StateValidityChecker(si),
          space_(dynamic_cast<const GroupStateSpace *>(si->getStateSpace().get())),
          checker_(std::move(checker)), group_(std::move(group)), base_(std::move(baseConfiguration))
    {
        if (!space_)
            throw Error("RobotValidityChecker: the space information's state space is not a GroupStateSpace");
        if (!checker_ || base_.size() != checker_->model().joints().size())
            throw Error("RobotValidityChecker: base configuration has " + std::to_string(base_.size()) +
                        " values, expected one per joint of the model");
        if (space_->groupSize() != group_.size())
            throw Error("RobotValidityChecker: group '" + group_.name() + "' does not match the state space");
    }

    bool RobotValidityChecker::isValid(const ompl::base::State *state) const
    {
        if (!si_->satisfiesBounds(state))
            return false;
        thread_local std::vector<double> full, values;
        full.assign(base_.begin(), base_.end()); // capacity is reused: no allocation after warm-up
        values.resize(group_.size());
        space_->copyToGroupValues(state, values.data());
        group_.scatter(values.data(), full.data());
        return !checker_->inCollision(full.data());
    }
} // namespace ompl_portfolio::robot
