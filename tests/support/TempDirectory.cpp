// SPDX-License-Identifier: BSD-3-Clause
#include "support/TempDirectory.h"

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace ompl_portfolio::test
{
    TempDirectory::TempDirectory()
    {
        std::string pattern = "/tmp/ompl_portfolio_test.XXXXXX";
        std::vector<char> buffer(pattern.begin(), pattern.end());
        buffer.push_back('\0');
        if (::mkdtemp(buffer.data()) == nullptr)
            throw std::runtime_error(std::string("mkdtemp failed: ") + std::strerror(errno));
        path_ = buffer.data();
    }

    TempDirectory::~TempDirectory()
    {
        std::error_code ignored;
        std::filesystem::remove_all(path_, ignored);
    }

    std::string readBytes(const std::string &path)
    {
        std::ifstream in(path, std::ios::binary);
        if (!in)
            throw std::runtime_error("cannot read '" + path + "'");
        std::ostringstream content;
        content << in.rdbuf();
        return content.str();
    }

    void writeBytes(const std::string &path, const std::string &bytes)
    {
        std::ofstream out(path, std::ios::binary | std::ios::trunc);
        out << bytes;
        out.flush();
        if (!out)
            throw std::runtime_error("cannot write '" + path + "'");
    }

    bool fileExists(const std::string &path)
    {
        std::error_code ignored;
        return std::filesystem::exists(path, ignored);
    }
} // namespace ompl_portfolio::test
