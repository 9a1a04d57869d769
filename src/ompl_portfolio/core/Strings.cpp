// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_portfolio/core/Strings.h"

namespace ompl_portfolio
{
    std::string joined(const std::vector<std::string> &items, const std::string &separator)
    {
        std::string text;
        for (const std::string &item : items)
            text += (text.empty() ? "" : separator) + item;
        return text;
    }
} // namespace ompl_portfolio
