// The alternative contact laws against closed forms written here: the linear tangential spring
// (Mindlin's initial stiffness 8 G* a) and EPSD rolling resistance (Ai et al. 2011).
#include <gtest/gtest.h>

#include <cmath>

#include "sim/physics/contact/epsd_rolling.hpp"
#include "sim/physics/contact/linear_tangential.hpp"
#include "sim/physics/contact/mindlin_tangential.hpp"

using namespace sandpile;

namespace {

const Material kMaterial{2500.0, 2.16e6, 0.3};
const ContactParameters kParams = ContactParameters::from(kMaterial, ContactCoefficients{0.4, 5e-5, 0.4});
constexpr double kReducedRadius = 0.0025, kOverlap = 1e-4, kReducedMass = 6.5e-4;

mindlin::ContactState state(const Vec3& tangential_velocity) {
  const double a = std::sqrt(kReducedRadius * kOverlap);
  const double normal = (4.0 / 3.0) * kParams.effective_modulus * a * kOverlap;
  return {kOverlap, normal, kReducedMass, a, Vec3::UnitZ(), tangential_velocity};
}

}  // namespace

TEST(LinearTangential, StiffnessIsMindlinsInitialEightGStarA) {
  // Mindlin (1949): k_t = 8 G* a, with G* = G / (2 (2 - nu)) for two bodies of one material.
  const double nu = kMaterial.poisson_ratio;
  const double g_star = kMaterial.youngs_modulus / (2.0 * (1.0 + nu)) / (2.0 * (2.0 - nu));
  const double a = std::sqrt(kReducedRadius * kOverlap);
  EXPECT_NEAR(linear_tangential::stiffness(kParams, a), 8.0 * g_star * a, 1e-12 * 8.0 * g_star * a);
}

TEST(LinearTangential, MatchesMindlinForSmallDisplacementsAndIsLinearBelowSliding) {
  const mindlin::ContactState s = state(Vec3(1e-3, 0, 0));
  const double dt = 1e-7;  // d_t = 1e-10 m after one step: x ~ 2e-6
  Vec3 d_linear = Vec3::Zero(), d_mindlin = Vec3::Zero();
  const Vec3 f_linear = linear_tangential::tangential_force<false>(kParams, s, dt, d_linear);
  const Vec3 f_mindlin = mindlin::tangential_force<false>(kParams, s, dt, d_mindlin);
  EXPECT_NEAR(f_linear.x(), f_mindlin.x(), 1e-5 * std::abs(f_mindlin.x()));
  // Below the Coulomb limit the force is k_t d_t exactly, whatever d_t.
  const double a = s.contact_radius;
  const double k = 8.0 * kMaterial.youngs_modulus / (2.0 * 1.3) / (2.0 * 1.7) * a;
  Vec3 d = Vec3(0.5 * 0.4 * s.normal_elastic_force / k, 0, 0);
  const Vec3 f = linear_tangential::tangential_force<false>(kParams, state(Vec3::Zero()), dt, d);
  EXPECT_NEAR(f.x(), 0.5 * 0.4 * s.normal_elastic_force, 1e-12 * s.normal_elastic_force);
}

TEST(LinearTangential, SlidesAtTheCoulombLimitAndReversesAtOnce) {
  const mindlin::ContactState s = state(Vec3(0.1, 0, 0));
  const double coulomb = 0.4 * s.normal_elastic_force, k = linear_tangential::stiffness(kParams, s.contact_radius);
  Vec3 d = Vec3::Zero();
  for (int step = 0; step < 1000; ++step) linear_tangential::tangential_force<true>(kParams, s, 1e-6, d);
  const Vec3 sliding = linear_tangential::tangential_force<false>(kParams, s, 1e-6, d);
  EXPECT_NEAR(sliding.norm(), coulomb, 1e-12 * coulomb);
  EXPECT_NEAR(d.norm(), coulomb / k, 1e-12 * coulomb / k);  // d_t held where the spring is at the limit
  // A reversal of the motion unloads along the spring's slope: a step back of e shortens F by k e.
  const double back = 0.1 * coulomb / k;
  const Vec3 unloaded = linear_tangential::tangential_force<false>(kParams, state(Vec3(-back / 1e-6, 0, 0)), 1e-6, d);
  EXPECT_NEAR(unloaded.x(), coulomb - k * back, 1e-9 * coulomb);
}

namespace {

const epsd_rolling::Parameters kRolling{5e-5, 0.3};

epsd_rolling::ContactState rolling_state(const Vec3& spin) {
  const double a = std::sqrt(kReducedRadius * kOverlap);
  const double normal = (4.0 / 3.0) * kParams.effective_modulus * a * kOverlap;
  const double m = 1.309e-3, r = 0.005, inertia = 0.4 * m * r * r;
  return {Vec3::UnitZ(), spin, normal, normal / kOverlap, epsd_rolling::rolling_inertia(inertia, m, r, inertia, m, r)};
}

}  // namespace

