// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_portfolio/problems/Nav2dSetup.h"

#include "ompl_portfolio/problems/Nav2dGenerator.h"

#include <ompl/base/ScopedState.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <thread>

using namespace ompl_portfolio;

// The RacePlanner's children share one checker: concurrent calls must give the serial answers
// and lose no count (under ThreadSanitizer, scripts/test --tsan, this is also the data-race check).
TEST(BlockValidityChecker, ConcurrentChecksGiveTheSerialAnswersAndCountEveryCall)
{
    const Nav2dPlanningContext context = makePlanningContext(Nav2dGenerator().generate(2026, 0));
    const int perThread = 4000;
    std::vector<ompl::base::ScopedState<>> states;
    for (int i = 0; i < 2 * perThread; ++i)
    {
        states.emplace_back(context.si);
        states.back().random();
    }
    std::vector<char> serial, parallel(states.size());
    for (const auto &state : states)
        serial.push_back(context.checker->isValid(state.get()));
    context.checker->resetChecks();
    auto checkRange = [&](int first)
    {
        for (int i = first; i < first + perThread; ++i)
            parallel[static_cast<std::size_t>(i)] =
                context.checker->isValid(states[static_cast<std::size_t>(i)].get());
    };
    std::thread other(checkRange, perThread);
    checkRange(0);
    other.join();
    EXPECT_EQ(parallel, serial);
    EXPECT_EQ(context.checker->checks(), 2U * perThread);
    EXPECT_GT(std::count(serial.begin(), serial.end(), 1), 100); // both outcomes occur
    EXPECT_GT(std::count(serial.begin(), serial.end(), 0), 100);
}
