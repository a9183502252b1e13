#include "sim/physics/integrator.hpp"

#include <cstdint>

#include "sim/physics/parallel.hpp"

namespace sandpile {

void KickScales::compute(const ParticleArrays& p, double half) {
  half_step = half;
  per_mass.resize(p.size());
  per_inertia.resize(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) {
    per_mass[i] = half / p.mass[i];
    per_inertia[i] = half / p.inertia[i];
  }
}

void kick(ParticleArrays& p, const KickScales& scales, bool rolling_friction) {
  const std::int64_t n = std::int64_t(p.size());
  parallel_for(n, [&](std::int64_t i) { kick_one(p, i, scales, rolling_friction); });
}

bool kick_drift_and_test_in_team(ParticleArrays& p, RowShare share, const KickScales& scales, double time_step,
                                 bool rolling_friction, const std::vector<Vec3>& reference, double squared_limit,
                                 bool& any_moved) {
  bool moved = false;
  for (std::int64_t i = share.begin; i < share.end; ++i) {
    kick_one(p, i, scales, rolling_friction);
    p.position[i] += time_step * p.velocity[i];
    moved = moved || (p.position[i] - reference[i]).squaredNorm() > squared_limit;
  }
  if (moved) {
#pragma omp atomic write
    any_moved = true;
  }
#pragma omp barrier
  bool answer;
#pragma omp atomic read
  answer = any_moved;
  return answer;
}

}  // namespace sandpile
