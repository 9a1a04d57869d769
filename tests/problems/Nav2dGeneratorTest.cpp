// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_portfolio/problems/Nav2dGenerator.h"

#include "ompl_portfolio/core/Error.h"
#include "ompl_portfolio/problems/ProblemFamily.h"

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace
{
    using namespace ompl_portfolio;

    TEST(Nav2dGenerator, SameSeedAndIndexGiveIdenticalBytes)
    {
        const Nav2dGenerator first, second;
        for (std::uint64_t index = 0; index < 20; ++index)
            EXPECT_EQ(toJsonLine(first.generate(42, index)), toJsonLine(second.generate(42, index)));
    }

    TEST(Nav2dGenerator, ProblemDoesNotDependOnTheBatchItIsGeneratedIn)
    {
        const Nav2dGenerator generator;
        std::vector<std::string> batch;
        for (std::uint64_t index = 0; index < 30; ++index)
            batch.push_back(toJsonLine(generator.generate(7, index)));
        // Alone, in reverse order, from a fresh generator: the same bytes.
        for (std::uint64_t index = 30; index-- > 0;)
            EXPECT_EQ(toJsonLine(Nav2dGenerator().generate(7, index)), batch[index]) << "index " << index;
    }

    TEST(Nav2dGenerator, DifferentSeedsAndIndicesGiveDifferentProblems)
    {
        const Nav2dGenerator generator;
        for (std::uint64_t index = 0; index < 10; ++index)
        {
            const Nav2dProblem a = generator.generate(1, index), b = generator.generate(2, index);
            EXPECT_NE(a.id, b.id);
            EXPECT_NE(a.start.x, b.start.x) << "index " << index;
            EXPECT_NE(a.obstacles.front().pose.x, b.obstacles.front().pose.x) << "index " << index;
        }
        EXPECT_NE(generator.generate(1, 0).start.x, generator.generate(1, 1).start.x);
    }

    TEST(Nav2dGenerator, IdNamesSeedAndIndex)
    {
        EXPECT_EQ(Nav2dGenerator().generate(7, 12).id, "nav2d-s7-000012");
    }

    TEST(Nav2dGenerator, ProblemsHaveTheFamilyShape)
    {
        const Nav2dGenerator generator;
        const Nav2dParameters &p = generator.parameters();
        for (std::uint64_t index = 0; index < 500; ++index)
        {
            SCOPED_TRACE("problem " + std::to_string(index));
            const Nav2dProblem problem = generator.generate(3, index);
            EXPECT_EQ(problem.family, "nav2d");
            EXPECT_EQ(problem.robotWidth, p.robotWidth);
            EXPECT_EQ(problem.robotHeight, p.robotHeight);
            EXPECT_EQ(problem.xMin, 0.0);
            EXPECT_EQ(problem.xMax, p.workspace);
            EXPECT_EQ(problem.yMin, 0.0);
            EXPECT_EQ(problem.yMax, p.workspace);

            EXPECT_EQ(problem.start.y, 0.0);
            EXPECT_EQ(problem.goal.y, 0.9);
            EXPECT_GE(problem.start.x, 0.0);
            EXPECT_LE(problem.start.x, p.workspace);
            EXPECT_GE(problem.goal.x, 0.0);
            EXPECT_LE(problem.goal.x, p.workspace);
            EXPECT_TRUE(problem.collisionFree(problem.start));
            EXPECT_TRUE(problem.collisionFree(problem.goal));

            const auto origin = nlohmann::json::parse(problem.generatorJson);
            const auto &barriers = origin.at("barriers");
            ASSERT_TRUE(barriers.is_array());
            EXPECT_GE(barriers.size(), 1U);
            EXPECT_LE(barriers.size(), 3U);
            // Every obstacle belongs to one barrier, and every barrier has one or two boxes
            // (above and/or below its gap).
            std::size_t assigned = 0;
            for (const auto &barrier : barriers)
            {
                const double x = barrier.at("x").get<double>();
                std::size_t boxes = 0;
                for (const PlanarBox &obstacle : problem.obstacles)
                    if (obstacle.pose.x == x)
                    {
                        ++boxes;
                        EXPECT_EQ(obstacle.width, barrier.at("thickness").get<double>());
                        EXPECT_EQ(obstacle.pose.theta, 0.0);
                    }
                EXPECT_GE(boxes, 1U);
                EXPECT_LE(boxes, 2U);
                assigned += boxes;
            }
            EXPECT_EQ(assigned, problem.obstacles.size());
        }
    }

    TEST(Nav2dGenerator, UncontrolledFractionIsNearItsDefault)
    {
        const Nav2dGenerator generator;
        ASSERT_EQ(generator.parameters().uncontrolledFraction, 0.05);
        constexpr int kProblems = 2000;
        int uncontrolled = 0;
        for (std::uint64_t index = 0; index < kProblems; ++index)
            if (!nlohmann::json::parse(generator.generate(11, index).generatorJson)
                     .at("controlled")
                     .get<bool>())
                ++uncontrolled;
        const double fraction = static_cast<double>(uncontrolled) / kProblems;
        EXPECT_GE(fraction, 0.02);
        EXPECT_LE(fraction, 0.09);
    }

    TEST(Nav2dGenerator, InconsistentParametersAreRejected)
    {
        Nav2dParameters parameters;
        parameters.maxBarriers = 0; // below minBarriers
        EXPECT_THROW(Nav2dGenerator{parameters}, Error);
    }

    TEST(ProblemFamily, Nav2dIsRegisteredAndMatchesTheGenerator)
    {
        const ProblemFamily family = problemFamilies().get("nav2d");
        EXPECT_EQ(family.generate(5, 3)->toJsonLine(), toJsonLine(Nav2dGenerator().generate(5, 3)));
    }

    TEST(ProblemFamily, UnknownFamilyListsTheKnownOnes)
    {
        try
        {
            problemFamilies().get("nope");
            FAIL() << "expected an Error";
        }
        catch (const Error &e)
        {
            const std::string message = e.what();
            EXPECT_NE(message.find("nope"), std::string::npos) << message;
            EXPECT_NE(message.find("nav2d"), std::string::npos) << message;
        }
    }
} // namespace
