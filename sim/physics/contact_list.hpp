#pragma once
// The candidate contacts of the Verlet list (particle pairs, or particle-wall pairs) with their
// tangential (and EPSD rolling) history and the results of the last force computation. Sorted by particle so the
// per-particle gather reads contiguous ranges.
#include <cstdint>
#include <vector>

#include "sim/physics/effects.hpp"
#include "sim/physics/row_vector.hpp"
#include "sim/physics/vector.hpp"

namespace sandpile {

struct ContactList {
  RowVector<std::uint32_t> particle;  // row of particle i
  RowVector<std::uint32_t> other;     // row of particle j (pairs) or wall index (walls)
  // d_t of each contact; empty when the pairing has no tangential friction.
  RowVector<Vec3> tangential_displacement;
  // The EPSD rolling spring torque M_k on `particle`; empty unless the scene's rolling model is "epsd".
  RowVector<Vec3> rolling_spring;
  // Its twisting spring M_tw (along the normal i -> j), only under rolling_model = "epsd_torsion".
  RowVector<double> rolling_twist;

  // Results of the last force computation, forces being those on `particle`.
  RowVector<Vec3> normal_force, tangential_force;
  RowVector<Vec3> tangential_moment;       // n x F_t: torque on a body is its radius times this
  RowVector<double> overlap;               // <= 0 when the candidate is not touching
  RowVector<double> rolling_resistance;    // mu_r F_cn; for EPSD the size of rolling_torque
  RowVector<Vec3> rolling_torque;          // EPSD only: the torque on `particle` (the other body gets -M)

  // Contacts of particle row p are [by_particle[p], by_particle[p + 1]).
  std::vector<std::uint32_t> by_particle;
  // Pairs only: the contacts where row p is `other` are by_other_entries[by_other[p] .. by_other[p+1]).
  std::vector<std::uint32_t> by_other, by_other_entries;
  // Pairs only: 1 + the highest `other` of the rows before r (0 if none), r = 0 .. rows: a team
  // member whose block starts at row r has its rows below reached_before[r] reached by lower
  // blocks' pairs (ForceComputation::sum_in_team).
  std::vector<std::uint32_t> reached_before;
  // Pairs only: how many of the candidates [0, c) touched when the list was built (c = 0 .. size()).
  // A touching candidate costs several times a distant one, so the split of the rows over a
  // thread team weighs them by this count (ForceComputation::kernel_share): the bottom of a
  // heap touches more than its top.
  std::vector<std::uint32_t> touching_before;

  std::size_t size() const { return particle.size(); }
  // Whether by_particle indexes these rows (always, after a rebuild).
  bool indexed_by_particle(std::size_t particle_count) const { return by_particle.size() == particle_count + 1; }
  void clear();
  // Moves the rows and histories out into a list of their own (what carry_history reads),
  // leaving this one empty but for its result arrays, whose storage the next build reuses.
  ContactList take_history();
  // Sizes the result arrays, and the histories the pairing's effects keep, to the candidate count, zeroed.
  void prepare(const ContactEffects& effects);
  void index_by_particle(std::size_t particle_count);
  // by_other, by_other_entries and reached_before (pairs only).
  void index_by_other(std::size_t particle_count);
};

}  // namespace sandpile
