// The batched wall law (sim/physics/wall_batch.hpp) against the one-contact law it mirrors
// (sim/physics/contact/contact_law.hpp, itself tested against theory): on random spheres near a
// plane and a plate (face, edge and corner contacts, grazing and deep, behind the plane and with
// the centre on the plate, sticking and sliding, with and without history) and for every combination of effects, the two give the same forces,
// torques and history to the bit.
#include <gtest/gtest.h>

#include <random>

#include "sim/physics/contact/contact_law.hpp"
#include "sim/physics/wall.hpp"
#include "sim/physics/wall_batch.hpp"
#include "scene_fixtures.hpp"

namespace sandpile {
namespace {

struct WallCase {
  std::uint32_t particle;
  Vec3 normal;
  double overlap;
};

template <bool kDamping, bool kTangential, bool kRolling>
void expect_batch_matches_law() {
  const ContactParameters params = testing::base_contact_parameters(kDamping, kTangential, kRolling);
  const double time_step = 4.6e-5;
  const std::vector<Wall> walls = {
      Wall::plane("floor", Vec3(0.0, 0.0, 0.0), Vec3(0.3, -0.2, 1.0)),
      Wall::rectangle("plate", Vec3(-0.05, -0.05, 0.1), Vec3(0.1, 0.0, 0.0), Vec3(0.0, 0.1, 0.02))};

  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> unit(-1.0, 1.0), fraction(0.0, 1.0);
  ParticleArrays p;
  std::vector<WallCase> cases;
  std::vector<Vec3> history;
  const int count = 1003;  // several full batches and a padded last one (1003 = 15 x 64 + 43)
  for (int k = 0; cases.size() < std::size_t(count); ++k) {
    const double r = 0.003 + 0.004 * fraction(rng);
    const Wall& wall = walls[k % 2];
    // A centre near the wall: on the plate, spread past its edges and corners.
    const Vec3 along = wall.shape == WallShape::plane
                           ? Vec3(Vec3(unit(rng), unit(rng), 0.0) * 0.05)
                           : Vec3(wall.point + (1.2 * fraction(rng) - 0.1) * wall.edge_a +
                                 (1.2 * fraction(rng) - 0.1) * wall.edge_b);
    double height = r * (1.0 - (0.2 * fraction(rng) - 0.02) * (k % 13 == 0 ? 1e-10 : 1.0));
    if (k % 31 == 0) height = -0.3 * r;  // behind the plane (overlap > R), or under the plate
    if (k % 37 == 0) height = 0.0;       // the centre on the wall: the plate's normal fallback
    Vec3 centre = along + height * wall.normal;
    if (wall.shape == WallShape::plane) centre += (wall.point - along).dot(wall.normal) * wall.normal;
    const auto touch = closest_point(wall, centre);
    if (!touch || r - touch->distance <= 0.0) continue;
    auto random_vector = [&](double scale) -> Vec3 { return Vec3(unit(rng), unit(rng), unit(rng)) * scale; };
    p.add(std::uint32_t(cases.size()), centre, random_vector(k % 5 == 0 ? 5.0 : 0.5), random_vector(100.0), r, 2500.0);
    cases.push_back({std::uint32_t(cases.size()), touch->normal, r - touch->distance});
    const double scale = (k % 3 == 0) ? 0.0 : (k % 3 == 1 ? 1e-7 : 1e-3);  // none, sticking, sliding
    history.push_back(random_vector(scale));
  }

  ContactList list;
  for (const WallCase& w : cases) {
    list.particle.push_back(w.particle);
    list.other.push_back(0);
  }
  ContactEffects effects;
  effects.tangential = kTangential;
  list.prepare(effects);
  if (kTangential) list.tangential_displacement.assign(history.begin(), history.end());
  WallBatch batch;
  for (int c = 0; c < count; ++c) {
    batch.add(c, cases[c].particle, p, cases[c].normal, cases[c].overlap,
              kTangential ? &list.tangential_displacement[c] : nullptr);
    if (batch.full() || c == count - 1) {
      batch.evaluate<kDamping, kTangential, kRolling>(params, time_step);
      batch.store(list, kTangential);
      batch.count = 0;
    }
  }

  int sliding = 0;
  for (int c = 0; c < count; ++c) {
    const std::uint32_t i = cases[c].particle;
    const Vec3& normal = cases[c].normal;
    const Vec3 relative_velocity = -p.velocity[i] - p.angular_velocity[i].cross(p.radius[i] * normal);
    const ContactKinematics kinematics{normal, cases[c].overlap, relative_velocity, p.radius[i], p.mass[i]};
    Vec3 expected_history = history[c];
    const ContactForces f = ContactLaw<kDamping, kTangential, kRolling>::evaluate(
        params, kinematics, time_step, kTangential ? &expected_history : nullptr);
    for (int a = 0; a < 3; ++a) {
      EXPECT_EQ(list.normal_force[c][a], f.normal_force[a]) << c;
      EXPECT_EQ(list.tangential_force[c][a], f.tangential_force[a]) << c;
      EXPECT_EQ(list.tangential_moment[c][a], normal.cross(f.tangential_force)[a]) << c;
      if (kTangential) EXPECT_EQ(list.tangential_displacement[c][a], expected_history[a]) << c;
    }
    EXPECT_EQ(list.overlap[c], cases[c].overlap) << c;
    EXPECT_EQ(list.rolling_resistance[c], f.rolling_resistance) << c;
    if (kTangential && f.tangential_force.norm() >= 0.4 * f.normal_elastic * (1.0 - 1e-12)) ++sliding;
  }
  if (kTangential) EXPECT_GT(sliding, count / 10);  // the Coulomb cap is exercised, not only the spring
}

TEST(WallBatch, MatchesTheOneContactLawBitForBit) {
  testing::for_every_effect_combination([](auto damping, auto tangential, auto rolling) {
    expect_batch_matches_law<damping(), tangential(), rolling()>();
  });
}

}  // namespace
}  // namespace sandpile
