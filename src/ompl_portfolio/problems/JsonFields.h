// SPDX-License-Identifier: BSD-3-Clause
#pragma once

// Field readers of the problem-line parsers (private to src/ompl_portfolio/problems/): each
// throws ompl_portfolio::Error naming the field by its path ("robot.urdf", "obstacles[2].size").

#include "../core/JsonNesting.h"
#include "ompl_portfolio/core/Error.h"
#include "ompl_portfolio/problems/Nav2dProblem.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <string>
#include <vector>

namespace ompl_portfolio::json_fields
{
    using nlohmann::ordered_json;

    /// The most obstacles one problem line may hold (docs/formats.md, "Limits").
    constexpr std::size_t kMaxObstacles = 100000;

    inline const ordered_json &field(const ordered_json &j, const char *key, const std::string &path)
    {
        if (!j.is_object() || !j.contains(key))
            throw Error("missing field '" + path + key + "'");
        return j.at(key);
    }

    inline std::string text(const ordered_json &j, const char *key, const std::string &path)
    {
        const ordered_json &v = field(j, key, path);
        if (!v.is_string() || v.get<std::string>().empty())
            throw Error("field '" + path + key + "' must be a non-empty string");
        return v.get<std::string>();
    }

    /// A problem line of `family` parsed and checked up to its family: a JSON object (nesting
    /// limited first) whose `format` is kProblemFormat, with an `id` and `family` = `family`.
    inline ordered_json parseFamilyLine(const std::string &line, const char *family)
    {
        requireJsonNesting(line);
        ordered_json j;
        try
        {
            j = ordered_json::parse(line);
        }
        catch (const nlohmann::json::exception &e)
        {
            throw Error(std::string("not valid JSON (") + e.what() + ")");
        }
        if (!j.is_object())
            throw Error("a problem line must be a JSON object");
        if (text(j, "format", "") != kProblemFormat)
            throw Error("field 'format' must be \"" + std::string(kProblemFormat) + "\"");
        text(j, "id", "");
        if (text(j, "family", "") != family)
            throw Error("field 'family' must be \"" + std::string(family) + "\"");
        return j;
    }

    inline double number(const ordered_json &v, const std::string &path)
    {
        if (!v.is_number() || !std::isfinite(v.get<double>()))
            throw Error("field '" + path + "' must be a finite number");
        return v.get<double>();
    }

    /// An array of `n` finite numbers (any length when n is 0, then at least one).
    inline std::vector<double> numbers(const ordered_json &v, std::size_t n, const std::string &path)
    {
        if (!v.is_array() || (n ? v.size() != n : v.empty()))
            throw Error("field '" + path + "' must be an array of " +
                        (n ? std::to_string(n) : "one or more") + " numbers");
        std::vector<double> out;
        for (const auto &x : v)
        {
            if (!x.is_number() || !std::isfinite(x.get<double>()))
                throw Error("field '" + path + "' must hold finite numbers");
            out.push_back(x.get<double>());
        }
        return out;
    }
} // namespace ompl_portfolio::json_fields
