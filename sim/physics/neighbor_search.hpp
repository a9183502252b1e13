#pragma once
// Cell list feeding a Verlet list with skin: candidates are pairs closer than the sum of radii
// plus the skin, so the list stays valid until some particle has moved half the skin.
#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "sim/physics/contact_list.hpp"
#include "sim/physics/particles.hpp"
#include "sim/physics/wall.hpp"

namespace sandpile {

// A uniform grid over the particles' bounding box. Cells are at least `min_cell_size` wide and
// grow when a stray particle would otherwise make the grid huge.
//
// The cells are numbered along axis run_axis fastest and along slow_axis slowest, where
// slow_axis is the one with the most cells. A thread team splits the rows, which follow this
// numbering, into contiguous blocks: cut across the grid's longest axis, the boundary between
// two threads' blocks is the smallest cross-section of the bed, and fewer pairs reach across it
// (each of them passes cache lines between the cores every step). In a box 40 spheres wide
// and 12 deep that is a cut of 12 x 4 spheres rather than 40 x 4.
struct CellGrid {
  Vec3 origin = Vec3::Zero();
  double cell_size = 0.0;
  std::array<std::int64_t, 3> dims{1, 1, 1};
  int run_axis = 0, middle_axis = 1, slow_axis = 2;

  CellGrid(std::span<const Vec3> positions, double min_cell_size);
  std::array<std::int64_t, 3> coordinates(const Vec3& x) const;
  std::int64_t index(const std::array<std::int64_t, 3>& c) const {
    return c[run_axis] + dims[run_axis] * (c[middle_axis] + dims[middle_axis] * c[slow_axis]);
  }
  // The coordinates of cell `cell` (the inverse of index()).
  std::array<std::int64_t, 3> coordinates_of(std::int64_t cell) const {
    std::array<std::int64_t, 3> c;
    c[run_axis] = cell % dims[run_axis];
    c[middle_axis] = (cell / dims[run_axis]) % dims[middle_axis];
    c[slow_axis] = cell / dims[run_axis] / dims[middle_axis];
    return c;
  }
  std::int64_t count() const { return dims[0] * dims[1] * dims[2]; }
};

// The particles' rows by cell after sort_by_cell: cell k holds rows [cell_start[k], cell_start[k + 1]).
struct CellIndex {
  CellGrid grid;
  std::vector<std::uint32_t> cell_start;
};

// Re-orders the particle rows by cell (for memory locality), dropping rows whose `keep` is
// false, and returns where each cell's rows are. The pair search reuses it.
CellIndex sort_by_cell(ParticleArrays& particles, double cell_size, const std::vector<bool>& keep);

// Half list: each touching-or-near pair once, with particle < other (row indices). The index's
// cells must be at least the largest diameter plus the skin wide, and `particles` must be the
// rows the index sorted (sort_by_cell's result, unmoved): the search walks the index's cells, not
// the particles' positions. Throws std::invalid_argument when the row counts differ.
void find_pair_candidates(const ParticleArrays& particles, const CellIndex& cells, double skin, ContactList& pairs);

// Fills pairs.touching_before: how many candidates before each one touch now (the kernel's
// estimate of its work, work_share.hpp).
void count_touching(const ParticleArrays& particles, ContactList& pairs);

// Active walls within radius + skin of each particle.
void find_wall_candidates(const ParticleArrays& particles, const std::vector<Wall>& walls,
                          double time, double skin, ContactList& wall_contacts);

}  // namespace sandpile
