#include "analysis/heap_forces.hpp"

#include <numbers>
#include <stdexcept>
#include <unordered_map>

#include "analysis/surface_profile.hpp"

namespace sandpile {

HeapForces heap_forces(const Frame& frame, const PlateGeometry& plate, double density, double gravity) {
  if (!(density > 0.0) || !(gravity > 0.0)) throw std::invalid_argument("density and gravity must be positive");
  std::unordered_map<std::int64_t, std::size_t> row_of;  // heap particles only
  for (std::size_t i = 0; i < frame.size(); ++i) {
    if (on_plate(plate, frame.position[i])) row_of.emplace(frame.id[i], i);
  }
  // Per heap particle: the vector sum of its tangential forces and the sum of its rolling torques.
  std::unordered_map<std::int64_t, Vec3> tangential;
  std::unordered_map<std::int64_t, double> rolling;
  for (const FrameContact& c : frame.contacts) {
    if (row_of.count(c.a)) {
      tangential.try_emplace(c.a, Vec3::Zero()).first->second += c.tangential_force;
      rolling[c.a] += c.rolling_resistance;
    }
    if (!c.with_wall && row_of.count(c.b)) {
      tangential.try_emplace(c.b, Vec3::Zero()).first->second -= c.tangential_force;  // the reaction
      rolling[c.b] += c.rolling_resistance;
    }
  }
  HeapForces out;
  out.time = frame.time;
  out.particles = row_of.size();
  if (row_of.empty()) return out;
  for (const auto& [id, i] : row_of) {
    const double r = frame.radius[i];
    const double mass = density * 4.0 / 3.0 * std::numbers::pi * r * r * r;
    const double inertia = 0.4 * mass * r * r;
    const auto t = tangential.find(id);
    if (t != tangential.end()) out.tangential_force += t->second.norm() / (mass * gravity);
    const auto m = rolling.find(id);
    if (m != rolling.end()) {
      out.rolling_torque += m->second / inertia;
      out.rolling_torque_normalised += m->second / (mass * gravity * 2.0 * r);
    }
    out.kinetic_energy += 0.5 * mass * frame.velocity[i].squaredNorm() +
                          0.5 * inertia * frame.angular_velocity[i].squaredNorm();
  }
  const double n = double(out.particles);
  out.tangential_force /= n;
  out.rolling_torque /= n;
  out.rolling_torque_normalised /= n;
  return out;
}

}  // namespace sandpile
