// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_portfolio/core/FileIO.h"

#include "ompl_portfolio/core/Error.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <unistd.h>

namespace ompl_portfolio
{
    std::string readFile(const std::string &path, const std::string &what)
    {
        std::error_code error;
        if (std::filesystem::is_directory(path, error))
            throw Error("cannot read " + what + " '" + path + "': it is a directory");
        std::ifstream in(path, std::ios::binary);
        if (!in)
            throw Error("cannot read " + what + " '" + path + "': " + std::strerror(errno));
        std::ostringstream bytes;
        bytes << in.rdbuf();
        if (in.bad())
            throw Error("cannot read " + what + " '" + path + "': read failed");
        return bytes.str();
    }

    void writeFileAtomically(const std::string &path, const std::string &bytes, const std::string &what)
    {
        const std::string temporary = path + ".tmp." + std::to_string(::getpid());
        {
            std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
            if (!out)
                throw Error("cannot write " + what + " '" + path + "': " + std::strerror(errno));
            out << bytes;
            out.flush();
            if (!out)
            {
                std::remove(temporary.c_str());
                throw Error("cannot write " + what + " '" + path + "': write failed");
            }
        }
        if (std::rename(temporary.c_str(), path.c_str()) != 0)
        {
            const std::string reason = std::strerror(errno);
            std::remove(temporary.c_str());
            throw Error("cannot write " + what + " '" + path + "': " + reason);
        }
    }
} // namespace ompl_portfolio
