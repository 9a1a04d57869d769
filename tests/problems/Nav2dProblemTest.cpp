// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_portfolio/problems/Nav2dProblem.h"

#include "ompl_portfolio/core/Error.h"
#include "ompl_portfolio/problems/Nav2dGenerator.h"

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

namespace
{
    using namespace ompl_portfolio;
    using nlohmann::ordered_json;

    void expectSamePose(const PlanarPose &a, const PlanarPose &b)
    {
        EXPECT_EQ(a.x, b.x);
        EXPECT_EQ(a.y, b.y);
        EXPECT_EQ(a.theta, b.theta);
    }

    constexpr const char *kForeignException = "exception other than ompl_portfolio::Error: ";

    /// The error message of problemFromJsonLine, or "" if it did not throw. Any other exception
    /// type is a failure (callers rely on Error to add the file and line), reported as
    /// kForeignException + its message.
    std::string parseError(const std::string &line)
    {
        try
        {
            problemFromJsonLine(line);
        }
        catch (const Error &e)
        {
            return e.what();
        }
        catch (const std::exception &e)
        {
            return kForeignException + std::string(e.what());
        }
        return "";
    }

    /// A valid line with one edit applied to its JSON object.
    template <typename Edit> std::string editedLine(Edit edit)
    {
        ordered_json j = ordered_json::parse(toJsonLine(Nav2dGenerator().generate(1, 0)));
        edit(j);
        return j.dump();
    }

    TEST(Nav2dProblem, JsonLineRoundTripKeepsEveryField)
    {
        const Nav2dGenerator generator;
        for (std::uint64_t index = 0; index < 50; ++index)
        {
            const Nav2dProblem original = generator.generate(9, index);
            const std::string line = toJsonLine(original);
            const Nav2dProblem parsed = problemFromJsonLine(line);
            EXPECT_EQ(toJsonLine(parsed), line);
            EXPECT_EQ(parsed.id, original.id);
            EXPECT_EQ(parsed.family, original.family);
            EXPECT_EQ(parsed.xMin, original.xMin);
            EXPECT_EQ(parsed.xMax, original.xMax);
            EXPECT_EQ(parsed.yMin, original.yMin);
            EXPECT_EQ(parsed.yMax, original.yMax);
            EXPECT_EQ(parsed.robotWidth, original.robotWidth);
            EXPECT_EQ(parsed.robotHeight, original.robotHeight);
            expectSamePose(parsed.start, original.start);
            expectSamePose(parsed.goal, original.goal);
            ASSERT_EQ(parsed.obstacles.size(), original.obstacles.size());
            for (std::size_t i = 0; i < original.obstacles.size(); ++i)
            {
                expectSamePose(parsed.obstacles[i].pose, original.obstacles[i].pose);
                EXPECT_EQ(parsed.obstacles[i].width, original.obstacles[i].width);
                EXPECT_EQ(parsed.obstacles[i].height, original.obstacles[i].height);
            }
            EXPECT_EQ(parsed.generatorJson, original.generatorJson);
        }
    }

    TEST(Nav2dProblem, LineStartsWithTheFormatVersion)
    {
        const std::string line = toJsonLine(Nav2dGenerator().generate(1, 0));
        EXPECT_EQ(line.rfind(std::string("{\"format\":\"") + kProblemFormat + "\"", 0), 0U) << line;
        EXPECT_EQ(line.find('\n'), std::string::npos);
    }

    TEST(Nav2dProblem, MissingFieldIsNamed)
    {
        const std::string message = parseError(editedLine([](ordered_json &j) { j.erase("start"); }));
        EXPECT_NE(message.find("missing field 'start'"), std::string::npos) << message;
    }

    TEST(Nav2dProblem, MissingNestedFieldIsNamedWithItsPath)
    {
        const std::string message = parseError(editedLine([](ordered_json &j) { j["robot"].erase("size"); }));
        EXPECT_NE(message.find("missing field 'robot.size'"), std::string::npos) << message;
    }

    TEST(Nav2dProblem, OtherFormatVersionIsRejected)
    {
        const std::string message =
            parseError(editedLine([](ordered_json &j) { j["format"] = "ompl_portfolio.problem/2"; }));
        EXPECT_NE(message.find("format"), std::string::npos) << message;
        EXPECT_NE(message.find("ompl_portfolio.problem/2"), std::string::npos) << message;
    }

    TEST(Nav2dProblem, NumberTooLargeForADoubleIsAnError)
    {
        // JSON has no infinity literal; the nearest a line can get is a number that overflows a
        // double. It must be reported like every other bad field: as an Error naming the field
        // or the number.
        std::string line = toJsonLine(Nav2dGenerator().generate(1, 0));
        const auto begin = line.find("\"start\":[");
        ASSERT_NE(begin, std::string::npos);
        const auto end = line.find(']', begin);
        line.replace(begin, end + 1 - begin, "\"start\":[1e999,0.0,0.0]");
        const std::string message = parseError(line);
        EXPECT_EQ(message.find(kForeignException), std::string::npos) << message;
        EXPECT_NE(message, "");
        EXPECT_TRUE(message.find("start[0]") != std::string::npos ||
                    message.find("1e999") != std::string::npos)
            << message;
    }

