// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <string>
#include <vector>

namespace ompl_portfolio
{
    /// `items` with `separator` between them ("" for none): the one way names are listed in
    /// messages ("known: A, B, C") and in comma-separated parameters.
    std::string joined(const std::vector<std::string> &items, const std::string &separator = ", ");
} // namespace ompl_portfolio
