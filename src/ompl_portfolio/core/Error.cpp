// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_portfolio/core/Error.h"

namespace ompl_portfolio
{
    Error::Error(const std::string &message) : std::runtime_error(message) {}

    Error fileError(const std::string &file, std::size_t line, const std::string &message)
    {
        return Error(file + ":" + std::to_string(line) + ": " + message);
    }
} // namespace ompl_portfolio
