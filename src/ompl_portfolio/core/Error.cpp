// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_portfolio/core/Error.h"

namespace ompl_portfolio
{
    namespace
    {
        /// Names quoted into a message come from files (an XML attribute, a YAML key) and may hold
        /// line breaks; the one-line rule is kept here, once, rather than at every quote.
        std::string oneLine(std::string message)
        {
            for (char &c : message)
                if (c == '\n' || c == '\r')
                    c = ' ';
            return message;
        }
    } // namespace

    Error::Error(const std::string &message) : std::runtime_error(oneLine(message)) {}

    Error fileError(const std::string &file, std::size_t line, const std::string &message)
    {
        return Error(file + ":" + std::to_string(line) + ": " + message);
    }
} // namespace ompl_portfolio
