// Each force term of MODEL.md through the function the contact loop calls (ContactLaw::evaluate),
// against its closed form written out here from the material constants alone: Hertz F_cn, normal
// damping, F_ct along the Mindlin-Deresiewicz curve for prescribed V_t histories, F_dt, the sliding
// onset d_tmax from mu_s and nu, and the rolling resistance mu_r F_cn.
#include <gtest/gtest.h>

#include <cmath>

#include "sim/physics/contact/contact_law.hpp"

using namespace sandpile;

namespace {

// The paper's base material, and constants derived here, not taken from ContactParameters.
constexpr double kE = 2.16e6, kNu = 0.3, kDensity = 2500.0;
constexpr double kReducedRadius = 0.0025, kReducedMass = 6.5e-4;

double effective_modulus(double nu = kNu) { return kE / (2.0 * (1.0 - nu * nu)); }
double hertz_force(double overlap, double nu = kNu) {
  return 4.0 / 3.0 * effective_modulus(nu) * std::sqrt(kReducedRadius) * std::pow(overlap, 1.5);
}
double sliding_onset(double mu, double overlap, double nu = kNu) {
  return mu * (2.0 - nu) / (2.0 * (1.0 - nu)) * overlap;
}
// F_ct / (mu_s F_cn) at x = |d_t| / d_tmax, evaluated with pow (the code uses another form).
double mindlin_curve(double x) { return 1.0 - std::pow(1.0 - std::min(x, 1.0), 1.5); }

ContactParameters parameters(double mu, double rolling, double damping, double nu = kNu) {
  return ContactParameters::from(Material{kDensity, kE, nu}, ContactCoefficients{mu, rolling, damping});
}

ContactKinematics kinematics(double overlap, const Vec3& relative_velocity, const Vec3& normal = Vec3::UnitZ()) {
  return ContactKinematics{normal, overlap, relative_velocity, kReducedRadius, kReducedMass};
}

}  // namespace

TEST(ForceTerms, NormalElasticIsHertzAlongMinusNormal) {
  const ContactParameters p = parameters(0.4, 5e-5, 0.0);
  const Vec3 n = Vec3(1.0, -2.0, 0.5).normalized();
  for (double overlap : {1e-6, 3e-5, 2e-4}) {
    Vec3 history = Vec3::Zero();
    const ContactForces f = ContactLaw<false, true, true>::evaluate(p, kinematics(overlap, Vec3::Zero(), n), 1e-5, &history);
    const double expected = hertz_force(overlap);
    EXPECT_NEAR(f.normal_elastic, expected, 1e-12 * expected);
    EXPECT_NEAR((f.normal_force + expected * n).norm(), 0.0, 1e-12 * expected) << "on i, along -n";
  }
}

TEST(ForceTerms, NormalDampingMagnitudeIsTsujiForm) {
  const ContactParameters p = parameters(0.0, 0.0, 0.4);
  const double overlap = 1e-4;
  for (double speed : {-0.3, -0.01, 0.01, 0.05}) {  // V.n < 0 approaching
    const ContactForces f = ContactLaw<true, false, false>::evaluate(p, kinematics(overlap, Vec3(0, 0, speed)), 1e-5, nullptr);
    const double beta = 0.4 * std::sqrt(6.0 * kReducedMass * effective_modulus() * std::sqrt(kReducedRadius * overlap));
    const double expected = std::max(hertz_force(overlap) - beta * speed, 0.0);  // damping opposes V.n
    EXPECT_NEAR(-f.normal_force.z(), expected, 1e-12 * hertz_force(overlap)) << speed;
  }
}

