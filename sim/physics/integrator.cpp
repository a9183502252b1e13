#include "sim/physics/integrator.hpp"

#include <cstdint>

#include "sim/physics/contact/rolling_friction.hpp"
#include "sim/physics/parallel.hpp"

namespace sandpile {
namespace {

inline void kick_one(ParticleArrays& p, std::int64_t i, double half_step, bool rolling_friction) {
  p.velocity[i] += (half_step / p.mass[i]) * p.force[i];
  p.angular_velocity[i] += (half_step / p.inertia[i]) * p.torque[i];
  if (rolling_friction) {
    rolling_friction::reduce_spin(p.angular_velocity[i], half_step * p.rolling_resistance[i] / p.inertia[i]);
  }
}

}  // namespace

void kick(ParticleArrays& p, double half_step, bool rolling_friction) {
  const std::int64_t n = std::int64_t(p.size());
#pragma omp parallel for schedule(static) if (n >= kMinParallelLoop)
  for (std::int64_t i = 0; i < n; ++i) kick_one(p, i, half_step, rolling_friction);
}

bool kick_drift_and_test(ParticleArrays& p, double half_step, double time_step, bool rolling_friction,
                         const std::vector<Vec3>& reference, double squared_limit) {
  const std::int64_t n = std::int64_t(p.size());
  bool moved = false;
#pragma omp parallel for reduction(|| : moved) schedule(static) if (n >= kMinParallelLoop)
  for (std::int64_t i = 0; i < n; ++i) {
    kick_one(p, i, half_step, rolling_friction);
    p.position[i] += time_step * p.velocity[i];
    moved = moved || (p.position[i] - reference[i]).squaredNorm() > squared_limit;
  }
  return moved;
}

}  // namespace sandpile
