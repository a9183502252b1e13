// Head-on impacts against Hertz theory (undamped) and against an independent 1-D integration
// of the same damped normal law written here (damped).
#include <gtest/gtest.h>

#include <cmath>

#include "scene_fixtures.hpp"
#include "sim/physics/contact/restitution.hpp"
#include "sim/simulation.hpp"

using namespace sandpile;
using namespace sandpile::testing;

namespace {

// Integral of du / sqrt(1 - u^(5/2)) over [0, 1], with u = 1 - s^2 to remove the end singularity,
// evaluated by Simpson's rule: the contact duration is 2 I d_max / v (I = 1.4716...).
double hertz_duration_integral() {
  const int n = 200000;
  auto f = [](double s) {
    const double u = 1.0 - s * s;
    const double denominator = 1.0 - std::pow(u, 2.5);
    // Near s = 0, 1 - u^(5/2) ~ (5/2) s^2, so 2 s / sqrt(...) -> 2 / sqrt(5/2).
    return s < 1e-8 ? 2.0 / std::sqrt(2.5) : 2.0 * s / std::sqrt(denominator);
  };
  double sum = f(0.0) + f(1.0);
  for (int k = 1; k < n; ++k) sum += (k % 2 ? 4.0 : 2.0) * f(double(k) / n);
  return sum / (3.0 * n);
}

struct ImpactResult {
  double max_overlap = 0.0;
  double duration = 0.0;
  double restitution = 0.0;
};

// Two equal spheres approaching head-on at relative speed v, or one sphere onto a plane wall.
ImpactResult impact(Scene scene, double v, bool onto_wall, double time_step) {
  const double d = 0.01;
  std::vector<ParticleSpec> particles;
  if (onto_wall) {
    scene.walls.push_back(Wall::plane("floor", Vec3::Zero(), Vec3::UnitZ()));
    particles.push_back(sphere(Vec3(0, 0, 0.5 * d + 1e-5), d, Vec3(0, 0, -v)));
  } else {
    particles.push_back(sphere(Vec3(0, 0, 0), d, Vec3(0, 0, 0.5 * v)));
    particles.push_back(sphere(Vec3(0, 0, d + 1e-5), d, Vec3(0, 0, -0.5 * v)));
  }
  Simulation sim(scene, particles, time_step);
  auto gap = [&] {
    const auto& x = sim.particles().position;
    return onto_wall ? x[0].z() - 0.5 * d : (x[1] - x[0]).norm() - d;
  };
  auto relative_speed = [&] {
    const auto& p = sim.particles();
    if (onto_wall) return p.velocity[0].z();
    const std::size_t a = row_of(sim, 0), b = row_of(sim, 1);
    return p.velocity[b].z() - p.velocity[a].z();
  };
  ImpactResult r;
  double contact_start = -1.0;
  for (int k = 0; k < 10000000; ++k) {
    const double before = gap();
    sim.advance();
    const double after = gap();
    // Times of closing and opening, interpolated linearly within the step.
    if (before > 0.0 && after <= 0.0) contact_start = sim.time() - time_step * (-after) / (before - after);
    if (after < 0.0) r.max_overlap = std::max(r.max_overlap, -after);
    if (contact_start >= 0.0 && before <= 0.0 && after > 0.0) {
      r.duration = sim.time() - time_step * after / (after - before) - contact_start;
      break;
    }
  }
  r.restitution = relative_speed() / v;
  return r;
}

}  // namespace

TEST(NormalImpact, HertzDurationIntegralIsTheKnownConstant) {
  // 2 I = 2.943, the factor in t_c = 2.94 d_max / v of Hertz theory.
  EXPECT_NEAR(2.0 * hertz_duration_integral(), 2.9432, 2e-4);
}

class UndampedImpact : public ::testing::TestWithParam<bool> {};

TEST_P(UndampedImpact, MaximumOverlapDurationAndRestitutionMatchHertzTheory) {
  const bool onto_wall = GetParam();
  Scene scene = bare_scene();
  const double v = 1.0, d = 0.01;
  const double m = sphere_mass(scene, d);
  const double reduced_mass = onto_wall ? m : 0.5 * m;
  const double reduced_radius = onto_wall ? 0.5 * d : 0.25 * d;
  const double effective = scene.material.youngs_modulus /
                           (2.0 * (1.0 - scene.material.poisson_ratio * scene.material.poisson_ratio));
  // Energy balance (1/2) m* v^2 = (8/15) E* sqrt(R*) d_max^(5/2).
  const double max_overlap = std::pow(15.0 * reduced_mass * v * v / (16.0 * effective * std::sqrt(reduced_radius)), 0.4);
  const double duration = 2.0 * hertz_duration_integral() * max_overlap / v;

  const ImpactResult r = impact(scene, v, onto_wall, duration / 2000.0);
  EXPECT_NEAR(r.max_overlap, max_overlap, 0.01 * max_overlap);
  EXPECT_NEAR(r.duration, duration, 0.01 * duration);
  EXPECT_NEAR(r.restitution, 1.0, 1e-3);
}

INSTANTIATE_TEST_SUITE_P(SphereOnSphereAndOnPlane, UndampedImpact, ::testing::Values(false, true));

