// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <stdexcept>
#include <string>

namespace ompl_portfolio
{
    /// The one exception type of the project: misconfiguration, unknown names, corrupt or
    /// mismatched files. The message is one line that names what and where (file, line, field)
    /// and, where it helps, what was expected and what was found. Expected planning outcomes
    /// (timeouts, no solution) are never exceptions.
    class Error : public std::runtime_error
    {
    public:
        explicit Error(const std::string &message);
    };

    /// Error located in a text file: "FILE:LINE: message".
    Error fileError(const std::string &file, std::size_t line, const std::string &message);
} // namespace ompl_portfolio
