// SPDX-License-Identifier: BSD-3-Clause
// Runs a fuzz target on files without libFuzzer: ctest replays the committed corpora and the
// minimised crashers (fuzz/regressions/) in every build, so a fixed finding stays fixed.
#include "FuzzTarget.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <vector>

int main(int argc, char **argv)
{
    std::size_t inputs = 0;
    for (int a = 1; a < argc; ++a)
    {
        std::vector<std::filesystem::path> files;
        if (std::filesystem::is_directory(argv[a]))
        {
            for (const auto &entry : std::filesystem::directory_iterator(argv[a]))
                if (entry.is_regular_file())
                    files.push_back(entry.path());
        }
        else if (std::filesystem::exists(argv[a]))
            files.emplace_back(argv[a]);
        std::sort(files.begin(), files.end());
        for (const auto &file : files)
        {
            std::ifstream in(file, std::ios::binary);
            const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
            LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t *>(bytes.data()), bytes.size());
            ++inputs;
        }
    }
    std::printf("replayed %zu inputs\n", inputs);
    return inputs > 0 ? 0 : 1;
}
