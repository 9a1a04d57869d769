// SPDX-License-Identifier: BSD-3-Clause
#pragma once

namespace ompl_portfolio::test
{
    /// Calls of the global operator new so far in this process. Only in test executables that
    /// compile support/AllocationCounter.cpp, which replaces the global allocation functions
    /// (so those executables stand alone and are not built under sanitizers, which replace the
    /// allocator themselves).
    long allocationCount();
} // namespace ompl_portfolio::test
