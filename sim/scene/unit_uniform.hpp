#pragma once
// The one source of randomness of a scene's start: a uniform number in [0, 1) from the top 53
// bits of mt19937_64. The same on every standard library, unlike std::uniform_real_distribution
// (or any std::*_distribution), so a seed means the same fill and the same sizes everywhere.
#include <random>

namespace sandpile {

inline double unit_uniform(std::mt19937_64& engine) { return double(engine() >> 11) * 0x1.0p-53; }

}  // namespace sandpile
