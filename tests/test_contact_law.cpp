// The contact law's parts against closed forms and their numerical-care limits (MODEL.md).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "sim/physics/contact/contact_law.hpp"

using namespace sandpile;

namespace {

ContactParameters base_parameters(double damping = 0.4) {
  return ContactParameters::from(Material{2500.0, 2.16e6, 0.3}, ContactCoefficients{0.4, 5e-5, damping});
}

}  // namespace

TEST(HertzNormal, ForceFollowsThreeHalvesPowerOfOverlap) {
  // E* from its definition for two bodies of one material: 1/E* = 2 (1 - nu^2) / E.
  const double E = 2.16e6, nu = 0.3, effective = 1.0 / (2.0 * (1.0 - nu * nu) / E);
  const double reduced_radius = 0.0025;
  for (double overlap : {1e-7, 1e-5, 1e-4, 5e-4}) {
    const double expected = 4.0 / 3.0 * effective * std::sqrt(reduced_radius) * std::pow(overlap, 1.5);
    EXPECT_NEAR(hertz::normal_force(Material{2500, E, nu}.effective_modulus(), reduced_radius, overlap),
                expected, 1e-12 * expected);
  }
  // Doubling the overlap multiplies the force by 2^(3/2).
  EXPECT_NEAR(hertz::normal_force(effective, reduced_radius, 2e-4) / hertz::normal_force(effective, reduced_radius, 1e-4),
              std::pow(2.0, 1.5), 1e-12);
  EXPECT_EQ(hertz::normal_force(effective, reduced_radius, 0.0), 0.0);
  EXPECT_EQ(hertz::normal_force(effective, reduced_radius, -1e-4), 0.0);
}

TEST(HertzNormal, StiffnessAndEnergyAreDerivativeAndIntegralOfForce) {
  const double effective = 1.2e6, reduced_radius = 0.005, overlap = 2e-4, h = 1e-9;
  const double numeric_stiffness = (hertz::normal_force(effective, reduced_radius, overlap + h) -
                                    hertz::normal_force(effective, reduced_radius, overlap - h)) / (2 * h);
  EXPECT_NEAR(hertz::normal_stiffness(effective, reduced_radius, overlap), numeric_stiffness,
              1e-6 * numeric_stiffness);
  double integral = 0.0;  // midpoint rule
  const int n = 100000;
  for (int k = 0; k < n; ++k) integral += hertz::normal_force(effective, reduced_radius, (k + 0.5) * overlap / n) * overlap / n;
  EXPECT_NEAR(hertz::stored_energy(effective, reduced_radius, overlap), integral, 1e-6 * integral);
}

TEST(NormalForce, NeverAttractiveWhenSeparatingFast) {
  const ContactParameters p = base_parameters(0.8);
  // j leaves i at 10 m/s along n: the damping term exceeds the elastic one and is clamped.
  const ContactKinematics k{Vec3::UnitZ(), 1e-6, Vec3(0, 0, 10.0), 0.0025, 6.5e-4};
  Vec3 history = Vec3::Zero();
  const ContactForces f = ContactLaw<true, true, true>::evaluate(p, k, 1e-5, &history);
  EXPECT_EQ(f.normal_force.norm(), 0.0);
}

TEST(NormalForce, DampingOpposesNormalRelativeMotion) {
  const ContactParameters p = base_parameters(0.4);
  const double overlap = 1e-4;
  const ContactKinematics approaching{Vec3::UnitZ(), overlap, Vec3(0, 0, -0.5), 0.0025, 6.5e-4};
  const ContactKinematics receding{Vec3::UnitZ(), overlap, Vec3(0, 0, 0.5), 0.0025, 6.5e-4};
  const double elastic = hertz::normal_force(p.effective_modulus, 0.0025, overlap);
  // On i the force is along -n; approaching, damping adds to the repulsion, receding it subtracts.
  using DampedNormal = ContactLaw<true, false, false>;
  EXPECT_GT(-DampedNormal::evaluate(p, approaching, 1e-5, nullptr).normal_force.z(), elastic);
  EXPECT_LT(-DampedNormal::evaluate(p, receding, 1e-5, nullptr).normal_force.z(), elastic);
}

