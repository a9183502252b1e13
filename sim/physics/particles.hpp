#pragma once
// Particle state as a structure of arrays. Rows are re-ordered by cell at neighbour-list
// rebuilds; `id` is the stable identity (0..N-1 from the scene) that output is keyed by.
#include <cstdint>
#include <vector>

#include "sim/physics/row_vector.hpp"
#include "sim/physics/vector.hpp"

namespace sandpile {

struct ParticleArrays {
  RowVector<std::uint32_t> id;
  RowVector<Vec3> position, velocity, angular_velocity;
  RowVector<Vec3> force, torque;         // from the last force computation
  RowVector<double> rolling_resistance;  // summed mu_r F_cn of all contacts (N m)
  RowVector<double> radius, mass, inertia;

  std::size_t size() const { return id.size(); }
  void add(std::uint32_t particle_id, const Vec3& x, const Vec3& v, const Vec3& w, double r,
           double density);
  // Keeps rows order[0], order[1], ... in that order; rows not listed are dropped.
  void reorder(const std::vector<std::uint32_t>& order);
};

}  // namespace sandpile
