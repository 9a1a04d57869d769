// SPDX-License-Identifier: BSD-3-Clause
// `ompl_portfolio sense`: problems -> simulated scans -> octree files -> segmented objects.
#include "cli/Subprocess.h"
#include "support/TempDirectory.h"

#include "ompl_portfolio/scene/Octree.h"

#include <gtest/gtest.h>
#include <octomap/OcTree.h>

namespace
{
    using namespace ompl_portfolio;
    using test::describe;
    using test::expectOneLineError;
    using test::ProcessResult;
    using test::runCli;
    using test::TempDirectory;

    TEST(SenseCommand, WritesAnOctreePerProblemAndComparesTheObjects)
    {
        const TempDirectory dir;
        const std::string problems = dir.file("problems.jsonl");
        const ProcessResult generated =
            runCli({"generate", "--family", "rigid-body", "--count", "2", "--seed", "4", "--out", problems});
        ASSERT_TRUE(generated.exited && generated.exitCode == 0) << describe(generated);
        const ProcessResult sensed = runCli({"sense", problems, "--out", dir.file("maps"), "--width", "80",
                                             "--height", "60", "--resolution", "0.03", "--format", "ot"});
        ASSERT_TRUE(sensed.exited && sensed.exitCode == 0) << describe(sensed);
        EXPECT_NE(sensed.out.find("2 scenes: object count equal in"), std::string::npos) << sensed.out;
        for (const char *id : {"rigid-body-s4-000000", "rigid-body-s4-000001"})
        {
            const auto tree = readOctree(dir.file("maps/" + std::string(id) + ".ot"));
            EXPECT_DOUBLE_EQ(tree->getResolution(), 0.03);
            EXPECT_GT(tree->getNumLeafNodes(), 0u);
        }
        expectOneLineError(runCli({"sense", dir.file("missing.jsonl"), "--out", dir.file("maps")}),
                           {"missing.jsonl"});
        const ProcessResult badFormat =
            runCli({"sense", problems, "--out", dir.file("maps"), "--format", "pcd"});
        EXPECT_TRUE(badFormat.exited && badFormat.exitCode != 0) << describe(badFormat);
    }
} // namespace
