// Contact history belongs to the contact: it survives neighbour-list rebuilds (where the rows
// are re-sorted), the tangential force stays within Coulomb in a real run, and an effect that is
// off stores nothing.
#include <gtest/gtest.h>

#include <cmath>

#include "scene_fixtures.hpp"
#include "sim/physics/contact/hertz_normal.hpp"
#include "sim/simulation.hpp"

using namespace sandpile;
using namespace sandpile::testing;

namespace {

constexpr double kDiameter = 0.01;

// A sphere balanced on top of another that rests on the floor, nudged sideways: both the pair
// contact and the wall contact load their tangential springs and stick.
Scene stack_scene() {
  Scene s = bare_scene();
  s.gravity = Vec3(0, 0, -9.81);
  s.particle_particle = ContactCoefficients{0.4, 0.0, 0.4};
  s.particle_wall = ContactCoefficients{0.6, 0.0, 0.4};
  s.walls.push_back(Wall::plane("floor", Vec3::Zero(), Vec3::UnitZ()));
  return s;
}

std::vector<ParticleSpec> stack() {
  return {sphere(Vec3(0, 0, 0.5 * kDiameter - 1e-6), kDiameter),
          sphere(Vec3(0, 0, 1.5 * kDiameter - 3e-6), kDiameter, Vec3(2e-3, 1e-3, 0))};
}

struct Trace {
  std::vector<Vec3> pair_force, wall_force;
};

Trace trace(const Scene& scene, int steps, int rebuild_every) {
  Simulation sim(scene, stack(), 1e-5);
  Trace t;
  for (int k = 1; k <= steps; ++k) {
    if (rebuild_every > 0 && k % rebuild_every == 0) sim.request_rebuild();
    sim.advance();
    // Oriented from id 0 to id 1 whatever the rows are after a re-sort.
    const ContactList& pairs = sim.pair_contacts();
    Vec3 f = Vec3::Zero();
    for (std::size_t c = 0; c < pairs.size(); ++c) {
      const bool forward = sim.particles().id[pairs.particle[c]] == 0;
      f += forward ? pairs.tangential_force[c] : Vec3(-pairs.tangential_force[c]);
    }
    t.pair_force.push_back(f);
    Vec3 g = Vec3::Zero();
    for (std::size_t c = 0; c < sim.wall_contacts().size(); ++c) {
      if (sim.particles().id[sim.wall_contacts().particle[c]] == 0) g += sim.wall_contacts().tangential_force[c];
    }
    t.wall_force.push_back(g);
  }
  return t;
}

}  // namespace

TEST(TangentialHistory, ForceIsContinuousAcrossForcedRebuilds) {
  const Scene scene = stack_scene();
  const Trace plain = trace(scene, 3000, 0);
  const Trace rebuilt = trace(scene, 3000, 7);  // a rebuild (and re-sort) every 7 steps
  double scale = 0.0;
  for (const Vec3& f : plain.pair_force) scale = std::max(scale, f.norm());
  ASSERT_GT(scale, 0.0) << "the pair's tangential spring was never loaded: the test tests nothing";
  for (std::size_t k = 0; k < plain.pair_force.size(); ++k) {
    ASSERT_LT((plain.pair_force[k] - rebuilt.pair_force[k]).norm(), 1e-9 * scale) << "step " << k;
    ASSERT_LT((plain.wall_force[k] - rebuilt.wall_force[k]).norm(), 1e-9 * scale) << "step " << k;
  }
}

TEST(TangentialHistory, LosingHistoryAtRebuildsWouldBeDetected) {
  // The same comparison with history dropped (a scene whose friction forgets nothing else) shows
  // the previous test can fail: forgetting d_t at a rebuild changes the force at once.
  Scene scene = stack_scene();
  Simulation a(scene, stack(), 1e-5), b(scene, stack(), 1e-5);
  for (int k = 0; k < 500; ++k) {
    a.advance();
    b.advance();
  }
  // Drop b's history by hand, as a broken rebuild would.
  auto& history = const_cast<ContactList&>(b.pair_contacts()).tangential_displacement;
  for (Vec3& d : history) d.setZero();
  a.advance();
  b.advance();
  EXPECT_GT((a.pair_contacts().tangential_force[0] - b.pair_contacts().tangential_force[0]).norm(),
            1e-3 * a.pair_contacts().tangential_force[0].norm());
}

TEST(TangentialHistory, TangentialForceStaysWithinCoulombInAPouredPile) {
  Scene scene = stack_scene();
  scene.particle_particle.rolling_friction = 5e-5;
  scene.walls.push_back(Wall::plane("left", Vec3(-0.03, 0, 0), Vec3::UnitX()));
  scene.walls.push_back(Wall::plane("right", Vec3(0.03, 0, 0), -Vec3::UnitX()));
  scene.walls.push_back(Wall::plane("front", Vec3(0, -0.02, 0), Vec3::UnitY()));
  scene.walls.push_back(Wall::plane("rear", Vec3(0, 0.02, 0), -Vec3::UnitY()));
  std::vector<ParticleSpec> particles;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 5; ++k)
        particles.push_back(sphere(Vec3(-0.02 + 0.012 * i + 0.001 * k, -0.012 + 0.012 * j, 0.01 + 0.012 * k), kDiameter,
                                   Vec3(0.1 * (j - 1), 0.05 * (i - 1.5), -0.5)));
  Simulation sim(scene, particles, 2e-5);
  std::size_t loaded = 0;
  for (int step = 0; step < 20000; ++step) {
    sim.advance();
    for (const ContactList* list : {&sim.pair_contacts(), &sim.wall_contacts()}) {
      const double mu = list == &sim.pair_contacts() ? 0.4 : 0.6;
      for (std::size_t c = 0; c < list->size(); ++c) {
        if (list->overlap[c] <= 0.0) continue;
        const double radius_i = sim.particles().radius[list->particle[c]];
        const double reduced = list == &sim.pair_contacts() ? 0.5 * radius_i : radius_i;
        const double normal = hertz::normal_force(scene.material.effective_modulus(), reduced, list->overlap[c]);
        ASSERT_LE(list->tangential_force[c].norm(), mu * normal * (1 + 1e-12)) << "step " << step;
        loaded += list->tangential_force[c].norm() > 0.5 * mu * normal;
      }
    }
    for (const Vec3& x : sim.particles().position) ASSERT_TRUE(x.allFinite());
  }
  EXPECT_GT(loaded, 100u) << "few contacts came near the Coulomb limit: the pile was too gentle";
}

TEST(Effects, FrictionlessPairingStoresNoHistoryAndSaysSo) {
  Scene scene = stack_scene();
  scene.particle_particle = ContactCoefficients{0.0, 0.0, 0.0};
  Simulation sim(scene, stack(), 1e-5);
  sim.advance();
  EXPECT_GT(sim.pair_contacts().size(), 0u);
  EXPECT_TRUE(sim.pair_contacts().tangential_displacement.empty());
  EXPECT_EQ(sim.wall_contacts().tangential_displacement.size(), sim.wall_contacts().size());
  EXPECT_EQ(sim.effects().describe(),
            "particle-particle: hertz; particle-wall: hertz, normal-damping, tangential-history, "
            "tangential-damping; gravity, walls=1");
}
