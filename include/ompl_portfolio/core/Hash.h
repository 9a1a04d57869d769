// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

namespace ompl_portfolio
{
    /// 64-bit FNV-1a: a stable, platform-independent content fingerprint (not cryptographic).
    std::uint64_t fnv1a64(std::string_view bytes, std::uint64_t seed = 0xcbf29ce484222325ULL);

    /// SplitMix64's finaliser: spreads every input bit over all output bits, so hash % N and
    /// the high bits of a hash are uniform even for keys that differ in one character.
    std::uint64_t mix64(std::uint64_t value);

    /// The fingerprint as 16 lower-case hex digits.
    std::string toHex(std::uint64_t value);
} // namespace ompl_portfolio
