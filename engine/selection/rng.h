// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <cstdint>

namespace sc {

/// xoshiro256** seeded through SplitMix64: the same seed gives the same
/// sequence on every platform and compiler, which the standard library's
/// distributions do not promise.
///
/// Thread safety: none; give each thread its own Rng (seed them apart).
class Rng
{
public:
    explicit Rng(std::uint64_t seed = 0);

    std::uint64_t next();
    /// Uniform in [0, 1) with 53 random bits.
    double uniform() { return double(next() >> 11) * 0x1.0p-53; }

private:
    std::uint64_t mState[4];
};

} // namespace sc
