#pragma once
// The spheres placed so far at the start of a run or by an insertion, in a sparse grid of cells
// no smaller than the largest diameter, so a candidate sphere is checked against the spheres of
// its 27 neighbouring cells only.
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "sim/physics/vector.hpp"
#include "sim/scene/hashed_cells.hpp"

namespace sandpile {

class OccupancyGrid {
 public:
  explicit OccupancyGrid(double cell) : cell_(cell) {}
  void add(const Vec3& x, double r) {
    centres_.push_back(x);
    radii_.push_back(r);
    cells_[key(cell_of(x))].push_back(centres_.size() - 1);
  }
  bool overlaps(const Vec3& x, double r) const {
    const auto c = cell_of(x);
    for (int dz = -1; dz <= 1; ++dz)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          auto it = cells_.find(key({c[0] + dx, c[1] + dy, c[2] + dz}));
          if (it == cells_.end()) continue;
          for (std::size_t k : it->second) {
            const double reach = r + radii_[k];
            if ((centres_[k] - x).squaredNorm() < reach * reach) return true;
          }
        }
    return false;
  }

 private:
  std::array<std::int64_t, 3> cell_of(const Vec3& x) const { return hashed_cells::cell_of(x, cell_); }
  static std::uint64_t key(const std::array<std::int64_t, 3>& c) { return hashed_cells::key(c); }
  double cell_;
  std::vector<Vec3> centres_;
  std::vector<double> radii_;
  std::unordered_map<std::uint64_t, std::vector<std::size_t>> cells_;
};

}  // namespace sandpile