TEST(Mindlin, SmallDisplacementIsLinearWithSlopeThreeHalves) {
  for (double x : {1e-12, 1e-8, 1e-4}) {
    EXPECT_NEAR(mindlin::loading_fraction(x), 1.5 * x, 1.5 * x * (0.5 * x + 1e-12));  // next term 3/8 x^2
  }
  EXPECT_DOUBLE_EQ(mindlin::loading_fraction(1.0), 1.0);
  EXPECT_EQ(mindlin::loading_fraction(0.0), 0.0);
}

TEST(Mindlin, ForceIsAlongDisplacementAndReachesCoulombAtSliding) {
  const ContactParameters p = base_parameters(0.0);
  const double overlap = 1e-4, normal = hertz::normal_force(p.effective_modulus, 0.0025, overlap);
  const double max_displacement = p.sliding_onset_ratio * overlap;
  // Half way to sliding, at rest: F_ct = mu_s F_cn [1 - (1/2)^(3/2)] along +d_t.
  Vec3 d(0.5 * max_displacement, 0, 0);
  const mindlin::ContactState at_rest{overlap, normal, 6.5e-4, std::sqrt(0.0025 * overlap), Vec3::UnitZ(), Vec3::Zero()};
  const Vec3 f = mindlin::tangential_force<false>(p, at_rest, 1e-5, d);
  EXPECT_NEAR(f.x(), 0.4 * normal * (1.0 - std::pow(0.5, 1.5)), 1e-12 * normal);
  EXPECT_NEAR(f.y(), 0.0, 1e-15);
  // Past sliding: capped at d_tmax and at mu_s F_cn.
  Vec3 far(3.0 * max_displacement, 0, 0);
  const Vec3 g = mindlin::tangential_force<false>(p, at_rest, 1e-5, far);
  EXPECT_NEAR(far.norm(), max_displacement, 1e-15);
  EXPECT_NEAR(g.norm(), 0.4 * normal, 1e-12 * normal);
}

TEST(Mindlin, HistoryIsRotatedIntoTheTangentPlaneKeepingItsLength) {
  Vec3 d(1e-6, 0, 1e-7);
  const Vec3 n = Vec3(0.1, 0.0, 1.0).normalized();
  const double length = d.norm();
  mindlin::rotate_into_tangent_plane(d, n);
  EXPECT_NEAR(d.dot(n), 0.0, 1e-20);
  EXPECT_NEAR(d.norm(), length, 1e-18);
}

TEST(Mindlin, ShrinkingOverlapRescalesHistorySoXStaysInUnitInterval) {
  const ContactParameters p = base_parameters(0.4);
  Vec3 d(0.9 * p.sliding_onset_ratio * 1e-4, 0, 0);  // x = 0.9 at d_n = 1e-4
  const double overlap = 2e-5;                        // the contact opens to a fifth
  const double normal = hertz::normal_force(p.effective_modulus, 0.0025, overlap);
  const mindlin::ContactState c{overlap, normal, 6.5e-4, std::sqrt(0.0025 * overlap), Vec3::UnitZ(), Vec3(-1e-3, 0, 0)};
  const Vec3 f = mindlin::tangential_force<true>(p, c, 1e-5, d);
  EXPECT_LE(d.norm(), p.sliding_onset_ratio * overlap * (1 + 1e-12));
  EXPECT_TRUE(f.allFinite());
  EXPECT_LE(f.norm(), 0.4 * normal * (1 + 1e-12));
}

TEST(Mindlin, VanishingOverlapAndDisplacementGiveFiniteLimits) {
  const ContactParameters p = base_parameters(0.4);
  for (double overlap : {1e-300, 1e-200, 1e-30, 1e-15}) {
    const double normal = hertz::normal_force(p.effective_modulus, 0.0025, overlap);
    Vec3 d = Vec3::Zero();
    const mindlin::ContactState c{overlap, normal, 6.5e-4, std::sqrt(0.0025 * overlap), Vec3::UnitZ(), Vec3(1e-3, 0, 0)};
    const Vec3 f = mindlin::tangential_force<true>(p, c, 1e-5, d);
    EXPECT_TRUE(f.allFinite()) << overlap;
    EXPECT_TRUE(d.allFinite()) << overlap;
    EXPECT_LE(f.norm(), 0.4 * normal * (1 + 1e-12) + 1e-300);
  }
}

