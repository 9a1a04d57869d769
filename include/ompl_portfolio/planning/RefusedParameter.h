// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <string>
#include <utility>

namespace ompl_portfolio
{
    namespace detail
    {
        inline std::string &refusedParameterReason()
        {
            thread_local std::string reason;
            return reason;
        }
    } // namespace detail

    /// OMPL's ParamSet::setParam() can only say true or false. When a PortfolioPlanner or
    /// RacePlanner parameter refuses a value (setParam() returns false), the reason - the setter's
    /// Error, e.g. "unknown planner 'Foo' (known: ...)" - is kept here, per thread, for a caller
    /// that reports it (the .cfg benchmark runner names it with the line). Returns it and
    /// forgets it; empty if no such parameter refused a value since the last call.
    inline std::string takeRefusedParameterReason()
    {
        return std::exchange(detail::refusedParameterReason(), std::string());
    }
} // namespace ompl_portfolio
