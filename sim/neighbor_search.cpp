#include "sim/neighbor_search.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>

namespace sandpile {
namespace {

// A uniform grid over the particles' bounding box. Cells are at least `min_cell_size` wide and
// grow when a stray particle would otherwise make the grid huge.
struct CellGrid {
  Vec3 origin;
  double cell_size;
  std::array<std::int64_t, 3> dims;

  CellGrid(const std::vector<Vec3>& positions, double min_cell_size) {
    Vec3 lo = Vec3::Constant(0.0), hi = Vec3::Constant(0.0);
    if (!positions.empty()) lo = hi = positions.front();
    for (const Vec3& x : positions) {
      lo = lo.cwiseMin(x);
      hi = hi.cwiseMax(x);
    }
    origin = lo;
    cell_size = min_cell_size;
    const double max_cells = 8.0 * double(positions.size()) + 1024.0;
    for (;;) {
      for (int k = 0; k < 3; ++k) dims[k] = std::int64_t((hi[k] - lo[k]) / cell_size) + 1;
      if (double(dims[0]) * double(dims[1]) * double(dims[2]) <= max_cells) break;
      cell_size *= 1.25;
    }
  }
  std::array<std::int64_t, 3> coordinates(const Vec3& x) const {
    std::array<std::int64_t, 3> c;
    for (int k = 0; k < 3; ++k) {
      c[k] = std::clamp<std::int64_t>(std::int64_t((x[k] - origin[k]) / cell_size), 0, dims[k] - 1);
    }
    return c;
  }
  std::int64_t index(const std::array<std::int64_t, 3>& c) const {
    return c[0] + dims[0] * (c[1] + dims[1] * c[2]);
  }
  std::int64_t count() const { return dims[0] * dims[1] * dims[2]; }
};

double largest_radius(const ParticleArrays& particles) {
  double r = 0.0;
  for (double x : particles.radius) r = std::max(r, x);
  return r;
}

}  // namespace

void sort_by_cell(ParticleArrays& particles, double cell_size, const std::vector<bool>& keep) {
  const CellGrid grid(particles.position, cell_size);
  std::vector<std::int64_t> cell(particles.size());
  std::vector<std::uint32_t> count(grid.count() + 1, 0);
  for (std::size_t p = 0; p < particles.size(); ++p) {
    cell[p] = grid.index(grid.coordinates(particles.position[p]));
    if (keep[p]) ++count[cell[p] + 1];
  }
  for (std::int64_t c = 0; c < grid.count(); ++c) count[c + 1] += count[c];
  std::vector<std::uint32_t> order(count.back());
  for (std::size_t p = 0; p < particles.size(); ++p) {  // stable: equal cells keep their order
    if (keep[p]) order[count[cell[p]]++] = std::uint32_t(p);
  }
  particles.reorder(order);
}

void find_pair_candidates(const ParticleArrays& particles, double skin, ContactList& pairs) {
  pairs.clear();
  const std::size_t n = particles.size();
  if (n == 0) return;
  const CellGrid grid(particles.position, 2.0 * largest_radius(particles) + skin);
  std::vector<std::uint32_t> start(grid.count() + 1, 0), members(n);
  std::vector<std::int64_t> cell(n);
  for (std::size_t p = 0; p < n; ++p) {
    cell[p] = grid.index(grid.coordinates(particles.position[p]));
    ++start[cell[p] + 1];
  }
  for (std::int64_t c = 0; c < grid.count(); ++c) start[c + 1] += start[c];
  std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
  for (std::size_t p = 0; p < n; ++p) members[fill[cell[p]]++] = std::uint32_t(p);

  std::vector<std::uint32_t> found;
  for (std::uint32_t i = 0; i < n; ++i) {
    const auto c = grid.coordinates(particles.position[i]);
    found.clear();
    for (std::int64_t dz = -1; dz <= 1; ++dz) {
      for (std::int64_t dy = -1; dy <= 1; ++dy) {
        for (std::int64_t dx = -1; dx <= 1; ++dx) {
          const std::array<std::int64_t, 3> nc{c[0] + dx, c[1] + dy, c[2] + dz};
          if (nc[0] < 0 || nc[1] < 0 || nc[2] < 0 || nc[0] >= grid.dims[0] ||
              nc[1] >= grid.dims[1] || nc[2] >= grid.dims[2]) {
            continue;
          }
          const std::int64_t k = grid.index(nc);
          for (std::uint32_t m = start[k]; m < start[k + 1]; ++m) {
            const std::uint32_t j = members[m];
            if (j <= i) continue;
            const double reach = particles.radius[i] + particles.radius[j] + skin;
            if ((particles.position[j] - particles.position[i]).squaredNorm() < reach * reach) {
              found.push_back(j);
            }
          }
        }
      }
    }
    std::sort(found.begin(), found.end());  // a fixed order, whatever the cell layout
    for (std::uint32_t j : found) {
      pairs.particle.push_back(i);
      pairs.other.push_back(j);
    }
  }
}

void find_wall_candidates(const ParticleArrays& particles, const std::vector<Wall>& walls,
                          double time, double skin, ContactList& wall_contacts) {
  wall_contacts.clear();
  for (std::uint32_t p = 0; p < particles.size(); ++p) {
    for (std::uint32_t w = 0; w < walls.size(); ++w) {
      if (!is_active(walls[w], time)) continue;
      // Edge cover is ignored here: it can change before the next rebuild.
      const auto touch = closest_point(walls[w], particles.position[p], false);
      if (touch && touch->distance < particles.radius[p] + skin) {
        wall_contacts.particle.push_back(p);
        wall_contacts.other.push_back(w);
      }
    }
  }
}

}  // namespace sandpile
