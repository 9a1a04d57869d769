// SPDX-License-Identifier: BSD-3-Clause
#include "ModelDocument.h"

#include "ompl_portfolio/core/Error.h"

#include "../core/JsonNesting.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

namespace ompl_portfolio
{
    using nlohmann::ordered_json;

    namespace
    {
        constexpr char kBase64[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";

        /// Value of a base64 digit, -1 for anything else.
        int base64Digit(char c)
        {
            if (c >= 'A' && c <= 'Z')
                return c - 'A';
            if (c >= 'a' && c <= 'z')
                return c - 'a' + 26;
            if (c >= '0' && c <= '9')
                return c - '0' + 52;
            if (c == '+')
                return 62;
            if (c == '/')
                return 63;
            return -1;
        }

        void littleEndianBytes(float value, unsigned char *out)
        {
            std::uint32_t bits = 0;
            std::memcpy(&bits, &value, sizeof bits);
            for (int i = 0; i < 4; ++i)
                out[i] = static_cast<unsigned char>(bits >> (8 * i));
        }
    } // namespace

    ordered_json vectorToJson(const Eigen::VectorXf &v)
    {
        ordered_json a = ordered_json::array();
        for (int i = 0; i < v.size(); ++i)
            a.push_back(v[i]);
        return a;
    }

    std::string floatsToBase64(const std::vector<float> &values)
    {
        std::vector<unsigned char> bytes(values.size() * 4);
        for (std::size_t i = 0; i < values.size(); ++i)
            littleEndianBytes(values[i], bytes.data() + 4 * i);
        std::string text;
        text.reserve((bytes.size() + 2) / 3 * 4);
        for (std::size_t i = 0; i < bytes.size(); i += 3)
        {
            const std::size_t n = std::min<std::size_t>(3, bytes.size() - i);
            std::uint32_t group = static_cast<std::uint32_t>(bytes[i]) << 16;
            if (n > 1)
                group |= static_cast<std::uint32_t>(bytes[i + 1]) << 8;
            if (n > 2)
                group |= bytes[i + 2];
            for (std::size_t k = 0; k < 4; ++k)
                text.push_back(k <= n ? kBase64[(group >> (18 - 6 * k)) & 63] : '=');
        }
        return text;
    }

    void ModelReader::fail(const std::string &what) const
    {
        throw Error("model '" + origin_ + "': " + what);
    }

    ModelDocument parseModelDocument(const std::string &text, const std::string &origin)
    {
        try
        {
            requireJsonNesting(text);
        }
        catch (const Error &e)
        {
            ModelReader(origin).fail(e.what());
        }
        ordered_json j;
        try
        {
            j = ordered_json::parse(text);
        }
        catch (const nlohmann::json::exception &e)
        {
            ModelReader(origin).fail(std::string("not valid JSON, the file may be truncated or corrupted (") +
                                     e.what() + ")");
        }
        return checkedModelDocument(std::move(j), origin);
    }

    ModelDocument checkedModelDocument(ordered_json j, const std::string &origin)
    {
        const ModelReader r(origin);
        if (!j.is_object())
            r.fail("not a model file (expected a JSON object)");
        const std::string found = r.string(j, "format");
        if (found != kModelFormat)
            r.fail("format '" + found + "', this program reads '" + kModelFormat + "'");
#ifndef FUZZING_BUILD_MODE_UNSAFE_FOR_PRODUCTION // fuzz builds only: reach the checks behind it
        if (r.string(j, "fnv1a64") != modelDocumentChecksum(j))
            r.fail("checksum mismatch: the file is corrupted or was edited");
#endif
        return ModelDocument{std::move(j), origin};
    }

    void ModelReader::requireKind(const ordered_json &j, const std::string &kind) const
    {
        if (string(j, "kind") != kind)
            fail("field 'kind' must be \"" + kind + "\"");
    }

    const ordered_json &ModelReader::at(const ordered_json &j, const char *key, const std::string &path) const
    {
        if (!j.is_object() || !j.contains(key))
            fail("missing field '" + path + key + "'");
        return j.at(key);
    }

    std::string ModelReader::string(const ordered_json &j, const char *key, const std::string &path) const
    {
        const ordered_json &v = at(j, key, path);
        if (!v.is_string())
            fail("field '" + path + key + "' must be a string");
        return v.get<std::string>();
    }

    int ModelReader::integer(const ordered_json &j, const char *key, int lo, int hi,
                             const std::string &path) const
    {
        const ordered_json &v = at(j, key, path);
        if (!v.is_number_integer() || v.get<long long>() < lo || v.get<long long>() > hi)
            fail("field '" + path + key + "' must be an integer in [" + std::to_string(lo) + ", " +
                 std::to_string(hi) + "]");
        return v.get<int>();
    }

    std::vector<int> ModelReader::widths(const ordered_json &v, const std::string &path) const
    {
        if (!v.is_array())
            fail("field '" + path + "' must be an array of layer widths");
        std::vector<int> result;
        for (const auto &w : v)
        {
            if (!w.is_number_integer() || w.get<long long>() < 1 || w.get<long long>() > 65536)
                fail("field '" + path + "' must hold widths in [1, 65536]");
            result.push_back(w.get<int>());
        }
        return result;
    }

