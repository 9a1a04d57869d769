// SPDX-License-Identifier: BSD-3-Clause
// Problem lines (docs/formats.md, ompl_portfolio.problem/1): the reader, then what predict and
// label do with a problem it accepts (scene, graph, serialising it back).
#include "FuzzTarget.h"

#include "ompl_portfolio/graph/WorkspaceGraph.h"
#include "ompl_portfolio/problems/Nav2dProblem.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    const std::string line(reinterpret_cast<const char *>(data), size);
    ompl_portfolio::fuzz::expectCleanRejection(
        [&]
        {
            const ompl_portfolio::Nav2dProblem problem = ompl_portfolio::problemFromJsonLine(line);
            // A problem that was read must serialise and read back as itself.
            const std::string again = ompl_portfolio::toJsonLine(problem);
            if (ompl_portfolio::toJsonLine(ompl_portfolio::problemFromJsonLine(again)) != again)
            {
                std::fprintf(stderr, "finding: a problem line does not round-trip\n");
                std::abort();
            }
            ompl_portfolio::buildGraph(problem.scene(), ompl_portfolio::GraphOptions{});
        });
    return 0;
}
