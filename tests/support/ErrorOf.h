// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include "ompl_portfolio/core/Error.h"

#include <functional>
#include <string>

namespace ompl_portfolio::test
{
    /// The message of the Error `f` throws, or "no error": for checking what an error names.
    inline std::string errorOf(const std::function<void()> &f)
    {
        try
        {
            f();
        }
        catch (const Error &e)
        {
            return e.what();
        }
        return "no error";
    }
} // namespace ompl_portfolio::test
