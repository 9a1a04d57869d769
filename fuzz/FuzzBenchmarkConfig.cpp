// SPDX-License-Identifier: BSD-3-Clause
// OMPL.app-style .cfg benchmark configurations (parseBenchmarkConfig).
#include "FuzzTarget.h"

#include "ompl_portfolio/benchmark/BenchmarkConfig.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    const std::string text(reinterpret_cast<const char *>(data), size);
    ompl_portfolio::fuzz::expectCleanRejection(
        [&] { ompl_portfolio::parseBenchmarkConfig(text, "/tmp/ompl_portfolio_fuzz/fuzz.cfg"); }, "fuzz.cfg");
    return 0;
}