namespace {

// The same damped law, written out once more in one dimension and integrated by classical
// Runge-Kutta with a tiny step: x is the overlap, u = dx/dt the approach speed.
double reference_restitution(double damping, double v, double reduced_mass, double reduced_radius,
                             double effective) {
  auto acceleration = [&](double x, double u) {
    if (x <= 0.0) return 0.0;
    const double elastic = 4.0 / 3.0 * effective * std::sqrt(reduced_radius) * std::pow(x, 1.5);
    const double viscous = damping * std::sqrt(6.0 * reduced_mass * effective * std::sqrt(reduced_radius * x)) * u;
    return -std::max(elastic + viscous, 0.0) / reduced_mass;
  };
  double x = 0.0, u = v;
  const double h = 1e-8;
  while (true) {
    const double k1x = u, k1u = acceleration(x, u);
    const double k2x = u + 0.5 * h * k1u, k2u = acceleration(x + 0.5 * h * k1x, u + 0.5 * h * k1u);
    const double k3x = u + 0.5 * h * k2u, k3u = acceleration(x + 0.5 * h * k2x, u + 0.5 * h * k2u);
    const double k4x = u + h * k3u, k4u = acceleration(x + h * k3x, u + h * k3u);
    x += h / 6.0 * (k1x + 2 * k2x + 2 * k3x + k4x);
    u += h / 6.0 * (k1u + 2 * k2u + 2 * k3u + k4u);
    if (x <= 0.0 && u < 0.0) return -u / v;
  }
}

}  // namespace

class DampedImpact : public ::testing::TestWithParam<double> {};

TEST_P(DampedImpact, RestitutionMatchesIndependentIntegrationAtAnySpeed) {
  const double damping = GetParam(), d = 0.01;
  Scene scene = bare_scene();
  scene.particle_particle.damping = damping;
  const double m = sphere_mass(scene, d);
  const double effective = scene.material.effective_modulus();
  const double expected = reference_restitution(damping, 1.0, 0.5 * m, 0.25 * d, effective);
  for (double v : {0.1, 1.0, 3.0}) {
    const ImpactResult r = impact(scene, v, false, 2e-6);
    EXPECT_NEAR(r.restitution, expected, 0.01 * expected) << "c = " << damping << ", v = " << v;
  }
  // The law's speed independence, checked on the reference integration itself.
  EXPECT_NEAR(reference_restitution(damping, 0.1, 0.5 * m, 0.25 * d, effective), expected, 1e-3 * expected);
}

INSTANTIATE_TEST_SUITE_P(PaperRange, DampedImpact, ::testing::Values(0.1, 0.4, 0.8));

// `restitution = e` in a scene: the c it maps to must give that e in a full simulation, sphere on
// sphere and on a wall, at every impact speed and for other sizes and moduli (the map has no
// speed, size or modulus in it), and agree with the independent integration above.
class RestitutionInput : public ::testing::TestWithParam<double> {};

TEST_P(RestitutionInput, GivesThatRestitutionAtAnySpeedSizeAndStiffness) {
  const double e = GetParam();
  const double c = restitution::damping_for(e);
  Scene scene = bare_scene();
  scene.particle_particle.damping = c;
  scene.particle_wall.damping = c;
  const double d = 0.01, m = sphere_mass(scene, d);
  EXPECT_NEAR(reference_restitution(c, 1.0, 0.5 * m, 0.25 * d, scene.material.effective_modulus()), e, 2e-3 * e);
  for (double v : {0.1, 1.0, 3.0}) {
    EXPECT_NEAR(impact(scene, v, false, 2e-6).restitution, e, 0.01 * e) << "sphere on sphere, v = " << v;
    EXPECT_NEAR(impact(scene, v, true, 2e-6).restitution, e, 0.01 * e) << "sphere on wall, v = " << v;
  }
  Scene stiff = scene;
  stiff.material.youngs_modulus *= 50.0;
  EXPECT_NEAR(impact(stiff, 1.0, false, 3e-7).restitution, e, 0.01 * e) << "E x 50";
}

INSTANTIATE_TEST_SUITE_P(FromElasticToDull, RestitutionInput, ::testing::Values(0.9, 0.5, 0.2, 0.05));

TEST(RestitutionMap, FallsMonotonicallyFromOneAndInvertsItself) {
  EXPECT_NEAR(restitution::of_damping(0.0), 1.0, 1e-7);  // undamped Hertz: elastic
  EXPECT_EQ(restitution::damping_for(1.0), 0.0);
  double previous = 1.0;
  for (double c = 0.05; c < 6.0; c *= 1.5) {
    const double e = restitution::of_damping(c);
    EXPECT_LT(e, previous) << "c = " << c;
    EXPECT_NEAR(restitution::damping_for(e), c, 1e-6 * c);
    previous = e;
  }
  EXPECT_THROW(restitution::damping_for(0.0), std::invalid_argument);
  EXPECT_THROW(restitution::damping_for(1.5), std::invalid_argument);
  EXPECT_THROW(restitution::damping_for(0.5 * restitution::smallest_reachable()), std::invalid_argument);
}
