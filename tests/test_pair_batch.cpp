// The batched pair law (sim/physics/pair_batch.hpp and contact_batch.hpp) against the one-contact law it mirrors
// (sim/physics/contact/contact_law.hpp, itself tested against theory): on random contacts of
// every kind (apart, grazing, deep, coincident, sticking, sliding, with and without history) and
// for every combination of effects, the two give the same forces, torques and history to the bit.
#include <gtest/gtest.h>

#include <random>

#include "sim/physics/contact/contact_law.hpp"
#include "sim/physics/pair_batch.hpp"
#include "scene_fixtures.hpp"

namespace sandpile {
namespace {

struct RandomPairs {
  ParticleArrays particles;
  std::vector<Vec3> history;  // d_t of pair k = particles 2k, 2k + 1
};

RandomPairs random_pairs(int count, std::uint32_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0), fraction(0.0, 1.0);
  RandomPairs out;
  for (int k = 0; k < count; ++k) {
    const double ri = 0.003 + 0.004 * fraction(rng), rj = 0.003 + 0.004 * fraction(rng);
    const Vec3 direction = Vec3(unit(rng), unit(rng), unit(rng)).normalized();
    // Overlaps from 20% of the smaller radius down to a gap, with a few exact cases.
    double overlap = (0.2 * fraction(rng) - 0.05) * std::min(ri, rj);
    if (k % 17 == 0) overlap = 0.0;                 // exactly touching
    if (k % 23 == 0) overlap = 1e-12 * ri;          // grazing
    double distance = ri + rj - overlap;
    if (k % 29 == 0) distance = 0.0;                // coincident centres
    const Vec3 xi(unit(rng), unit(rng), unit(rng));
    const Vec3 xj = xi + distance * direction;
    auto velocity = [&]() -> Vec3 { return Vec3(unit(rng), unit(rng), unit(rng)) * (k % 5 == 0 ? 5.0 : 0.5); };
    auto spin = [&]() -> Vec3 { return Vec3(unit(rng), unit(rng), unit(rng)) * 100.0; };
    out.particles.add(2 * k, xi, velocity(), spin(), ri, 2500.0);
    out.particles.add(2 * k + 1, xj, velocity(), spin(), rj, 2500.0);
    // History: none, small (sticking), or beyond d_tmax (sliding), partly along the normal.
    const double scale = (k % 3 == 0) ? 0.0 : (k % 3 == 1 ? 1e-7 : 1e-3);
    out.history.push_back(Vec3(unit(rng), unit(rng), unit(rng)) * scale);
  }
  return out;
}

template <bool kDamping, bool kTangential, bool kRolling>
void expect_batch_matches_law() {
  const ContactParameters params = testing::base_contact_parameters(kDamping, kTangential, kRolling);
  const double time_step = 4.6e-5;
  const int count = 1003;  // several full batches and a padded last one (1003 = 15 x 64 + 43)
  RandomPairs pairs = random_pairs(count, 7);
  const ParticleArrays& p = pairs.particles;

  ContactList list;
  for (int k = 0; k < count; ++k) {
    list.particle.push_back(2 * k);
    list.other.push_back(2 * k + 1);
  }
  ContactEffects effects;
  effects.tangential = kTangential;
  list.prepare(effects);
  if (kTangential) list.tangential_displacement.assign(pairs.history.begin(), pairs.history.end());
  PairBatch batch;
  for (int k = 0; k < count; ++k) {
    const Vec3 delta = p.position[2 * k + 1] - p.position[2 * k];
    batch.add(k, 2 * k, PairBatch::Sphere::of(p, 2 * k), 2 * k + 1, p, delta, kTangential ? &list.tangential_displacement[k] : nullptr);
    if (batch.full() || k == count - 1) {
      batch.evaluate<kDamping, kTangential, kRolling>(params, time_step);
      batch.store(list, kTangential);
      batch.count = 0;
    }
  }

  int touching = 0;
  for (int k = 0; k < count; ++k) {
    const std::uint32_t i = 2 * k, j = 2 * k + 1;
    const Vec3 delta = p.position[j] - p.position[i];
    const double distance = delta.norm();
    const double overlap = p.radius[i] + p.radius[j] - distance;
    if (overlap <= 0.0 || distance == 0.0) {
      EXPECT_EQ(list.overlap[k], 0.0) << k;
      EXPECT_TRUE(list.normal_force[k].isZero(0.0)) << k;
      EXPECT_TRUE(list.tangential_force[k].isZero(0.0)) << k;
      EXPECT_EQ(list.rolling_resistance[k], 0.0) << k;
      if (kTangential) EXPECT_TRUE(list.tangential_displacement[k].isZero(0.0)) << k;
      continue;
    }
    ++touching;
    const Vec3 normal = delta / distance;
    const Vec3 relative_velocity = p.velocity[j] - p.velocity[i] -
                                   p.angular_velocity[j].cross(p.radius[j] * normal) -
                                   p.angular_velocity[i].cross(p.radius[i] * normal);
    const ContactKinematics kinematics{normal, overlap, relative_velocity,
                                       p.radius[i] * p.radius[j] / (p.radius[i] + p.radius[j]),
                                       p.mass[i] * p.mass[j] / (p.mass[i] + p.mass[j])};
    Vec3 history = pairs.history[k];
    const ContactForces f = ContactLaw<kDamping, kTangential, kRolling>::evaluate(
        params, kinematics, time_step, kTangential ? &history : nullptr);
    for (int a = 0; a < 3; ++a) {
      EXPECT_EQ(list.normal_force[k][a], f.normal_force[a]) << k;
      EXPECT_EQ(list.tangential_force[k][a], f.tangential_force[a]) << k;
      EXPECT_EQ(list.tangential_moment[k][a], normal.cross(f.tangential_force)[a]) << k;
      if (kTangential) EXPECT_EQ(list.tangential_displacement[k][a], history[a]) << k;
    }
    EXPECT_EQ(list.overlap[k], overlap) << k;
    EXPECT_EQ(list.rolling_resistance[k], f.rolling_resistance) << k;
  }
  EXPECT_GT(touching, count / 2);  // the cases above are mostly real contacts
}

TEST(PairBatch, MatchesTheOneContactLawBitForBit) {
  testing::for_every_effect_combination([](auto damping, auto tangential, auto rolling) {
    expect_batch_matches_law<damping(), tangential(), rolling()>();
  });
}

}  // namespace
}  // namespace sandpile
