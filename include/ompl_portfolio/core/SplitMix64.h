// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <cmath>
#include <cstdint>

namespace ompl_portfolio
{
    /// SplitMix64 (Steele, Lea, Flood 2014): tiny and fully specified, so seeded streams are the
    /// same on every platform and standard library (the distributions of <random> are not).
    class SplitMix64
    {
    public:
        explicit SplitMix64(std::uint64_t state) : state_(state) {}

        std::uint64_t next()
        {
            std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ULL);
            z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
            z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
            return z ^ (z >> 31);
        }

        /// Uniform in [0, 1) with 53 random bits.
        double unit() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }

        double uniform(double lo, double hi) { return lo + (hi - lo) * unit(); }

        /// Uniform integer in [lo, hi] (inclusive; the modulo bias is below 2^-50 for our ranges).
        int integer(int lo, int hi)
        {
            return lo + static_cast<int>(next() % static_cast<std::uint64_t>(hi - lo + 1));
        }

        /// Angle in (-pi, pi].
        double angle() { return M_PI - 2.0 * M_PI * unit(); }

        /// Standard normal (Box-Muller; one draw per call, the pair's second half is dropped).
        double normal()
        {
            const double u1 = 1.0 - unit(); // in (0, 1], so log() is finite
            const double u2 = unit();
            return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
        }

    private:
        std::uint64_t state_;
    };
} // namespace ompl_portfolio
