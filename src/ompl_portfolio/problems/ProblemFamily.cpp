// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_portfolio/problems/ProblemFamily.h"

#include "ompl_portfolio/problems/Nav2dGenerator.h"

#include <mutex>

namespace ompl_portfolio
{
    Registry<ProblemFamily> &problemFamilies()
    {
        static Registry<ProblemFamily> registry("problem family");
        static std::once_flag builtIns;
        std::call_once(
            builtIns,
            []
            {
                registry.add("nav2d", [generator = Nav2dGenerator()](std::uint64_t seed, std::uint64_t index)
                             { return generator.generate(seed, index); });
            });
        return registry;
    }
} // namespace ompl_portfolio
