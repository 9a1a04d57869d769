// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <string>

namespace ompl_portfolio
{
    /// The whole file; throws Error("cannot read WHAT 'PATH': reason").
    std::string readFile(const std::string &path, const std::string &what);

    /// Write `bytes` to a temporary file beside `path` and rename it over `path`, so a failed or
    /// killed write never leaves a half-written file. Throws Error("cannot write WHAT 'PATH': ...").
    void writeFileAtomically(const std::string &path, const std::string &bytes, const std::string &what);
} // namespace ompl_portfolio