    Eigen::VectorXf ModelReader::vector(const ordered_json &j, const char *key, int size, bool positive,
                                        const std::string &path) const
    {
        const ordered_json &v = at(j, key, path);
        if (!v.is_array() || static_cast<int>(v.size()) != size)
            fail("field '" + path + key + "' must be an array of " + std::to_string(size) + " numbers");
        Eigen::VectorXf result(size);
        for (int i = 0; i < size; ++i)
        {
            const ordered_json &x = v[static_cast<std::size_t>(i)];
            const std::string element = path + key + "[" + std::to_string(i) + "]";
            result[i] = float32(x, element);
            if (positive && !(result[i] > 0.0f))
                fail("field '" + element + "' must be a positive number");
        }
        return result;
    }

    float ModelReader::float32(const ordered_json &value, const std::string &path) const
    {
        if (!value.is_number())
            fail("field '" + path + "' must be a number, found " + value.type_name());
        const double d = value.get<double>();
        if (!std::isfinite(d) || std::abs(d) > static_cast<double>(std::numeric_limits<float>::max()))
            fail("field '" + path + "' must be a finite float32 number, found " + value.dump());
        return static_cast<float>(d);
    }

    PredictionTask ModelReader::task(const ordered_json &j) const
    {
        try
        {
            return predictionTaskFromString(string(j, "task"));
        }
        catch (const Error &e)
        {
            fail(e.what());
        }
    }

    std::vector<std::string> ModelReader::planners(const ordered_json &j) const
    {
        const ordered_json &list = at(j, "planners");
        if (!list.is_array() || list.empty())
            fail("field 'planners' must be a non-empty array of names");
        std::vector<std::string> names;
        for (const auto &p : list)
        {
            if (!p.is_string() || p.get<std::string>().empty())
                fail("field 'planners' must hold non-empty names");
            if (std::find(names.begin(), names.end(), p.get<std::string>()) != names.end())
                fail("field 'planners' names '" + p.get<std::string>() + "' twice");
            names.push_back(p.get<std::string>());
        }
        return names;
    }

    std::string ModelReader::object(const ordered_json &j, const char *key) const
    {
        const ordered_json &v = at(j, key);
        if (!v.is_object())
            fail(std::string("field '") + key + "' must be an object");
        return v.dump();
    }

    void ModelReader::requireAffordable(const std::vector<std::vector<int>> &chains) const
    {
        constexpr double kMaxWeights = 1e8;
        double weights = 0.0;
        for (const std::vector<int> &chain : chains)
            for (std::size_t i = 1; i < chain.size(); ++i)
                weights += static_cast<double>(chain[i - 1]) * static_cast<double>(chain[i]);
        if (weights > kMaxWeights)
            fail("field 'architecture' describes a network of more than 100000000 weights");
    }

    void ModelReader::requireParameterCount(const ordered_json &p, std::size_t expected) const
    {
        const ordered_json &count = at(p, "count", "parameters.");
        if (!count.is_number_unsigned() || count.get<std::size_t>() != expected)
            fail("field 'parameters.count' does not match the architecture (" + std::to_string(expected) +
                 " parameters)");
    }

    std::vector<float> ModelReader::base64Floats(const ordered_json &j, const char *key, std::size_t count,
                                                 const std::string &path) const
    {
        const std::string text = string(j, key, path);
        const std::size_t bytes = 4 * count;
        if (text.size() != (bytes + 2) / 3 * 4)
            fail("field '" + path + key + "' must be base64 of " + std::to_string(count) +
                 " float32 values (" + std::to_string((bytes + 2) / 3 * 4) + " characters, found " +
                 std::to_string(text.size()) + ")");
        const std::size_t padding = (3 - bytes % 3) % 3;
        std::vector<unsigned char> raw;
        raw.reserve(bytes);
        for (std::size_t i = 0; i < text.size(); i += 4)
        {
            std::uint32_t group = 0;
            for (std::size_t k = 0; k < 4; ++k)
            {
                const char c = text[i + k];
                const bool padded = i + 4 == text.size() && k >= 4 - padding;
                const int digit = padded ? (c == '=' ? 0 : -1) : base64Digit(c);
                if (digit < 0)
                    fail("field '" + path + key + "' is not valid base64 at character " +
                         std::to_string(i + k));
                group = (group << 6) | static_cast<std::uint32_t>(digit);
            }
            for (int k = 0; k < 3 && raw.size() < bytes; ++k)
                raw.push_back(static_cast<unsigned char>(group >> (16 - 8 * k)));
        }
        std::vector<float> values(count);
        for (std::size_t i = 0; i < count; ++i)
        {
            std::uint32_t bits = 0;
            for (int k = 0; k < 4; ++k)
                bits |= static_cast<std::uint32_t>(raw[4 * i + static_cast<std::size_t>(k)]) << (8 * k);
            std::memcpy(&values[i], &bits, sizeof bits);
            if (!std::isfinite(values[i]))
                fail("field '" + path + key + "': value " + std::to_string(i) + " is not a finite number");
        }
        return values;
    }
} // namespace ompl_portfolio
