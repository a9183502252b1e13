#include "sim/physics/particles.hpp"

#include <cstdint>
#include <numbers>

#include "sim/physics/parallel.hpp"

namespace sandpile {
namespace {

// One array's rows in the new order: the copy is made by reorder()'s team, block by block.
template <class Array>
struct Reordered {
  Array& values;
  Array out;
  Reordered(Array& v, std::size_t n) : values(v), out(n) {}
  void copy(const std::uint32_t* order, std::int64_t begin, std::int64_t end) {
    for (std::int64_t k = begin; k < end; ++k) out[k] = values[order[k]];
  }
  void finish() { values.swap(out); }
};

}  // namespace

void ParticleArrays::add(std::uint32_t particle_id, const Vec3& x, const Vec3& v, const Vec3& w,
                         double r, double density) {
  const double m = density * (4.0 / 3.0) * std::numbers::pi * r * r * r;
  id.push_back(particle_id);
  position.push_back(x);
  velocity.push_back(v);
  angular_velocity.push_back(w);
  force.push_back(Vec3::Zero());
  torque.push_back(Vec3::Zero());
  rolling_resistance.push_back(0.0);
  radius.push_back(r);
  mass.push_back(m);
  inertia.push_back(0.4 * m * r * r);
}

void ParticleArrays::reorder(const std::vector<std::uint32_t>& order) {
  const std::size_t n = order.size();
  Reordered<RowVector<std::uint32_t>> ids(id, n);
  Reordered<RowVector<Vec3>> positions(position, n), velocities(velocity, n), spins(angular_velocity, n),
      forces(force, n), torques(torque, n);
  Reordered<RowVector<double>> resistances(rolling_resistance, n), radii(radius, n), masses(mass, n),
      inertias(inertia, n);
  // Rows are copied by the team, each thread its block, so each core's cache holds the rows it
  // will step next (a copy by one thread alone would leave the other core to fetch its half).
  // Every array in one pass: a pass per array woke the team ten times, which on a few hundred
  // rows cost more than the copies.
  parallel_blocks(std::int64_t(n), [&](std::int64_t begin, std::int64_t end) {
    const std::uint32_t* const rows = order.data();
    ids.copy(rows, begin, end);
    positions.copy(rows, begin, end), velocities.copy(rows, begin, end), spins.copy(rows, begin, end);
    forces.copy(rows, begin, end), torques.copy(rows, begin, end);
    resistances.copy(rows, begin, end), radii.copy(rows, begin, end), masses.copy(rows, begin, end);
    inertias.copy(rows, begin, end);
  });
  ids.finish(), positions.finish(), velocities.finish(), spins.finish(), forces.finish(), torques.finish();
  resistances.finish(), radii.finish(), masses.finish(), inertias.finish();
}

}  // namespace sandpile
