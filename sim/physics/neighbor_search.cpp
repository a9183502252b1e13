#include "sim/physics/neighbor_search.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <utility>

#include <omp.h>

#include "sim/physics/parallel.hpp"

namespace sandpile {
CellGrid::CellGrid(std::span<const Vec3> positions, double min_cell_size) {
  Vec3 lo = Vec3::Zero(), hi = Vec3::Zero();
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
  // The longest axis slowest (z on a tie, then y); of the other two the lower-numbered runs fastest.
  slow_axis = 2;
  for (int k : {1, 0}) {
    if (dims[k] > dims[slow_axis]) slow_axis = k;
  }
  run_axis = slow_axis == 0 ? 1 : 0;
  middle_axis = 3 - slow_axis - run_axis;
}

std::array<std::int64_t, 3> CellGrid::coordinates(const Vec3& x) const {
  std::array<std::int64_t, 3> c;
  for (int k = 0; k < 3; ++k) {
    c[k] = std::clamp<std::int64_t>(std::int64_t((x[k] - origin[k]) / cell_size), 0, dims[k] - 1);
  }
  return c;
}

CellIndex sort_by_cell(ParticleArrays& particles, double cell_size, const std::vector<bool>& keep) {
  CellIndex index{CellGrid(particles.position, cell_size), {}};
  const CellGrid& grid = index.grid;
  std::vector<std::int64_t> cell(particles.size());
  index.cell_start.assign(grid.count() + 1, 0);
  for (std::size_t p = 0; p < particles.size(); ++p) {
    cell[p] = grid.index(grid.coordinates(particles.position[p]));
    if (keep[p]) ++index.cell_start[cell[p] + 1];
  }
  for (std::int64_t c = 0; c < grid.count(); ++c) index.cell_start[c + 1] += index.cell_start[c];
  std::vector<std::uint32_t> fill(index.cell_start.begin(), index.cell_start.end() - 1);
  std::vector<std::uint32_t> order(index.cell_start.back());
  for (std::size_t p = 0; p < particles.size(); ++p) {  // stable: equal cells keep their order
    if (keep[p]) order[fill[cell[p]]++] = std::uint32_t(p);
  }
  particles.reorder(order);
  return index;
}

namespace {

// Runs find(begin, end, i_out, j_out) over every row in parallel, each thread over one
// contiguous block of rows [begin, end) into its own buffers, then joins the buffers in block
// order: the list is the one a single thread would build, whatever the thread count.
template <class Find>
void collect_in_row_order(std::size_t rows, ContactList& out, Find find) {
  out.clear();
  const std::int64_t n = std::int64_t(rows);
  const int threads = n >= kMinParallelLoop ? omp_get_max_threads() : 1;
  std::vector<std::vector<std::uint32_t>> firsts(threads), seconds(threads);
  in_team(threads, [&] {
    const std::int64_t team = team_size(), rank = team_rank();
    // Filled in this thread's own vectors, moved to the shared ones at the end: the shared
    // vectors' ends lie in one cache line, which every append would pass between the cores.
    std::vector<std::uint32_t> own_firsts, own_seconds;
    find(std::uint32_t(n * rank / team), std::uint32_t(n * (rank + 1) / team), own_firsts, own_seconds);
    firsts[rank] = std::move(own_firsts);
    seconds[rank] = std::move(own_seconds);
  });
  // Joined in block order, each thread copying its own block, so the list's rows start in the
  // cache of the core that found them (and will evaluate them).
  std::vector<std::size_t> offset(threads + 1, 0);
  for (int t = 0; t < threads; ++t) offset[t + 1] = offset[t] + firsts[t].size();
  out.particle.resize(offset[threads]);
  out.other.resize(offset[threads]);
  in_team(threads, [&] {
    for (int t = team_rank(); t < threads; t += team_size()) {  // every block, whatever the team
      std::copy(firsts[t].begin(), firsts[t].end(), out.particle.begin() + std::int64_t(offset[t]));
      std::copy(seconds[t].begin(), seconds[t].end(), out.other.begin() + std::int64_t(offset[t]));
    }
  });
}

// Room for `more` entries past `used` in both vectors, grown geometrically: the search writes
// through pointers and counts what it keeps, so the vectors' sizes are only their capacity.
inline void make_room(std::vector<std::uint32_t>& firsts, std::vector<std::uint32_t>& seconds, std::size_t used,
                      std::size_t more) {
  if (used + more <= seconds.size()) return;
  const std::size_t size = std::max(2 * seconds.size(), used + more + 1024);
  firsts.resize(size);
  seconds.resize(size);
}

}  // namespace

void find_pair_candidates(const ParticleArrays& particles, const CellIndex& cells, double skin, ContactList& pairs) {
  if (cells.cell_start.empty() || cells.cell_start.back() != particles.size()) {
    throw std::invalid_argument("find_pair_candidates: the cell index holds " +
                                std::to_string(cells.cell_start.empty() ? 0 : cells.cell_start.back()) +
                                " rows, the particles " + std::to_string(particles.size()));
  }
  const CellGrid& grid = cells.grid;
  // The rows of a cell are contiguous after sort_by_cell, and cells that differ only along the
  // run axis are neighbours in the numbering, so the three cells at r - 1, r, r + 1 of one (m, s)
  // (middle and slow axes) are one run of rows. Only runs that can hold a row above i are
  // visited: (m, s), (m + 1, s) and the three of s + 1, in increasing cell order, which makes each
  // row's candidates come out sorted. The runs are those of the row's cell, found once per cell
  // from the index (every row of a cell shares them) rather than from each row's position.
  constexpr std::array<std::array<std::int64_t, 2>, 5> kRunsAbove{{{0, 0}, {1, 0}, {-1, 1}, {0, 1}, {1, 1}}};
  const int r = grid.run_axis, m = grid.middle_axis, s = grid.slow_axis;
  const Vec3* position = particles.position.data();
  const double* radius = particles.radius.data();
  const std::uint32_t* const cell_start = cells.cell_start.data();
  collect_in_row_order(particles.size(), pairs, [&](std::uint32_t begin, std::uint32_t end,
                                                    std::vector<std::uint32_t>& firsts,
                                                    std::vector<std::uint32_t>& seconds) {
    if (begin >= end) return;
    // The cell of row `begin`: the last one that starts at or before it (empty cells start where
    // the next one does).
    std::int64_t cell = std::upper_bound(cells.cell_start.begin(), cells.cell_start.end(), begin) -
                        cells.cell_start.begin() - 1;
    std::size_t used = 0;
    for (std::uint32_t i = begin; i < end; ++cell) {
      const std::uint32_t cell_end = std::min(cell_start[cell + 1], end);
      if (i >= cell_end) continue;
      const auto c = grid.coordinates_of(cell);
      auto low = c, high = c;
      low[r] = std::max<std::int64_t>(c[r] - 1, 0), high[r] = std::min(c[r] + 1, grid.dims[r] - 1);
      std::array<std::uint32_t, 5> run_begin{}, run_end{};
      std::size_t longest = 0;  // the most rows one row of this cell can take
      for (std::size_t k = 0; k < kRunsAbove.size(); ++k) {
        const auto [dm, ds] = kRunsAbove[k];
        low[m] = high[m] = c[m] + dm, low[s] = high[s] = c[s] + ds;
        if (low[m] < 0 || low[m] >= grid.dims[m] || low[s] >= grid.dims[s]) continue;  // run_end 0: empty
        run_begin[k] = cell_start[grid.index(low)];
        run_end[k] = cell_start[grid.index(high) + 1];
        longest += run_end[k] - std::min(run_begin[k], run_end[k]);
      }
      for (; i < cell_end; ++i) {
        make_room(firsts, seconds, used, longest);
        std::uint32_t* const out_i = firsts.data() + used;
        std::uint32_t* const out_j = seconds.data() + used;
        const Vec3 centre = position[i];
        const double own_reach = radius[i] + skin;
        std::size_t near = 0;
        for (std::size_t k = 0; k < kRunsAbove.size(); ++k) {
          // Every row of the run is written, and only the near ones are counted: no branch on
          // the test, which a few in seven pass at random.
          for (std::uint32_t j = std::max(run_begin[k], i + 1); j < run_end[k]; ++j) {
            const double reach = own_reach + radius[j];
            out_i[near] = i;
            out_j[near] = j;
            near += (position[j] - centre).squaredNorm() < reach * reach ? 1 : 0;
          }
        }
        used += near;
      }
    }
    firsts.resize(used);
    seconds.resize(used);
  });
}

void count_touching(const ParticleArrays& particles, ContactList& pairs) {
  pairs.touching_before.assign(pairs.size() + 1, 0);
  for (std::size_t c = 0; c < pairs.size(); ++c) {
    const std::uint32_t i = pairs.particle[c], j = pairs.other[c];
    const double reach = particles.radius[i] + particles.radius[j];
    const bool touching = (particles.position[j] - particles.position[i]).squaredNorm() < reach * reach;
    pairs.touching_before[c + 1] = pairs.touching_before[c] + (touching ? 1 : 0);
  }
}

void find_wall_candidates(const ParticleArrays& particles, const std::vector<Wall>& walls,
                          double time, double skin, ContactList& wall_contacts) {
  std::vector<std::uint32_t> active;
  for (std::uint32_t w = 0; w < walls.size(); ++w) {
    if (is_active(walls[w], time)) active.push_back(w);
  }
  collect_in_row_order(particles.size(), wall_contacts, [&](std::uint32_t begin, std::uint32_t end,
                                                            std::vector<std::uint32_t>& firsts,
                                                            std::vector<std::uint32_t>& seconds) {
    for (std::uint32_t p = begin; p < end; ++p) {
      const Vec3& centre = particles.position[p];
      const double reach = particles.radius[p] + skin;
      const auto within_reach = [&](const Wall& wall) {
        if (wall.is_planar()) {
          const double to_plane = (centre - wall.point).dot(wall.normal);
          // A plane's closest point is the foot of this distance: no call needed.
          if (wall.shape == WallShape::plane) return to_plane < reach;
          // A plate or disc is no nearer than its plane: one dot product settles the many spheres
          // far from it, without the closest point's square root. The margin keeps every sphere
          // the full search would take (one a rounding away from the reach could never touch
          // before the next rebuild anyway).
          // A one-sided disc holds what got behind it, as a plane does: only its front side is far.
          const double beyond = wall.one_sided ? to_plane : std::abs(to_plane);
          if (beyond > reach * (1.0 + 1e-9)) return false;
        }
        // Edge cover is ignored here: it can change before the next rebuild.
        const auto touch = closest_point(wall, centre, false);
        return touch && touch->distance < reach;
      };
      for (const std::uint32_t w : active) {
        if (within_reach(walls[w])) {
          firsts.push_back(p);
          seconds.push_back(w);
        }
      }
    }
  });
}

}  // namespace sandpile
