#pragma once
// A sparse cell grid over space for the start-up placement checks (random fill, starting
// overlaps): cells of a given size, keyed by their coordinates packed into one 64-bit hash key.
#include <array>
#include <cmath>
#include <cstdint>

#include "sim/physics/vector.hpp"

namespace sandpile::hashed_cells {

inline std::array<std::int64_t, 3> cell_of(const Vec3& x, double cell_size) {
  return {std::int64_t(std::floor(x.x() / cell_size)), std::int64_t(std::floor(x.y() / cell_size)),
          std::int64_t(std::floor(x.z() / cell_size))};
}

// 21 bits per coordinate: distinct for grids up to two million cells along each axis.
inline std::uint64_t key(const std::array<std::int64_t, 3>& c) {
  return (std::uint64_t(c[0] & 0x1FFFFF) << 42) | (std::uint64_t(c[1] & 0x1FFFFF) << 21) |
         std::uint64_t(c[2] & 0x1FFFFF);
}

}  // namespace sandpile::hashed_cells