    TEST(Nav2dProblem, WrongTypeIsNamed)
    {
        const std::string message = parseError(editedLine(
            [](ordered_json &j) {
                j["goal"] = ordered_json::array({0.1, "x", 0.0});
            }));
        EXPECT_NE(message.find("goal[1]"), std::string::npos) << message;
    }

    TEST(Nav2dProblem, BadRobotSizeIsRejected)
    {
        const std::string zero = parseError(editedLine(
            [](ordered_json &j) {
                j["robot"]["size"] = ordered_json::array({0.0, 0.03});
            }));
        EXPECT_NE(zero.find("robot.size[0]"), std::string::npos) << zero;
        EXPECT_NE(zero.find("positive"), std::string::npos) << zero;
        const std::string negative = parseError(editedLine(
            [](ordered_json &j) {
                j["robot"]["size"] = ordered_json::array({0.1, -0.03});
            }));
        EXPECT_NE(negative.find("robot.size[1]"), std::string::npos) << negative;
        const std::string count =
            parseError(editedLine([](ordered_json &j) { j["robot"]["size"] = ordered_json::array({0.1}); }));
        EXPECT_NE(count.find("robot.size"), std::string::npos) << count;
    }

    TEST(Nav2dProblem, BadObstacleIsNamedByIndex)
    {
        const std::string message = parseError(editedLine(
            [](ordered_json &j) {
                j["obstacles"][1]["size"] = ordered_json::array({0.02, 0.0});
            }));
        EXPECT_NE(message.find("obstacles[1].size[1]"), std::string::npos) << message;
    }

    TEST(Nav2dProblem, NotJsonOrNotAnObjectIsRejected)
    {
        EXPECT_NE(parseError("{\"format\": ").find("not valid JSON"), std::string::npos);
        EXPECT_NE(parseError("[1, 2, 3]").find("JSON object"), std::string::npos);
    }

    TEST(Nav2dProblem, EmptyIdIsRejected)
    {
        const std::string message = parseError(editedLine([](ordered_json &j) { j["id"] = ""; }));
        EXPECT_NE(message.find("'id'"), std::string::npos) << message;
    }

    TEST(Nav2dProblem, IdWithAControlCharacterIsRejected)
    {
        // An escaped newline passed, and broke ompl_benchmark_statistics on the benchmark log.
        EXPECT_EQ(parseError(editedLine([](ordered_json &j) { j["id"] = "a\nb"; })),
                  "field 'id' holds a control character at position 1");
        EXPECT_EQ(parseError(editedLine([](ordered_json &j) { j["id"] = "tab\there"; })),
                  "field 'id' holds a control character at position 3");
    }

    TEST(Nav2dProblem, TooManyObstaclesAreAnErrorBeforeAnythingIsBuilt)
    {
        const std::string message = parseError(editedLine(
            [](ordered_json &j)
            {
                ordered_json box = j["obstacles"][0];
                j["obstacles"] = ordered_json::array();
                for (int i = 0; i < 100001; ++i)
                    j["obstacles"].push_back(box);
            }));
        EXPECT_EQ(message, "field 'obstacles' holds 100001 obstacles; a problem holds at most 100000");
    }

    TEST(Nav2dProblem, CollisionFreeChecksTheBlockAgainstEveryObstacle)
    {
        // Sizes exact in binary, so touching is exact too.
        Nav2dProblem problem;
        problem.robotWidth = 0.25;
        problem.robotHeight = 0.0625;
        problem.obstacles.push_back(PlanarBox{PlanarPose{0.8, 0.2, 0.0}, 0.1, 0.1});
        problem.obstacles.push_back(PlanarBox{PlanarPose{0.5, 0.5, 0.0}, 0.25, 0.25});
        EXPECT_FALSE(problem.collisionFree(PlanarPose{0.5, 0.5, 0.0}));
        EXPECT_FALSE(problem.collisionFree(PlanarPose{0.8, 0.2, 1.0}));
        // Centred 0.25 away along x the block touches the box (closed sets); 0.26 away it is free.
        EXPECT_FALSE(problem.collisionFree(PlanarPose{0.25, 0.5, 0.0}));
        EXPECT_TRUE(problem.collisionFree(PlanarPose{0.24, 0.5, 0.0}));
        // Turned upright, the same block is only 0.0625 wide along x.
        EXPECT_TRUE(problem.collisionFree(PlanarPose{0.3, 0.5, M_PI / 2}));
    }

    TEST(Nav2dProblem, SceneHasStartObstaclesAndGoal)
    {
        const Nav2dProblem problem = Nav2dGenerator().generate(2, 4);
        const Scene scene = problem.scene();
        EXPECT_EQ(scene.count(ObjectKind::Obstacle), problem.obstacles.size());
        EXPECT_EQ(scene.count(ObjectKind::StartPose), 1U);
        EXPECT_EQ(scene.count(ObjectKind::GoalPose), 1U);
    }
} // namespace