TEST(EpsdRolling, ElasticRegimeIsALinearSpringWithAisStiffness) {
  // Rolling at a constant relative rate w for n steps: M_k = -k_r w n dt, k_r = 2.25 k_n mu_r^2.
  const double rate = 10.0;
  const epsd_rolling::ContactState s = rolling_state(Vec3(rate, 0, 0));
  const double k_r = 2.25 * s.normal_stiffness * 5e-5 * 5e-5;
  const double limit = 5e-5 * s.normal_elastic_force;
  const double dt = 1e-4;
  const int steps = int(0.5 * limit / (k_r * rate * dt));  // half way to full mobilisation
  ASSERT_GT(steps, 100);
  Vec3 spring = Vec3::Zero();
  Vec3 m;
  for (int n = 0; n < steps; ++n) m = epsd_rolling::torque(kRolling, s, dt, spring);
  EXPECT_NEAR(spring.x(), -k_r * rate * steps * dt, 1e-9 * limit);
  // The dashpot: eta_r times the critical 2 sqrt(I_r k_r), against the relative spin.
  const double dashpot = 0.3 * 2.0 * std::sqrt(s.rolling_inertia * k_r) * rate;
  EXPECT_NEAR(m.x(), spring.x() - dashpot, 1e-9 * limit);
  EXPECT_DOUBLE_EQ(m.y(), 0.0);
}

TEST(EpsdRolling, FullyMobilisedAtMuRTimesFcnThenUnloadsElastically) {
  const epsd_rolling::ContactState s = rolling_state(Vec3(0.0, 2.0, 0.5));  // the z part is twisting: ignored
  const double k_r = 2.25 * s.normal_stiffness * 5e-5 * 5e-5, limit = 5e-5 * s.normal_elastic_force;
  Vec3 spring = Vec3::Zero();
  Vec3 m;
  const int steps = int(2.0 * limit / k_r / (2.0 * 1e-4));  // rolled twice the angle of full mobilisation
  for (int n = 0; n < steps; ++n) m = epsd_rolling::torque(kRolling, s, 1e-4, spring);
  EXPECT_NEAR(m.norm(), limit, 1e-12 * limit);  // the constant-torque model's magnitude, no dashpot
  EXPECT_NEAR(m.y(), -limit, 1e-12 * limit);
  EXPECT_DOUBLE_EQ(m.z(), 0.0);
  // Reversing the roll by an angle theta unloads the spring by k_r theta (plus the dashpot).
  const double theta = 0.2 * limit / k_r, dt = 1e-6;
  const epsd_rolling::ContactState back = rolling_state(Vec3(0.0, -theta / dt, 0.0));
  epsd_rolling::torque(kRolling, back, dt, spring);
  EXPECT_NEAR(spring.y(), -limit + k_r * theta, 1e-9 * limit);
}

TEST(EpsdRolling, RotatesWithTheContactAndVanishesWithTheNormalForce) {
  Vec3 spring(3e-7, 0, 0);
  epsd_rolling::ContactState s = rolling_state(Vec3::Zero());
  s.normal = Vec3(1, 0, 1).normalized();
  epsd_rolling::torque(kRolling, s, 1e-6, spring);
  EXPECT_NEAR(spring.norm(), 3e-7, 1e-18);
  EXPECT_NEAR(spring.dot(s.normal), 0.0, 1e-18);
  s.normal_elastic_force = 0.0;
  s.normal_stiffness = 0.0;
  const Vec3 m = epsd_rolling::torque(kRolling, s, 1e-6, spring);
  EXPECT_TRUE(m.allFinite());
  EXPECT_EQ(m.norm(), 0.0);
}

TEST(EpsdRolling, TorsionLoadsATwistSpringUnderTheSameCap) {
  const epsd_rolling::Parameters& torsion = kRolling;  // torsion is the twist given below
  const epsd_rolling::ContactState s = rolling_state(Vec3(0.0, 0.0, 4.0));  // pure twist about n = z
  const double k_r = 2.25 * s.normal_stiffness * 5e-5 * 5e-5, limit = 5e-5 * s.normal_elastic_force;
  Vec3 spring = Vec3::Zero();
  double twist = 0.0;
  Vec3 m = epsd_rolling::torque(torsion, s, 1e-4, spring, &twist);
  EXPECT_NEAR(twist, -k_r * 4.0 * 1e-4, 1e-12 * limit);
  EXPECT_EQ(spring, Vec3::Zero());
  EXPECT_NEAR(m.z(), twist - 0.3 * 2.0 * std::sqrt(s.rolling_inertia * k_r) * 4.0, 1e-12 * limit);
  // Without torsion the same spin does nothing.
  Vec3 plain = Vec3::Zero();
  EXPECT_EQ(epsd_rolling::torque(kRolling, s, 1e-4, plain), Vec3::Zero());
  // Twisted and rolled far: the whole torque sits at M_m.
  const epsd_rolling::ContactState both = rolling_state(Vec3(3.0, 0.0, 4.0));
  spring.setZero();
  twist = 0.0;
  for (int n = 0; n < int(4.0 * limit / (k_r * 5.0 * 1e-4)); ++n) m = epsd_rolling::torque(torsion, both, 1e-4, spring, &twist);
  EXPECT_NEAR(m.norm(), limit, 1e-12 * limit);
  EXPECT_NEAR(m.z() / m.x(), 4.0 / 3.0, 1e-6);
}
