// SPDX-License-Identifier: BSD-3-Clause
#pragma once

// Private to the library: a planner parameter whose setter may throw.

#include "ompl_portfolio/planning/RefusedParameter.h"

#include <ompl/base/GenericParam.h>
#include <ompl/util/Console.h>

#include <exception>
#include <functional>
#include <memory>
#include <string>

namespace ompl_portfolio
{
    /// OMPL's SpecificParam only catches boost::bad_lexical_cast, so an Error thrown by a setter
    /// would leave ParamSet::setParam(). This one keeps its message for takeRefusedParameterReason()
    /// (and logs it at debug level, prefixed with the planner's name), and setValue() returns
    /// false, as OMPL's contract for setParam() says.
    class CheckedParam : public ompl::base::GenericParam
    {
    public:
        CheckedParam(const std::string &name, std::string planner,
                     std::function<void(const std::string &)> set, std::function<std::string()> get)
            : GenericParam(name), planner_(std::move(planner)), set_(std::move(set)), get_(std::move(get))
        {
        }

        bool setValue(const std::string &value) override
        {
            try
            {
                set_(value);
                return true;
            }
            catch (const std::exception &e)
            {
                detail::refusedParameterReason() = e.what();
                // Debug only: a caller that reports the refusal (the .cfg runner, with the line)
                // takes the reason instead, so a refusal is one message, not two.
                OMPL_DEBUG("%s: parameter '%s' = '%s' refused: %s", planner_.c_str(), getName().c_str(),
                           value.c_str(), e.what());
                return false;
            }
        }

        std::string getValue() const override { return get_(); }

    private:
        std::string planner_;
        std::function<void(const std::string &)> set_;
        std::function<std::string()> get_;
    };

    /// Adds a CheckedParam to `params` (with an optional range suggestion, as declareParam).
    inline void declareCheckedParam(ompl::base::ParamSet &params, const std::string &planner,
                                    const std::string &name, std::function<void(const std::string &)> set,
                                    std::function<std::string()> get, const std::string &range = "")
    {
        auto param = std::make_shared<CheckedParam>(name, planner, std::move(set), std::move(get));
        if (!range.empty())
            param->setRangeSuggestion(range);
        params.add(param);
    }
} // namespace ompl_portfolio
