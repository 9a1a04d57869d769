// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_portfolio/core/Plugin.h"

#include "ompl_portfolio/core/Error.h"

#include <filesystem>
#include <mutex>
#include <set>

#include <dlfcn.h>

namespace ompl_portfolio
{
    void loadPlugin(const std::string &path)
    {
        static std::mutex mutex;
        static std::set<std::string> loaded;
        std::lock_guard<std::mutex> lock(mutex);

        std::error_code ec;
        const std::string canonical = std::filesystem::weakly_canonical(path, ec).string();
        if (loaded.count(canonical) > 0)
            return;
        // A plugin stays loaded for the life of the process: its registered factories live on.
        void *handle = dlopen(path.find('/') == std::string::npos ? ("./" + path).c_str() : path.c_str(),
                              RTLD_NOW | RTLD_LOCAL);
        if (handle == nullptr)
            throw Error("cannot load plugin " + path + ": " + dlerror());
        using Entry = void (*)();
        auto entry = reinterpret_cast<Entry>(dlsym(handle, "ompl_portfolio_plugin_register"));
        if (entry == nullptr)
        {
            dlclose(handle);
            throw Error(path + " is not an ompl_portfolio plugin (no OMPL_PORTFOLIO_PLUGIN entry point)");
        }
        try
        {
            entry();
        }
        catch (const std::exception &e)
        {
            throw Error("plugin " + path + " failed to register: " + e.what());
        }
        loaded.insert(canonical);
    }
} // namespace ompl_portfolio