// Constant V_t for k steps loads d_t = k V_t dt; F_ct on i follows mu_s F_cn [1 - (1 - x)^(3/2)]
// along +d_t, up to full sliding.
TEST(ForceTerms, TangentialElasticFollowsMindlinCurveUnderSteadyLoading) {
  const double mu = 0.4, overlap = 1e-4, dt = 1e-6;
  const ContactParameters p = parameters(mu, 0.0, 0.0);
  const Vec3 vt(3e-3, -1e-3, 0.0);  // V_t of j relative to i, in the tangent plane of n = z
  const double max_displacement = sliding_onset(mu, overlap);
  const double coulomb = mu * hertz_force(overlap);
  Vec3 history = Vec3::Zero();
  int checked = 0;
  for (int k = 1; k <= 20000; ++k) {
    const ContactForces f = ContactLaw<false, true, false>::evaluate(p, kinematics(overlap, vt), dt, &history);
    const double displacement = k * vt.norm() * dt;  // before the cap
    const double x = displacement / max_displacement;
    const double expected = coulomb * mindlin_curve(x);
    ASSERT_NEAR(f.tangential_force.norm(), expected, 1e-9 * coulomb) << "step " << k << ", x = " << x;
    ASSERT_NEAR(f.tangential_force.normalized().dot(vt.normalized()), 1.0, 1e-12) << "along +d_t on i";
    ASSERT_NEAR(history.norm(), std::min(displacement, max_displacement), 1e-12 * max_displacement);
    if (k % 1000 == 0 && x < 1.0) ++checked;
  }
  EXPECT_GT(checked, 5) << "the loading never covered the curve";
}

// Loading to x = 0.6, then reversing V_t: |d_t| comes back along the same curve and passes
// through zero, the force changing direction with it.
TEST(ForceTerms, TangentialElasticAfterReversalTracksTheStoredDisplacement) {
  const double mu = 0.3, overlap = 5e-5, dt = 1e-6;
  const ContactParameters p = parameters(mu, 0.0, 0.0);
  const double max_displacement = sliding_onset(mu, overlap);
  const double coulomb = mu * hertz_force(overlap);
  const double speed = 2e-3;
  const int loading_steps = int(std::round(0.6 * max_displacement / (speed * dt)));
  Vec3 history = Vec3::Zero();
  for (int k = 0; k < loading_steps; ++k) {
    ContactLaw<false, true, false>::evaluate(p, kinematics(overlap, Vec3(0, speed, 0)), dt, &history);
  }
  for (int k = 1; k <= 2 * loading_steps; ++k) {
    const ContactForces f = ContactLaw<false, true, false>::evaluate(p, kinematics(overlap, Vec3(0, -speed, 0)), dt, &history);
    const double signed_displacement = (loading_steps - k) * speed * dt;
    const double expected = coulomb * mindlin_curve(std::abs(signed_displacement) / max_displacement);
    ASSERT_NEAR(f.tangential_force.y(), std::copysign(expected, signed_displacement), 1e-9 * coulomb) << k;
  }
}

TEST(ForceTerms, SlidingStartsAtDtMaxFromMuAndNu) {
  for (double nu : {0.1, 0.3, 0.45}) {
    for (double mu : {0.2, 0.6}) {
      const double overlap = 8e-5;
      const ContactParameters p = parameters(mu, 0.0, 0.0, nu);
      const double max_displacement = sliding_onset(mu, overlap, nu);
      const double coulomb = mu * hertz_force(overlap, nu);
      // Just below: not yet sliding, the force below Coulomb by the curve's amount.
      Vec3 below(0.98 * max_displacement, 0, 0);
      const ContactForces f = ContactLaw<false, true, false>::evaluate(p, kinematics(overlap, Vec3::Zero()), 1e-6, &below);
      EXPECT_NEAR(f.tangential_force.x(), coulomb * mindlin_curve(0.98), 1e-10 * coulomb) << nu << " " << mu;
      // Just above: the spring is capped at d_tmax and the force is the Coulomb limit.
      Vec3 above(1.02 * max_displacement, 0, 0);
      const ContactForces g = ContactLaw<false, true, false>::evaluate(p, kinematics(overlap, Vec3::Zero()), 1e-6, &above);
      EXPECT_NEAR(above.norm(), max_displacement, 1e-12 * max_displacement) << nu << " " << mu;
      EXPECT_NEAR(g.tangential_force.norm(), coulomb, 1e-12 * coulomb);
    }
  }
}

