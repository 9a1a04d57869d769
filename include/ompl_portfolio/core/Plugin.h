// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <string>

/// Defines a plugin's entry point. In the plugin's source:
///
///     OMPL_PORTFOLIO_PLUGIN
///     {
///         ompl_portfolio::plannerFactories().add("MyPlanner", ...);
///     }
///
/// The body runs once, when loadPlugin() loads the shared library.
#define OMPL_PORTFOLIO_PLUGIN extern "C" void ompl_portfolio_plugin_register()

namespace ompl_portfolio
{
    /// Load a plugin (a shared library built against this library) and run its entry point, so
    /// the planners and scene providers it registers become available by name. Loading the same
    /// file again does nothing. Throws Error naming the file if it cannot be loaded or has no
    /// entry point.
    void loadPlugin(const std::string &path);
} // namespace ompl_portfolio
