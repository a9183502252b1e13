#include "sim/physics/integrator.hpp"

#include <cstdint>

#include "sim/physics/contact/rolling_friction.hpp"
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

namespace {

// The arrays of one kick, their pointers taken once. The loops below are `omp simd` (each row
// is independent of the others), so eight rows share each instruction, the square root and the
// two divisions of the rolling-friction decrement among them.
struct KickArrays {
  Vec3* velocity;
  Vec3* angular_velocity;
  const Vec3* force;
  const Vec3* torque;
  const double* rolling_resistance;
  const double* inertia;
  const double* per_mass;
  const double* per_inertia;
  double half_step;

  KickArrays(ParticleArrays& p, const KickScales& s)
      : velocity(p.velocity.data()), angular_velocity(p.angular_velocity.data()), force(p.force.data()),
        torque(p.torque.data()), rolling_resistance(p.rolling_resistance.data()), inertia(p.inertia.data()),
        per_mass(s.per_mass.data()), per_inertia(s.per_inertia.data()), half_step(s.half_step) {}

  template <bool kRolling>
  void kick(std::int64_t i) const {
    for (int k = 0; k < 3; ++k) {  // by component: Eigen's scalar-times-vector keeps the loop scalar
      velocity[i][k] += per_mass[i] * force[i][k];
      angular_velocity[i][k] += per_inertia[i] * torque[i][k];
    }
    if constexpr (kRolling) {
      rolling_friction::reduce_spin(angular_velocity[i], half_step * rolling_resistance[i] / inertia[i]);
    }
  }
};

template <bool kRolling>
void kick_rows_with(ParticleArrays& p, RowShare rows, const KickScales& scales) {
  const KickArrays a(p, scales);
#pragma omp simd
  for (std::int64_t i = rows.begin; i < rows.end; ++i) a.kick<kRolling>(i);
}

template <bool kRolling>
bool kick_drift_and_test_rows(ParticleArrays& p, RowShare rows, const KickScales& scales, double time_step,
                              const RowVector<Vec3>& reference, double squared_limit) {
  const KickArrays a(p, scales);
  Vec3* const position = p.position.data();
  const Vec3* const from = reference.data();
  int moved = 0;  // an int, not a bool: the vectorised loop ORs it across rows
#pragma omp simd reduction(| : moved)
  for (std::int64_t i = rows.begin; i < rows.end; ++i) {
    a.kick<kRolling>(i);
    double moved_squared = 0.0;  // |x - x_rebuild|^2, summed as squaredNorm() sums
    for (int k = 0; k < 3; ++k) {
      position[i][k] += time_step * a.velocity[i][k];
      const double d = position[i][k] - from[i][k];
      moved_squared += d * d;
    }
    moved |= moved_squared > squared_limit;
  }
  return moved != 0;
}

}  // namespace

void kick_rows(ParticleArrays& p, RowShare rows, const KickScales& scales, bool rolling_friction) {
  if (rolling_friction) {
    kick_rows_with<true>(p, rows, scales);
  } else {
    kick_rows_with<false>(p, rows, scales);
  }
}

void kick(ParticleArrays& p, const KickScales& scales, bool rolling_friction) {
  parallel_blocks(std::int64_t(p.size()), [&](std::int64_t begin, std::int64_t end) {
    kick_rows(p, RowShare{begin, end}, scales, rolling_friction);
  });
}

bool kick_drift_and_test_in_team(ParticleArrays& p, RowShare share, const KickScales& scales, double time_step,
                                 bool rolling_friction, const RowVector<Vec3>& reference, double squared_limit,
                                 bool& any_moved) {
  const bool moved = rolling_friction
                         ? kick_drift_and_test_rows<true>(p, share, scales, time_step, reference, squared_limit)
                         : kick_drift_and_test_rows<false>(p, share, scales, time_step, reference, squared_limit);
  if (moved) {
#pragma omp atomic write
    any_moved = true;
  }
  team_barrier();
  bool answer;
#pragma omp atomic read
  answer = any_moved;
  return answer;
}

}  // namespace sandpile
