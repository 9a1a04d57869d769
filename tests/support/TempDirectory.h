// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <string>

namespace ompl_portfolio::test
{
    /// A fresh directory under /tmp (made with mkdtemp), removed with everything in it on
    /// destruction, so tests never see each other's files.
    class TempDirectory
    {
    public:
        TempDirectory();
        ~TempDirectory();
        TempDirectory(const TempDirectory &) = delete;
        TempDirectory &operator=(const TempDirectory &) = delete;

        const std::string &path() const { return path_; }
        /// Path of a file inside the directory.
        std::string file(const std::string &name) const { return path_ + "/" + name; }

    private:
        std::string path_;
    };

    /// The whole content of a file; throws std::runtime_error if it cannot be read.
    std::string readBytes(const std::string &path);
    /// Replace a file's content; throws std::runtime_error on failure.
    void writeBytes(const std::string &path, const std::string &bytes);
    bool fileExists(const std::string &path);
} // namespace ompl_portfolio::test
