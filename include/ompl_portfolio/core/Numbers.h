// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <optional>
#include <string>

namespace ompl_portfolio
{
    /// `text` as a number if all of it is one and it is finite, else nothing (std::stod would
    /// accept "1.5junk" and throw a bare "stod" on "junk").
    inline std::optional<double> parseFiniteNumber(const std::string &text)
    {
        if (text.empty() || std::isspace(static_cast<unsigned char>(text.front())))
            return std::nullopt;
        char *end = nullptr;
        errno = 0;
        const double value = std::strtod(text.c_str(), &end);
        if (end != text.c_str() + text.size() || errno != 0 || !std::isfinite(value))
            return std::nullopt;
        return value;
    }
} // namespace ompl_portfolio
