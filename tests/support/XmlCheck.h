// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <cctype>
#include <string>
#include <vector>

namespace ompl_portfolio::test
{
    /// What is wrong with `xml` as a well-formed XML document (empty if nothing): one root
    /// element, properly nested and closed tags, quoted and unique attributes, no raw '<' or
    /// stray '&' in text or attribute values. Enough to check our SVG writer; not a full parser
    /// (no DTDs, CDATA or comments, which it never writes).
    inline std::string xmlProblem(const std::string &xml)
    {
        std::size_t i = 0;
        const auto at = [&](std::size_t pos) { return " at offset " + std::to_string(pos); };
        const auto checkText = [&](std::size_t from, std::size_t to) -> std::string
        {
            for (std::size_t k = from; k < to; ++k)
            {
                if (xml[k] == '<')
                    return "raw '<'" + at(k);
                if (xml[k] != '&')
                    continue;
                const std::size_t end = xml.find(';', k);
                if (end == std::string::npos || end > to)
                    return "unterminated entity" + at(k);
                const std::string entity = xml.substr(k + 1, end - k - 1);
                if (entity != "amp" && entity != "lt" && entity != "gt" && entity != "quot" &&
                    entity != "apos" && !(entity.size() > 1 && entity[0] == '#'))
                    return "unknown entity '&" + entity + ";'" + at(k);
            }
            return "";
        };
        if (xml.compare(0, 5, "<?xml") == 0)
        {
            i = xml.find("?>");
            if (i == std::string::npos)
                return "unterminated XML declaration";
            i += 2;
        }
        std::vector<std::string> open;
        bool rootSeen = false;
        while (i < xml.size())
        {
            const std::size_t lt = xml.find('<', i);
            const std::size_t textEnd = lt == std::string::npos ? xml.size() : lt;
            if (open.empty() && xml.find_first_not_of(" \t\r\n", i) < textEnd)
                return "text outside the root element" + at(i);
            if (const std::string problem = checkText(i, textEnd); !problem.empty())
                return problem;
            if (lt == std::string::npos)
                break;
            i = lt + 1;
            const bool closing = i < xml.size() && xml[i] == '/';
            if (closing)
                ++i;
            const std::size_t nameStart = i;
            while (i < xml.size() && (std::isalnum(static_cast<unsigned char>(xml[i])) || xml[i] == '-' ||
                                      xml[i] == '_' || xml[i] == ':' || xml[i] == '.'))
                ++i;
            const std::string name = xml.substr(nameStart, i - nameStart);
            if (name.empty())
                return "tag without a name" + at(lt);
            std::vector<std::string> attributes;
            bool selfClosing = false;
            while (true)
            {
                while (i < xml.size() && std::isspace(static_cast<unsigned char>(xml[i])))
                    ++i;
                if (i >= xml.size())
                    return "unterminated tag <" + name + ">" + at(lt);
                if (xml[i] == '>')
                {
                    ++i;
                    break;
                }
                if (xml[i] == '/' && i + 1 < xml.size() && xml[i + 1] == '>' && !closing)
                {
                    selfClosing = true;
                    i += 2;
                    break;
                }
                if (closing)
                    return "attributes in closing tag </" + name + ">" + at(i);
                const std::size_t attrStart = i;
                while (i < xml.size() && xml[i] != '=' && !std::isspace(static_cast<unsigned char>(xml[i])) &&
                       xml[i] != '>')
                    ++i;
                const std::string attribute = xml.substr(attrStart, i - attrStart);
                if (attribute.empty() || i >= xml.size() || xml[i] != '=' || i + 1 >= xml.size() ||
                    (xml[i + 1] != '"' && xml[i + 1] != '\''))
                    return "attribute '" + attribute + "' of <" + name + "> is not name=\"value\"" +
                           at(attrStart);
                for (const std::string &seen : attributes)
                    if (seen == attribute)
                        return "duplicate attribute '" + attribute + "' in <" + name + ">" + at(attrStart);
                attributes.push_back(attribute);
                const char quote = xml[i + 1];
                const std::size_t valueEnd = xml.find(quote, i + 2);
                if (valueEnd == std::string::npos)
                    return "unterminated attribute value" + at(i);
                if (const std::string problem = checkText(i + 2, valueEnd); !problem.empty())
                    return problem;
                i = valueEnd + 1;
            }
            if (closing)
            {
                if (open.empty() || open.back() != name)
                    return "closing </" + name + "> does not match <" + (open.empty() ? "" : open.back()) +
                           ">" + at(lt);
                open.pop_back();
            }
            else
            {
                if (open.empty() && rootSeen)
                    return "second root element <" + name + ">" + at(lt);
                rootSeen = true;
                if (!selfClosing)
                    open.push_back(name);
            }
        }
        if (!open.empty())
            return "element <" + open.back() + "> is never closed";
        if (!rootSeen)
            return "no root element";
        return "";
    }

    /// How often `needle` occurs in `text`.
    inline std::size_t occurrences(const std::string &text, const std::string &needle)
    {
        std::size_t count = 0;
        for (std::size_t pos = text.find(needle); pos != std::string::npos; pos = text.find(needle, pos + 1))
            ++count;
        return count;
    }
} // namespace ompl_portfolio::test
