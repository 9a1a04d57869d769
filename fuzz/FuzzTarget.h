// SPDX-License-Identifier: BSD-3-Clause
#pragma once

// What every fuzz target shares: the libFuzzer entry point's signature and the rules they check.
// A reader may reject its input only with ompl_portfolio::Error carrying one line that names the
// input (the file name the target passes as its origin); any other exception, an Error that does
// not name the input, a crash or a sanitizer report is a finding.

#include "ompl_portfolio/core/Error.h"

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size);

namespace ompl_portfolio::fuzz
{
    /// Runs `read`; an Error must be one non-empty line and, when `origin` is given, contain it
    /// (the file the reader was told it reads: where the mistake is). Anything else thrown aborts
    /// (a finding).
    template <typename Read>
    void expectCleanRejection(Read &&read, const char *origin = nullptr)
    {
        try
        {
            read();
        }
        catch (const Error &e)
        {
            const std::string message = e.what();
            if (message.empty() || message.find('\n') != std::string::npos)
            {
                std::fprintf(stderr, "finding: an Error that is not one line: '%s'\n", message.c_str());
                std::abort();
            }
            if (origin != nullptr && message.find(origin) == std::string::npos)
            {
                std::fprintf(stderr, "finding: an Error that does not name its input '%s': '%s'\n", origin,
                             message.c_str());
                std::abort();
            }
        }
        catch (const std::exception &e)
        {
            std::fprintf(stderr, "finding: an exception other than ompl_portfolio::Error: %s\n", e.what());
            std::abort();
        }
    }
} // namespace ompl_portfolio::fuzz
