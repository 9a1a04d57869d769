// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_portfolio/problems/ProblemFile.h"

#include "ompl_portfolio/core/Error.h"
#include "ompl_portfolio/problems/Nav2dGenerator.h"
#include "support/TempDirectory.h"

#include <gtest/gtest.h>

#include <filesystem>

namespace
{
    using namespace ompl_portfolio;
    using test::TempDirectory;

    std::vector<Nav2dProblem> someProblems(std::size_t count)
    {
        std::vector<Nav2dProblem> problems;
        for (std::size_t i = 0; i < count; ++i)
            problems.push_back(Nav2dGenerator().generate(4, i));
        return problems;
    }

    /// The Error message of readProblemFile, or "" if it did not throw. Another exception type
    /// comes back marked, so an assertion on "FILE:LINE: " fails with its message.
    std::string readError(const std::string &path)
    {
        try
        {
            readProblemFile(path);
        }
        catch (const Error &e)
        {
            return e.what();
        }
        catch (const std::exception &e)
        {
            return "exception other than ompl_portfolio::Error: " + std::string(e.what());
        }
        return "";
    }

    bool startsWith(const std::string &text, const std::string &prefix)
    {
        return text.rfind(prefix, 0) == 0;
    }

    std::vector<std::string> directoryEntries(const std::string &path)
    {
        std::vector<std::string> names;
        for (const auto &entry : std::filesystem::directory_iterator(path))
            names.push_back(entry.path().filename().string());
        return names;
    }

    TEST(ProblemFile, WriteThenReadGivesTheSameProblemsAndLines)
    {
        const TempDirectory dir;
        const auto problems = someProblems(5);
        writeProblemFile(dir.file("p.jsonl"), problems);
        const auto records = readProblemFile(dir.file("p.jsonl"));
        ASSERT_EQ(records.size(), problems.size());
        for (std::size_t i = 0; i < problems.size(); ++i)
        {
            EXPECT_EQ(records[i].line, toJsonLine(problems[i]));
            EXPECT_EQ(records[i].problem->id(), problems[i].id);
        }
        std::string expected;
        for (const auto &problem : problems)
            expected += toJsonLine(problem) + "\n";
        EXPECT_EQ(test::readBytes(dir.file("p.jsonl")), expected);
        EXPECT_EQ(directoryEntries(dir.path()), std::vector<std::string>{"p.jsonl"});
    }

    TEST(ProblemFile, BlankLinesAreSkippedButCounted)
    {
        const TempDirectory dir;
        const auto problems = someProblems(2);
        const std::string path = dir.file("p.jsonl");
        test::writeBytes(path, "\n" + toJsonLine(problems[0]) + "\n   \n\t\n" + toJsonLine(problems[1]) +
                                   "\r\n\n{bad\n");
        // The error on the 7th physical line proves blank lines still count for line numbers.
        EXPECT_TRUE(startsWith(readError(path), path + ":7: ")) << readError(path);

        test::writeBytes(path,
                         "\n" + toJsonLine(problems[0]) + "\n   \n\t\n" + toJsonLine(problems[1]) + "\r\n\n");
        const auto records = readProblemFile(path);
        ASSERT_EQ(records.size(), 2U);
        EXPECT_EQ(records[0].problem->id(), problems[0].id);
        EXPECT_EQ(records[1].line, toJsonLine(problems[1])); // the '\r' is not part of the line
    }

    TEST(ProblemFile, MalformedLineIsReportedAsFileAndLine)
    {
        const TempDirectory dir;
        const auto problems = someProblems(3);
        const std::string path = dir.file("p.jsonl");
        test::writeBytes(path,
                         toJsonLine(problems[0]) + "\nthis is not json\n" + toJsonLine(problems[2]) + "\n");
        const std::string message = readError(path);
        EXPECT_TRUE(startsWith(message, path + ":2: ")) << message;
        EXPECT_NE(message.find("JSON"), std::string::npos) << message;
    }

    TEST(ProblemFile, FieldErrorIsReportedWithFileAndLine)
    {
        const TempDirectory dir;
        std::string line = toJsonLine(someProblems(1)[0]);
        line.replace(line.find("\"start\""), 7, "\"begin\"");
        const std::string path = dir.file("p.jsonl");
        test::writeBytes(path, line + "\n");
        const std::string message = readError(path);
        EXPECT_EQ(message, path + ":1: missing field 'start'");
    }

    TEST(ProblemFile, NumberOverflowIsReportedAsFileAndLine)
    {
        const TempDirectory dir;
        const auto problems = someProblems(2);
        std::string line = toJsonLine(problems[1]);
        const auto begin = line.find("\"goal\":[");
        line.replace(begin, line.find(']', begin) + 1 - begin, "\"goal\":[1e999,0.9,0.0]");
        const std::string path = dir.file("p.jsonl");
        test::writeBytes(path, toJsonLine(problems[0]) + "\n" + line + "\n");
        const std::string message = readError(path);
        EXPECT_TRUE(startsWith(message, path + ":2: ")) << message;
    }

    /// `line` with its generator object replaced by {"deep": [[...[]...]]} nested `levels` arrays deep.
    std::string withDeepGenerator(const std::string &line, std::size_t levels)
    {
        const auto begin = line.find("\"generator\":");
        return line.substr(0, begin) + "\"generator\":{\"deep\":" + std::string(levels, '[') +
               std::string(levels, ']') + "}}";
    }

