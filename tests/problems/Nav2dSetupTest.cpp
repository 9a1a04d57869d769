// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_portfolio/problems/Nav2dSetup.h"

#include "ompl_portfolio/problems/Nav2dGenerator.h"
#include "support/ConcurrentChecks.h"

#include <gtest/gtest.h>

using namespace ompl_portfolio;

// Concurrent calls must give the serial answers and lose no count.
TEST(BlockValidityChecker, ConcurrentChecksGiveTheSerialAnswersAndCountEveryCall)
{
    const Nav2dPlanningContext context = makePlanningContext(Nav2dGenerator().generate(2026, 0));
    const int perThread = 4000;
    test::expectConcurrentChecksGiveTheSerialAnswers(context.si, *context.checker, perThread,
                                                     [&] { context.checker->resetChecks(); });
    EXPECT_EQ(context.checker->checks(), 2U * perThread);
}
