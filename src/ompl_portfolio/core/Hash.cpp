// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_portfolio/core/Hash.h"

#include <cstdio>

namespace ompl_portfolio
{
    std::uint64_t fnv1a64(std::string_view bytes, std::uint64_t seed)
    {
        std::uint64_t h = seed;
        for (unsigned char c : bytes)
        {
            h ^= c;
            h *= 0x100000001b3ULL;
        }
        return h;
    }

    std::uint64_t mix64(std::uint64_t z)
    {
        z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
        z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
        return z ^ (z >> 31);
    }

    std::string toHex(std::uint64_t value)
    {
        char buffer[17];
        std::snprintf(buffer, sizeof buffer, "%016llx", static_cast<unsigned long long>(value));
        return buffer;
    }
} // namespace ompl_portfolio