    TEST(ProblemFile, DeeplyNestedFieldIsAnErrorNamingTheLineNotAStackOverflow)
    {
        const TempDirectory dir;
        const auto problems = someProblems(2);
        const std::string path = dir.file("p.jsonl");
        // 100 000 levels overflowed the stack in the recursive dump() of the generator field.
        test::writeBytes(path, toJsonLine(problems[0]) + "\n" + withDeepGenerator(toJsonLine(problems[1]), 100000) +
                                   "\n");
        const std::string message = readError(path);
        EXPECT_TRUE(startsWith(message, path + ":2: JSON nested deeper than 64 levels (at byte ")) << message;
        EXPECT_EQ(message.find('\n'), std::string::npos) << message;
    }

    TEST(ProblemFile, NestingUpToTheLimitIsRead)
    {
        const TempDirectory dir;
        const std::string path = dir.file("p.jsonl");
        // The line's object and the generator object are two levels, so 62 arrays reach 64.
        test::writeBytes(path, withDeepGenerator(toJsonLine(someProblems(1)[0]), 62) + "\n");
        EXPECT_EQ(readError(path), "");
        test::writeBytes(path, withDeepGenerator(toJsonLine(someProblems(1)[0]), 63) + "\n");
        EXPECT_TRUE(startsWith(readError(path), path + ":1: JSON nested deeper than 64 levels"));
    }

    TEST(ProblemFile, BracketsInsideStringsDoNotCountAsNesting)
    {
        const TempDirectory dir;
        std::string line = toJsonLine(someProblems(1)[0]);
        const auto begin = line.find("\"generator\":");
        line = line.substr(0, begin) + "\"generator\":{\"note\":\"" + std::string(200, '[') + "\\\"{{\"}}";
        const std::string path = dir.file("p.jsonl");
        test::writeBytes(path, line + "\n");
        EXPECT_EQ(readError(path), "");
    }

    TEST(ProblemFile, TruncatedLastLineIsAnError)
    {
        const TempDirectory dir;
        const auto problems = someProblems(3);
        std::string content;
        for (const auto &problem : problems)
            content += toJsonLine(problem) + "\n";
        // As if the writer died in the middle of the last line.
        content.resize(content.size() - 40);
        const std::string path = dir.file("p.jsonl");
        test::writeBytes(path, content);
        const std::string message = readError(path);
        EXPECT_TRUE(startsWith(message, path + ":3: ")) << message;
    }

    TEST(ProblemFile, DuplicateIdIsAnError)
    {
        const TempDirectory dir;
        const auto problems = someProblems(2);
        const std::string path = dir.file("p.jsonl");
        test::writeBytes(path, toJsonLine(problems[0]) + "\n" + toJsonLine(problems[1]) + "\n" +
                                   toJsonLine(problems[0]) + "\n");
        const std::string message = readError(path);
        EXPECT_TRUE(startsWith(message, path + ":3: ")) << message;
        EXPECT_NE(message.find("duplicate"), std::string::npos) << message;
        EXPECT_NE(message.find(problems[0].id), std::string::npos) << message;
    }

    TEST(ProblemFile, MissingFileErrorNamesIt)
    {
        const TempDirectory dir;
        const std::string path = dir.file("absent.jsonl");
        const std::string message = readError(path);
        EXPECT_NE(message.find(path), std::string::npos) << message;
    }

    TEST(ProblemFile, EmptyFileHasNoProblems)
    {
        const TempDirectory dir;
        test::writeBytes(dir.file("p.jsonl"), "");
        EXPECT_TRUE(readProblemFile(dir.file("p.jsonl")).empty());
    }

    TEST(ProblemFile, WriteIntoMissingDirectoryThrows)
    {
        const std::string path = "/nonexistent-dir/x.jsonl";
        ASSERT_FALSE(test::fileExists("/nonexistent-dir"));
        try
        {
            writeProblemFile(path, someProblems(1));
            FAIL() << "expected an Error";
        }
        catch (const Error &e)
        {
            EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
        }
        EXPECT_FALSE(test::fileExists("/nonexistent-dir"));
    }

    TEST(ProblemFile, FailedWriteLeavesNoTemporaryFile)
    {
        // The temporary file can be written, but renaming it over a directory fails.
        const TempDirectory dir;
        const std::string path = dir.file("taken.jsonl");
        std::filesystem::create_directory(path);
        EXPECT_THROW(writeProblemFile(path, someProblems(2)), Error);
        EXPECT_EQ(directoryEntries(dir.path()), std::vector<std::string>{"taken.jsonl"});
        EXPECT_TRUE(std::filesystem::is_directory(path));
    }

    TEST(ProblemFile, RewriteReplacesTheWholeFile)
    {
        const TempDirectory dir;
        const std::string path = dir.file("p.jsonl");
        writeProblemFile(path, someProblems(4));
        writeProblemFile(path, someProblems(1));
        EXPECT_EQ(readProblemFile(path).size(), 1U);
        EXPECT_EQ(directoryEntries(dir.path()), std::vector<std::string>{"p.jsonl"});
    }
} // namespace
