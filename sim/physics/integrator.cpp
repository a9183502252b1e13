#include "sim/physics/integrator.hpp"

#include <cstdint>

#include "sim/physics/parallel.hpp"

namespace sandpile {

void kick(ParticleArrays& p, double half_step, bool rolling_friction) {
  const std::int64_t n = std::int64_t(p.size());
  parallel_for(n, [&](std::int64_t i) { kick_one(p, i, half_step, rolling_friction); });
}

bool kick_drift_and_test_in_team(ParticleArrays& p, RowShare share, double half_step, double time_step,
                                 bool rolling_friction, const std::vector<Vec3>& reference, double squared_limit,
                                 bool& any_moved) {
  bool moved = false;
  for (std::int64_t i = share.begin; i < share.end; ++i) {
    kick_one(p, i, half_step, rolling_friction);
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