// F_dt = c_t sqrt(6 m* mu_s F_cn sqrt(1 - x) / d_tmax) |V_t| along +V_t on i, on top of F_ct.
TEST(ForceTerms, TangentialDampingMagnitudeIsTheClosedForm) {
  const double mu = 0.4, damping = 0.4, overlap = 1e-4, dt = 1e-6;
  const ContactParameters p = parameters(mu, 0.0, damping);
  const double max_displacement = sliding_onset(mu, overlap);
  const double normal = hertz_force(overlap);
  for (double x0 : {0.0, 0.3, 0.7}) {
    for (double speed : {1e-4, 1e-3}) {
      const Vec3 vt = speed * Vec3(0.6, 0.8, 0.0);
      Vec3 history = x0 * max_displacement * Vec3(1.0, 0.0, 0.0);
      const Vec3 loaded = history + vt * dt;  // the law adds V_t dt before evaluating
      const double x = loaded.norm() / max_displacement;
      const Vec3 elastic = mu * normal * mindlin_curve(x) * (x > 0 ? loaded.normalized() : Vec3::Zero());
      const double beta = damping * std::sqrt(6.0 * kReducedMass * mu * normal * std::sqrt(1.0 - x) / max_displacement);
      const Vec3 expected = elastic + beta * vt;
      ASSERT_LT(expected.norm(), mu * normal) << "the test must stay below the Coulomb cap";
      const ContactForces f = ContactLaw<true, true, false>::evaluate(p, kinematics(overlap, vt), dt, &history);
      EXPECT_NEAR((f.tangential_force - expected).norm(), 0.0, 1e-9 * mu * normal) << "x0 " << x0 << " speed " << speed;
      // The damping part alone, against the same contact without damping.
      Vec3 undamped_history = x0 * max_displacement * Vec3(1.0, 0.0, 0.0);
      const ContactForces u =
          ContactLaw<false, true, false>::evaluate(parameters(mu, 0.0, 0.0), kinematics(overlap, vt), dt, &undamped_history);
      EXPECT_NEAR((f.tangential_force - u.tangential_force).norm(), beta * speed, 1e-9 * beta * speed);
    }
  }
}

TEST(ForceTerms, RollingResistanceIsMuRTimesHertzForce) {
  for (double rolling : {5e-5, 1e-4}) {
    const ContactParameters p = parameters(0.4, rolling, 0.4);
    for (double overlap : {1e-6, 1e-4}) {
      Vec3 history = Vec3::Zero();
      // Approaching fast: the damped normal force differs from F_cn, the rolling torque must not.
      const ContactForces f = ContactLaw<true, true, true>::evaluate(p, kinematics(overlap, Vec3(0, 0, -0.2)), 1e-6, &history);
      EXPECT_NEAR(f.rolling_resistance, rolling * hertz_force(overlap), 1e-12 * rolling * hertz_force(overlap));
    }
  }
}

// V_t is V minus its normal part: an approaching or receding contact loads the tangential spring
// and its damper exactly as a contact with the same tangential motion alone.
TEST(ForceTerms, TangentialTermsSeeOnlyTheTangentialPartOfTheRelativeVelocity) {
  const double mu = 0.4, overlap = 1e-4, dt = 1e-6;
  const ContactParameters p = parameters(mu, 0.0, 0.4);
  const Vec3 n = Vec3(0.3, 0.4, 1.0).normalized();
  Vec3 tangential = Vec3(1.0, -1.0, 0.1).cross(n).normalized() * 2e-3;
  Vec3 with_normal_history = Vec3::Zero(), tangential_only_history = Vec3::Zero();
  for (int k = 0; k < 200; ++k) {
    const ContactForces a =
        ContactLaw<true, true, false>::evaluate(p, kinematics(overlap, tangential + 0.05 * n, n), dt, &with_normal_history);
    const ContactForces b =
        ContactLaw<true, true, false>::evaluate(p, kinematics(overlap, tangential, n), dt, &tangential_only_history);
    ASSERT_NEAR((a.tangential_force - b.tangential_force).norm(), 0.0, 1e-12 * mu * hertz_force(overlap)) << k;
    ASSERT_NEAR(with_normal_history.dot(n), 0.0, 1e-15);
  }
}