TEST(Mindlin, TotalTangentialForceNeverExceedsCoulombLimit) {
  // Random contacts, including violent tangential speeds and tiny overlaps, with damping.
  std::mt19937_64 engine(7);
  std::uniform_real_distribution<double> unit(-1.0, 1.0), positive(0.0, 1.0);
  for (double damping : {0.1, 0.4, 0.8}) {
    const ContactParameters p = base_parameters(damping);
    for (int trial = 0; trial < 20000; ++trial) {
      const double overlap = std::pow(10.0, -12.0 + 9.0 * positive(engine));
      const double normal = hertz::normal_force(p.effective_modulus, 0.0025, overlap);
      const Vec3 n = Vec3(unit(engine), unit(engine), unit(engine)).normalized();
      Vec3 v = std::pow(10.0, -6.0 + 7.0 * positive(engine)) * Vec3(unit(engine), unit(engine), unit(engine));
      v -= v.dot(n) * n;
      Vec3 d = 2.0 * positive(engine) * p.sliding_onset_ratio * overlap * Vec3(unit(engine), unit(engine), unit(engine));
      const mindlin::ContactState c{overlap, normal, 6.5e-4, std::sqrt(0.0025 * overlap), n, v};
      const Vec3 f = mindlin::tangential_force<true>(p, c, 4.6e-5, d);
      ASSERT_TRUE(f.allFinite());
      ASSERT_LE(f.norm(), 0.4 * normal * (1.0 + 1e-12));
      ASSERT_LE(d.norm(), p.sliding_onset_ratio * overlap * (1.0 + 1e-12));
    }
  }
}

TEST(RollingFriction, ReducesSpinWithoutReversingIt) {
  Vec3 w(3.0, -4.0, 0.0);  // |w| = 5
  rolling_friction::reduce_spin(w, 1.0);
  EXPECT_NEAR(w.norm(), 4.0, 1e-14);
  EXPECT_NEAR(w.x() / w.y(), -0.75, 1e-14);  // direction kept
  rolling_friction::reduce_spin(w, 10.0);
  EXPECT_EQ(w.norm(), 0.0);  // stopped, not reversed
  rolling_friction::reduce_spin(w, 1.0);
  EXPECT_EQ(w.norm(), 0.0);  // no direction to oppose: no NaN
  EXPECT_TRUE(w.allFinite());
}

TEST(RollingFriction, NoDecrementLeavesTheSpinToTheBitAndANaNOneIsNotHidden) {
  // reduce_spin forms both outcomes and keeps one (so a loop over particles vectorises); the
  // one it keeps must be what the rule says, down to the sign of a zero.
  Vec3 w(-0.0, 2.5, -1e-300);
  rolling_friction::reduce_spin(w, 0.0);
  EXPECT_TRUE(std::signbit(w.x()));  // -0.0 kept, not turned into +0.0 by a multiplication
  EXPECT_EQ(w.y(), 2.5);
  EXPECT_EQ(w.z(), -1e-300);
  rolling_friction::reduce_spin(w, -1.0);  // a negative decrement never speeds a spin up
  EXPECT_EQ(w.y(), 2.5);

  Vec3 stopped(-3.0, -4.0, -0.0);
  rolling_friction::reduce_spin(stopped, 5.0);  // |w| = 5 exactly: stops
  EXPECT_FALSE(std::signbit(stopped.x()) || std::signbit(stopped.y()) || std::signbit(stopped.z()));
  EXPECT_EQ(stopped.norm(), 0.0);

  Vec3 broken(1.0, 0.0, 0.0);
  rolling_friction::reduce_spin(broken, std::numeric_limits<double>::quiet_NaN());
  EXPECT_TRUE(std::isnan(broken.x()));  // a NaN torque must reach the run guard, not vanish
}
