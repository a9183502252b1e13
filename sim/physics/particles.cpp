#include "sim/physics/particles.hpp"

#include <cstdint>
#include <numbers>

#include "sim/physics/parallel.hpp"

namespace sandpile {
namespace {

// Rows are copied by the team, each thread its block, so each core's cache holds the rows it
// will step next (a copy by one thread alone would leave the other core to fetch its half).
template <class T>
void reorder_one(std::vector<T>& values, const std::vector<std::uint32_t>& order) {
  std::vector<T> out(order.size());
  const std::int64_t n = std::int64_t(order.size());
  parallel_for(n, [&](std::int64_t k) { out[k] = values[order[k]]; });
  values.swap(out);
}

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
  reorder_one(id, order);
  reorder_one(position, order);
  reorder_one(velocity, order);
  reorder_one(angular_velocity, order);
  reorder_one(force, order);
  reorder_one(torque, order);
  reorder_one(rolling_resistance, order);
  reorder_one(radius, order);
  reorder_one(mass, order);
  reorder_one(inertia, order);
}

}  // namespace sandpile
