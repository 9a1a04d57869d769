// SPDX-License-Identifier: BSD-3-Clause
#pragma once

// Private to the library: a nesting limit applied to JSON text before nlohmann parses it.
// nlohmann's parser is iterative, but dump() (checksums, copies of free-form fields) and the
// comparison operators recurse once per level, so 100 000 nested arrays in a 200 KB file would
// overflow the stack. No file this project reads nests deeper than a few levels.

#include "ompl_portfolio/core/Error.h"

#include <cstddef>
#include <string>

namespace ompl_portfolio
{
    /// The deepest nesting of arrays and objects any reader accepts (an ensemble's members are
    /// whole model documents, so the limit leaves room for a few levels of embedding).
    constexpr std::size_t kMaxJsonNesting = 64;

    /// Throws Error("JSON nested deeper than N levels (at byte B)") if `text` opens more than
    /// `limit` arrays or objects at once outside strings. Linear, no allocation; malformed text
    /// is left for the parser to report.
    inline void requireJsonNesting(const std::string &text, std::size_t limit = kMaxJsonNesting)
    {
        std::size_t depth = 0;
        bool inString = false;
        for (std::size_t i = 0; i < text.size(); ++i)
        {
            const char c = text[i];
            if (inString)
            {
                if (c == '\\')
                    ++i; // the escaped character cannot end the string
                else if (c == '"')
                    inString = false;
                continue;
            }
            if (c == '"')
                inString = true;
            else if (c == '[' || c == '{')
            {
                if (++depth > limit)
                    throw Error("JSON nested deeper than " + std::to_string(limit) + " levels (at byte " +
                                std::to_string(i) + ")");
            }
            else if ((c == ']' || c == '}') && depth > 0)
                --depth;
        }
    }
} // namespace ompl_portfolio
