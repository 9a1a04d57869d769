// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_portfolio/core/Error.h"
#include "ompl_portfolio/core/Plugin.h"
#include "ompl_portfolio/planning/PlannerRegistry.h"
#include "support/TempDirectory.h"

#include <gtest/gtest.h>

using namespace ompl_portfolio;

namespace
{
    std::string errorOf(const std::string &path)
    {
        try
        {
            loadPlugin(path);
        }
        catch (const Error &e)
        {
            return e.what();
        }
        return "no error";
    }
} // namespace

TEST(PluginTest, ExamplePluginRegistersItsPlannersOnce)
{
    EXPECT_FALSE(plannerFactories().contains("BITstar"));
    loadPlugin(OMPL_PORTFOLIO_EXAMPLE_PLUGIN);
    EXPECT_TRUE(plannerFactories().contains("BITstar"));
    EXPECT_TRUE(plannerFactories().contains("SST"));
    loadPlugin(OMPL_PORTFOLIO_EXAMPLE_PLUGIN); // again: no duplicate registration error
}

TEST(PluginTest, BadPluginsAreNamedInTheError)
{
    test::TempDirectory dir;
    test::writeBytes(dir.file("garbage.so"), "not an ELF file");
    EXPECT_EQ(errorOf(dir.file("garbage.so")).rfind("cannot load plugin " + dir.file("garbage.so") + ": ", 0),
              0u);
    EXPECT_EQ(errorOf(dir.file("missing.so")).rfind("cannot load plugin " + dir.file("missing.so") + ": ", 0),
              0u);
    // A real shared library without the entry point.
    EXPECT_EQ(errorOf(OMPL_PORTFOLIO_LIBRARY),
              std::string(OMPL_PORTFOLIO_LIBRARY) +
                  " is not an ompl_portfolio plugin (no OMPL_PORTFOLIO_PLUGIN entry point)");
}
