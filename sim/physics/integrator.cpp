#include "sim/physics/integrator.hpp"

#include <cstdint>

#include "sim/physics/contact/rolling_friction.hpp"
#include "sim/physics/parallel.hpp"

namespace sandpile {

void kick(ParticleArrays& p, double half_step, bool rolling_friction) {
  const std::int64_t n = std::int64_t(p.size());
#pragma omp parallel for schedule(static) if (n >= kMinParallelLoop)
  for (std::int64_t i = 0; i < n; ++i) {
    p.velocity[i] += (half_step / p.mass[i]) * p.force[i];
    p.angular_velocity[i] += (half_step / p.inertia[i]) * p.torque[i];
    if (rolling_friction) {
      rolling_friction::reduce_spin(p.angular_velocity[i],
                                    half_step * p.rolling_resistance[i] / p.inertia[i]);
    }
  }
}

void drift(ParticleArrays& p, double time_step) {
  const std::int64_t n = std::int64_t(p.size());
#pragma omp parallel for schedule(static) if (n >= kMinParallelLoop)
  for (std::int64_t i = 0; i < n; ++i) p.position[i] += time_step * p.velocity[i];
}

}  // namespace sandpile
