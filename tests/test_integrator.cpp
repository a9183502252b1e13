// The kicks and the kick-drift-test pass (sim/physics/integrator.hpp) run as vectorised loops;
// here they are held to the rule written one row at a time (v += dt/2 F/m, w += dt/2 T/I, then
// |w| lowered by dt/2 M/I without reversal, x += dt v), to the bit, on row counts that leave a
// vector remainder, with spins that stop, spins that slow, zero spins and no rolling friction.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

#include "sim/physics/integrator.hpp"

namespace sandpile {
namespace {

bool same_bits(const Vec3& a, const Vec3& b) { return std::memcmp(a.data(), b.data(), sizeof(double) * 3) == 0; }

// The same bits, or NaN in both (a NaN's payload is not part of the rule).
bool same_spin(const Vec3& a, const Vec3& b) {
  return std::isnan(a.x()) || std::isnan(b.x()) ? std::isnan(a.x()) && std::isnan(b.x()) : same_bits(a, b);
}

// Rows with every case of the rolling-friction decrement: larger than |w| (the spin stops),
// smaller (it slows), zero (no contact), and rows that do not spin at all. Every 11th row is an
// edge case after the kick (its torque is zero): a spin of exactly zero under a positive
// decrement (the vectorised loop forms 1/0 there and must discard it), a spin of signed zeros
// under no decrement (kept to the bit), and a NaN decrement (w must become NaN).
ParticleArrays rows_of_every_kind(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  ParticleArrays p;
  for (int k = 0; k < n; ++k) {
    const Vec3 spin = k % 7 == 3 ? Vec3(Vec3::Zero()) : Vec3(Vec3(u(rng), u(rng), u(rng)) * 50.0);
    p.add(std::uint32_t(k), Vec3(u(rng), u(rng), u(rng)), Vec3(u(rng), u(rng), u(rng)), spin,
          0.004 + 0.001 * (k % 3), 2500.0);
    p.force[k] = Vec3(u(rng), u(rng), u(rng)) * 1e-2;
    p.torque[k] = Vec3(u(rng), u(rng), u(rng)) * 1e-5;
    // M dt/2 / I against |w| ~ 50 s^-1: k % 4 == 0 stops the spin, 1 and 2 slow it, 3 none.
    const double stopping = 60.0 * p.inertia[k] / 2.5e-5;
    p.rolling_resistance[k] = k % 4 == 0 ? stopping : (k % 4 == 3 ? 0.0 : 1e-3 * stopping * (k % 4));
    if (k % 11 == 5) {
      p.torque[k].setZero();
      switch ((k / 11) % 3) {
        case 0: p.angular_velocity[k].setZero(), p.rolling_resistance[k] = stopping; break;
        case 1:  // -0 + (s * -0) stays -0 through the kick
          p.angular_velocity[k] = Vec3(-0.0, 0.0, -0.0), p.torque[k] = Vec3(-0.0, -0.0, -0.0);
          p.rolling_resistance[k] = 0.0;
          break;
        default: p.rolling_resistance[k] = std::numeric_limits<double>::quiet_NaN(); break;
      }
    }
  }
  return p;
}

// The rule, one row at a time, in the order of operations the integrator documents.
void reference_kick(ParticleArrays& p, std::size_t i, double half_step, bool rolling) {
  p.velocity[i] += (half_step / p.mass[i]) * p.force[i];
  p.angular_velocity[i] += (half_step / p.inertia[i]) * p.torque[i];
  if (!rolling) return;
  const double decrement = half_step * p.rolling_resistance[i] / p.inertia[i];
  if (decrement <= 0.0) return;
  const double spin = p.angular_velocity[i].norm();
  if (spin <= decrement) {
    p.angular_velocity[i].setZero();
  } else {
    p.angular_velocity[i] *= 1.0 - decrement / spin;
  }
}

TEST(Integrator, KickRowsMatchesTheRowAtATimeRuleToTheBit) {
  const double half_step = 2.5e-5;
  for (bool rolling : {true, false}) {
    for (int n : {1, 7, 8, 37, 130}) {
      ParticleArrays vectorised = rows_of_every_kind(n, unsigned(n));
      ParticleArrays expected = vectorised;
      KickScales scales;
      scales.compute(vectorised, half_step);
      kick_rows(vectorised, RowShare{0, n}, scales, rolling);
      int stopped = 0, nan = 0;
      for (int i = 0; i < n; ++i) {
        reference_kick(expected, i, half_step, rolling);
        EXPECT_TRUE(same_bits(vectorised.velocity[i], expected.velocity[i])) << "row " << i << " of " << n;
        EXPECT_TRUE(same_spin(vectorised.angular_velocity[i], expected.angular_velocity[i]))
            << "row " << i << " of " << n << (rolling ? " with" : " without") << " rolling friction";
        stopped += expected.angular_velocity[i].isZero(0.0) ? 1 : 0;
        nan += std::isnan(expected.angular_velocity[i].x()) ? 1 : 0;
      }
      if (rolling && n >= 8) EXPECT_GT(stopped, 0) << "a test with spins that stop";
      if (rolling && n >= 130) EXPECT_GT(nan, 0) << "a test with a NaN decrement";
    }
  }
}

TEST(Integrator, KickDriftAndTestMatchesKickThenDriftAndFindsTheOneRowThatMoved) {
  const double half_step = 2.5e-5, time_step = 5e-5, limit = 1e-8;  // (0.1 mm)^2
  const int n = 45;
  const ParticleArrays start = rows_of_every_kind(n, 11);
  ParticleArrays expected = start;
  for (int i = 0; i < n; ++i) {
    reference_kick(expected, i, half_step, true);
    expected.position[i] += time_step * expected.velocity[i];
  }
  KickScales scales;
  scales.compute(start, half_step);
  // Every row ends exactly at its reference but row 38, which ends 1 mm from it.
  for (bool one_moved : {true, false}) {
    RowVector<Vec3> reference = expected.position;
    if (one_moved) reference[38] += Vec3(0.0, 0.0, 1e-3);
    ParticleArrays vectorised = start;
    bool any_moved = false;
    EXPECT_EQ(kick_drift_and_test_in_team(vectorised, RowShare{0, n}, scales, time_step, true, reference, limit,
                                          any_moved),
              one_moved);
    for (int i = 0; i < n; ++i) {
      EXPECT_TRUE(same_bits(vectorised.position[i], expected.position[i])) << "row " << i;
      EXPECT_TRUE(same_bits(vectorised.velocity[i], expected.velocity[i])) << "row " << i;
      EXPECT_TRUE(same_spin(vectorised.angular_velocity[i], expected.angular_velocity[i])) << "row " << i;
    }
  }
}

}  // namespace
}  // namespace sandpile
