// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include "ompl_portfolio/core/Error.h"

#include <map>
#include <mutex>
#include <string>
#include <vector>

namespace ompl_portfolio
{
    /// Named entries of one kind (planner factories, scene providers, problem families).
    /// Duplicate names are rejected; an unknown name throws and lists the known ones, so a
    /// typo is never an empty result or a silent skip. Thread-safe.
    template <typename Entry> class Registry
    {
    public:
        /// @param what  a noun for messages, e.g. "planner" or "scene provider".
        explicit Registry(std::string what) : what_(std::move(what)) {}

        void add(const std::string &name, Entry entry)
        {
            std::lock_guard<std::mutex> lock(mutex_);
            if (name.empty())
                throw Error("cannot register a " + what_ + " with an empty name");
            if (!entries_.emplace(name, std::move(entry)).second)
                throw Error(what_ + " '" + name + "' is already registered");
        }

        /// Replace or add (for providers a user re-registers deliberately).
        void set(const std::string &name, Entry entry)
        {
            std::lock_guard<std::mutex> lock(mutex_);
            entries_[name] = std::move(entry);
        }

        bool remove(const std::string &name)
        {
            std::lock_guard<std::mutex> lock(mutex_);
            return entries_.erase(name) > 0;
        }

        bool contains(const std::string &name) const
        {
            std::lock_guard<std::mutex> lock(mutex_);
            return entries_.count(name) > 0;
        }

        /// The entry, or Error("unknown planner 'X' (known: A, B, C)").
        Entry get(const std::string &name) const
        {
            std::lock_guard<std::mutex> lock(mutex_);
            auto it = entries_.find(name);
            if (it == entries_.end())
                throw Error("unknown " + what_ + " '" + name + "' (known: " + joinedNamesLocked() + ")");
            return it->second;
        }

        std::vector<std::string> names() const
        {
            std::lock_guard<std::mutex> lock(mutex_);
            std::vector<std::string> result;
            for (const auto &kv : entries_)
                result.push_back(kv.first);
            return result;
        }

    private:
        std::string joinedNamesLocked() const
        {
            std::string joined;
            for (const auto &kv : entries_)
                joined += (joined.empty() ? "" : ", ") + kv.first;
            return joined.empty() ? "none" : joined;
        }

        std::string what_;
        mutable std::mutex mutex_;
        std::map<std::string, Entry> entries_;
    };
} // namespace ompl_portfolio
