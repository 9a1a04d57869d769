// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <thread>
#include <vector>

namespace ompl_portfolio::test
{
    /// The RacePlanner's children share one checker: checks `2 * perThread` random states once
    /// serially, then again split over two threads, and expects the same answers with both
    /// outcomes occurring. Calls `betweenRounds` after the serial round (e.g. to reset a counter).
    /// Under ThreadSanitizer (scripts/test --tsan) this is also the data-race check.
    template <typename Checker, typename BetweenRounds>
    void expectConcurrentChecksGiveTheSerialAnswers(const ompl::base::SpaceInformationPtr &si,
                                                    const Checker &checker, int perThread,
                                                    BetweenRounds betweenRounds)
    {
        std::vector<ompl::base::ScopedState<>> states;
        for (int i = 0; i < 2 * perThread; ++i)
        {
            states.emplace_back(si);
            states.back().random();
        }
        std::vector<char> serial, parallel(states.size());
        for (const auto &state : states)
            serial.push_back(checker.isValid(state.get()));
        betweenRounds();
        auto checkRange = [&](int first)
        {
            for (int i = first; i < first + perThread; ++i)
                parallel[static_cast<std::size_t>(i)] =
                    checker.isValid(states[static_cast<std::size_t>(i)].get());
        };
        std::thread other(checkRange, perThread);
        checkRange(0);
        other.join();
        EXPECT_EQ(parallel, serial);
        EXPECT_GT(std::count(serial.begin(), serial.end(), 1), 100);
        EXPECT_GT(std::count(serial.begin(), serial.end(), 0), 100);
    }

    /// One robot checker shared by two threads, one walking `configurations` forwards and one
    /// backwards, gives the serial answers. Returns the serial answers (1: in collision).
    template <typename RobotChecker, typename Configuration>
    std::vector<char>
    expectSharedRobotCheckerGivesTheSerialAnswers(const RobotChecker &checker,
                                                  const std::vector<Configuration> &configurations)
    {
        std::vector<char> serial;
        for (const auto &q : configurations)
            serial.push_back(checker.inCollision(q));
        std::vector<char> forwards(configurations.size()), backwards(configurations.size());
        std::thread first(
            [&]
            {
                for (std::size_t i = 0; i < configurations.size(); ++i)
                    forwards[i] = checker.inCollision(configurations[i]);
            });
        std::thread second(
            [&]
            {
                for (std::size_t i = configurations.size(); i-- > 0;)
                    backwards[i] = checker.inCollision(configurations[i]);
            });
        first.join();
        second.join();
        EXPECT_EQ(forwards, serial);
        EXPECT_EQ(backwards, serial);
        return serial;
    }
} // namespace ompl_portfolio::test
