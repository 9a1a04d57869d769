// SPDX-License-Identifier: BSD-3-Clause
// ctest IncludeLayers: every #include of a project header in src/ and include/ must run from a
// layer to the same or a lower one. The order is read from CONTRIBUTING.md (the line
// "include layers (lowest first): ..."), so the document and the check cannot drift apart.
// Usage: include_layers SOURCE_DIR. Prints one line per violation, FILE:LINE: ..., exits 1.
// Plain C++17 and no project code: the checker must not depend on what it checks.
#include <filesystem>
#include <fstream>
#include <iostream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace
{
    constexpr const char *kOrderLine = "include layers (lowest first):";

    std::string trim(const std::string &s)
    {
        const auto b = s.find_first_not_of(" \t`");
        const auto e = s.find_last_not_of(" \t`");
        return b == std::string::npos ? "" : s.substr(b, e - b + 1);
    }

    /// The layers of CONTRIBUTING.md, lowest first; '|' (the runtime/tools library boundary)
    /// separates like ','.
    std::vector<std::string> readLayers(const fs::path &contributing)
    {
        std::ifstream in(contributing);
        if (!in)
            throw std::runtime_error(contributing.string() + ": cannot read");
        std::string line;
        while (std::getline(in, line))
        {
            const auto at = line.find(kOrderLine);
            if (at == std::string::npos)
                continue;
            std::string list = line.substr(at + std::string(kOrderLine).size());
            for (char &c : list)
                if (c == '|')
                    c = ',';
            std::vector<std::string> layers;
            std::stringstream items(list);
            std::string item;
            while (std::getline(items, item, ','))
                if (!trim(item).empty())
                    layers.push_back(trim(item));
            if (layers.empty())
                break;
            return layers;
        }
        throw std::runtime_error(contributing.string() + ": no line \"" + kOrderLine + " a, b, ...\"");
    }

    /// Index of the layer of `path` (relative to src/ompl_portfolio, include/ompl_portfolio or
    /// src/): the longest layer folder it lies in, or -1.
    int layerOf(const std::string &path, const std::vector<std::string> &layers)
    {
        int best = -1;
        std::size_t bestLength = 0;
        for (std::size_t i = 0; i < layers.size(); ++i)
        {
            const std::string prefix = layers[i] + "/";
            if (path.compare(0, prefix.size(), prefix) == 0 && prefix.size() > bestLength)
            {
                best = static_cast<int>(i);
                bestLength = prefix.size();
            }
        }
        return best;
    }

    /// `file` relative to the first of `roots` it lies under ("" if none).
    std::string relativeToRoots(const fs::path &file, const std::vector<fs::path> &roots)
    {
        const fs::path normal = file.lexically_normal();
        for (const fs::path &root : roots)
        {
            const fs::path rel = normal.lexically_relative(root);
            if (!rel.empty() && *rel.begin() != "..")
                return rel.generic_string();
        }
        return "";
    }
} // namespace

int main(int argc, char **argv)
{
    if (argc != 2)
    {
        std::cerr << "usage: include_layers SOURCE_DIR\n";
        return 2;
    }
    const fs::path source = fs::path(argv[1]).lexically_normal();
    std::vector<std::string> layers;
    try
    {
        layers = readLayers(source / "CONTRIBUTING.md");
    }
    catch (const std::exception &e)
    {
        std::cerr << "include_layers: " << e.what() << "\n";
        return 2;
    }
    // Where a project header or source can live, most specific first.
    const std::vector<fs::path> roots = {source / "src" / "ompl_portfolio",
                                         source / "include" / "ompl_portfolio", source / "src"};
    const std::regex include(R"(^\s*#\s*include\s*([<"])([^>"]+)[>"])");
    std::size_t files = 0, includes = 0, violations = 0;
    for (const char *top : {"src", "include"})
        for (const auto &entry : fs::recursive_directory_iterator(source / top))
        {
            const std::string ext = entry.path().extension().string();
            if (!entry.is_regular_file() || (ext != ".h" && ext != ".hpp" && ext != ".cpp"))
                continue;
            ++files;
            const std::string fileRel = relativeToRoots(entry.path(), roots);
            const std::string shown = entry.path().lexically_relative(source).generic_string();
            const int fileLayer = layerOf(fileRel, layers);
            if (fileLayer < 0)
            {
                std::cout << shown << ":1: folder of '" << fileRel << "' is in no layer of CONTRIBUTING.md\n";
                ++violations;
                continue;
            }
            std::ifstream in(entry.path());
            std::string line;
            for (int number = 1; std::getline(in, line); ++number)
            {
                std::smatch m;
                if (!std::regex_search(line, m, include))
                    continue;
                const std::string target = m[2];
                std::string targetRel;
                if (target.rfind("ompl_portfolio/", 0) == 0)
                    targetRel = target.substr(std::string("ompl_portfolio/").size());
                else if (m[1] == "\"" && fs::exists(entry.path().parent_path() / target))
                    targetRel = relativeToRoots(entry.path().parent_path() / target, roots); // private header
                else
                    continue; // a third-party or standard header
                ++includes;
                const int targetLayer = layerOf(targetRel, layers);
                if (targetLayer < 0)
                {
                    std::cout << shown << ":" << number << ": includes '" << target
                              << "', whose folder is in no layer of CONTRIBUTING.md\n";
                    ++violations;
                }
                else if (targetLayer > fileLayer)
                {
                    std::cout << shown << ":" << number << ": layer '" << layers[fileLayer] << "' includes '"
                              << target << "' of the higher layer '" << layers[targetLayer] << "'\n";
                    ++violations;
                }
            }
        }
    std::cout << files << " files, " << includes << " project includes, " << violations << " violations\n";
    return violations == 0 && files > 0 ? 0 : 1;
}
