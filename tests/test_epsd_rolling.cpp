// The EPSD rolling model ([contact] rolling_model = "epsd") inside whole simulations, against
// results derived here: a sphere rolling on a floor decelerates at (5/7) mu_r g / R while the
// spring is fully mobilised (the constant model's rate); at rest it rocks in the spring with
// omega^2 = k_r / (I + m R^2) and the dashpot's logarithmic decrement; a pair's torques are equal
// and opposite and oppose the relative spin; the spring survives rebuilds.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "scene_fixtures.hpp"
#include "sim/physics/contact_history.hpp"
#include "sim/simulation.hpp"

using namespace sandpile;
using namespace sandpile::testing;

namespace {

constexpr double kDiameter = 0.01, kRadius = 0.005, kGravity = 9.81, kRollingLength = 5e-5;

ContactCoefficients epsd(double sliding, double rolling, double damping, double rolling_damping) {
  ContactCoefficients c{sliding, rolling, damping};
  c.epsd_rolling = true;
  c.rolling_damping_ratio = rolling_damping;
  return c;
}

Scene floor_scene(double rolling_damping) {
  Scene s = bare_scene();
  s.gravity = Vec3(0, 0, -kGravity);
  s.particle_wall = epsd(0.4, kRollingLength, 0.4, rolling_damping);
  s.walls.push_back(Wall::plane("floor", Vec3::Zero(), Vec3::UnitZ()));
  return s;
}

// The static Hertz overlap under the sphere's weight: the sphere starts there and does not bounce.
double resting_overlap(const Scene& s) {
  const double m = sphere_mass(s, kDiameter);
  return hertz_static_overlap(m * kGravity, s.material.effective_modulus(), kRadius);
}

// Ai et al.'s k_r = 2.25 (F_cn / d_n) mu_r^2 at that overlap.
double resting_rolling_stiffness(const Scene& s) {
  return 2.25 * sphere_mass(s, kDiameter) * kGravity / resting_overlap(s) * kRollingLength * kRollingLength;
}

// A sphere resting on the floor, set rolling along +x at speed v (w_y = v / R).
Simulation rolling_sphere(const Scene& scene, double speed, double dt) {
  return Simulation(scene, {sphere(Vec3(0, 0, kRadius - resting_overlap(scene)), kDiameter, Vec3(speed, 0, 0),
                                   Vec3(0, speed / kRadius, 0))},
                    dt);
}

}  // namespace

TEST(EpsdRollingRun, FullyMobilisedSpringDeceleratesARollingSphereAtTheConstantModelsRate) {
  const Scene scene = floor_scene(0.3);
  const double v0 = 0.05, dt = 2e-5;
  Simulation sim = rolling_sphere(scene, v0, dt);
  const double expected = 5.0 / 7.0 * kRollingLength * kGravity / kRadius;
  const double stop_time = v0 / expected;
  // The spring mobilises after a rotation of M_m / k_r; sample well after that, before the stop.
  const double mobilised_after = kRollingLength * sphere_mass(scene, kDiameter) * kGravity /
                                 resting_rolling_stiffness(scene) / (v0 / kRadius);
  ASSERT_LT(mobilised_after, 0.2 * stop_time);
  std::vector<double> times, speeds;
  while (sim.time() < 0.8 * stop_time) {
    sim.advance();
    if (sim.time() > 0.3 * stop_time && sim.step() % 50 == 0) {
      times.push_back(sim.time());
      speeds.push_back(sim.particles().velocity[0].x());
    }
  }
  double tm = 0, vm = 0;
  for (std::size_t k = 0; k < times.size(); ++k) tm += times[k], vm += speeds[k];
  tm /= double(times.size()), vm /= double(times.size());
  double stt = 0, stv = 0;
  for (std::size_t k = 0; k < times.size(); ++k) stt += (times[k] - tm) * (times[k] - tm), stv += (times[k] - tm) * (speeds[k] - vm);
  EXPECT_NEAR(-stv / stt, expected, 0.02 * expected);
  // The torque on the floor contact is the full mobilisation mu_r F_cn, against the spin.
  const ContactList& wall = sim.wall_contacts();
  ASSERT_EQ(wall.size(), 1u);
  EXPECT_NEAR(wall.rolling_torque[0].y(), -kRollingLength * sphere_mass(scene, kDiameter) * kGravity,
              1e-3 * kRollingLength * sphere_mass(scene, kDiameter) * kGravity);
}

TEST(EpsdRollingRun, StoppedSphereComesToRestInTheSpring) {
  const Scene scene = floor_scene(0.3);
  const double v0 = 0.05;
  Simulation sim = rolling_sphere(scene, v0, 4e-5);
  // It stops after v0 / a = 0.73 s; the rocking it then does decays by exp(-eta omega t), with
  // omega = sqrt(k_r / (I + m R^2)) = 8.2 rad/s here: 1.0e-4 of its size after 3.7 s.
  const double inertia = 1.4 * sphere_mass(scene, kDiameter) * kRadius * kRadius;
  const double omega = std::sqrt(resting_rolling_stiffness(scene) / inertia);
  const double settle = 0.73 + std::log(1e4) / (0.3 * omega);
  while (sim.time() < settle + 0.2) sim.advance();
  const ParticleArrays& p = sim.particles();
  EXPECT_TRUE(std::isfinite(p.position[0].x()));
  EXPECT_LT(p.angular_velocity[0].norm() * kRadius, 1e-3 * v0);
  EXPECT_LT(std::abs(p.velocity[0].x()), 1e-3 * v0);
  // At rest the spring holds no torque: nothing pushes the sphere any more.
  EXPECT_LT(sim.wall_contacts().rolling_torque[0].norm(), 1e-3 * kRollingLength * sphere_mass(scene, kDiameter) * kGravity);
}

namespace {

// Rocking of a sphere at rest on the floor, started rolling gently enough that the spring stays
// elastic (amplitude w0 / omega below M_m / k_r): the times at which w_y changes sign, and w_y at
// each extremum.
struct Rocking {
  std::vector<double> crossings, peaks;
};

Rocking rock(double rolling_damping, double duration) {
  const Scene scene = floor_scene(rolling_damping);
  const double w0 = 0.5;
  Simulation sim = rolling_sphere(scene, w0 * kRadius, 4e-5);
  Rocking r;
  double previous = w0, extreme = w0;
  while (sim.time() < duration) {
    sim.advance();
    const double w = sim.particles().angular_velocity[0].y();
    if ((w > 0) != (previous > 0)) {
      // Linear interpolation of the sign change within the step.
      r.crossings.push_back(sim.time() - sim.time_step() * w / (w - previous));
      r.peaks.push_back(std::abs(extreme));
      extreme = 0.0;
    }
    if (std::abs(w) > std::abs(extreme)) extreme = w;
    previous = w;
  }
  return r;
}

}  // namespace

TEST(EpsdRollingRun, ElasticRockingHasThePeriodOfTheRollingSpring) {
  const Scene scene = floor_scene(0.0);
  // Rolling about the contact point: the inertia is I + m R^2 = (7/5) m R^2.
  const double inertia = 1.4 * sphere_mass(scene, kDiameter) * kRadius * kRadius;
  const double period = 2.0 * std::numbers::pi * std::sqrt(inertia / resting_rolling_stiffness(scene));
  ASSERT_LT(0.5 / (2.0 * std::numbers::pi / period),
            kRollingLength * sphere_mass(scene, kDiameter) * kGravity / resting_rolling_stiffness(scene))
      << "the amplitude would mobilise the spring: the test would not be elastic";
  const Rocking r = rock(0.0, 3.2 * period);
  ASSERT_GE(r.crossings.size(), 6u);
  // Half a period between sign changes; undamped, each swing keeps its size.
  const double measured = 2.0 * (r.crossings.back() - r.crossings.front()) / double(r.crossings.size() - 1);
  EXPECT_NEAR(measured, period, 0.01 * period);
  for (std::size_t k = 1; k < r.peaks.size(); ++k) EXPECT_NEAR(r.peaks[k], r.peaks[1], 0.01 * r.peaks[1]);
}

TEST(EpsdRollingRun, DashpotDampsTheRockingAtItsDampingRatio) {
  const double eta = 0.1;
  const Scene scene = floor_scene(eta);
  const double inertia = 1.4 * sphere_mass(scene, kDiameter) * kRadius * kRadius;
  const double period = 2.0 * std::numbers::pi * std::sqrt(inertia / resting_rolling_stiffness(scene));
  const Rocking r = rock(eta, 3.2 * period);
  ASSERT_GE(r.peaks.size(), 5u);
  // Swings half a period apart shrink by exp(-pi eta / sqrt(1 - eta^2)).
  const double expected = std::exp(-std::numbers::pi * eta / std::sqrt(1.0 - eta * eta));
  for (std::size_t k = 2; k < r.peaks.size(); ++k) {
    EXPECT_NEAR(r.peaks[k] / r.peaks[k - 1], expected, 0.02 * expected) << "swing " << k;
  }
}

TEST(EpsdRollingRun, PairTorquesAreEqualAndOppositeAndOpposeTheRelativeSpin) {
  // Two overlapping spheres, no sliding friction: the only torques are the rolling spring's.
  Scene scene = bare_scene();
  const double eta = 0.3, overlap = 1e-5, dt = 1e-6;
  scene.particle_particle = epsd(0.0, kRollingLength, 0.0, eta);
  const Vec3 wi(2.0, 3.0, 1.0), wj(0, -1.0, 5.0);  // relative spin (2, 4, -4); the normal is x, so 2 is twisting
  Simulation sim(scene, {sphere(Vec3::Zero(), kDiameter, Vec3::Zero(), wi),
                         sphere(Vec3(kDiameter - overlap, 0, 0), kDiameter, Vec3::Zero(), wj)},
                 dt);
  const ParticleArrays& p = sim.particles();
  const std::size_t i = row_of(sim, 0), j = row_of(sim, 1);
  EXPECT_EQ(p.torque[i], Vec3(-p.torque[j]));
  // The first step's torque, computed here: M = -k_r dt w_t - eta 2 sqrt(I_r k_r) w_t, with w_t
  // the relative spin without its part along the normal (x).
  const double m = sphere_mass(scene, kDiameter), inertia = 0.4 * m * kRadius * kRadius;
  const double normal = 4.0 / 3.0 * scene.material.effective_modulus() * std::sqrt(0.5 * kRadius) * std::pow(overlap, 1.5);
  const double k_r = 2.25 * normal / overlap * kRollingLength * kRollingLength;
  const double rolling_inertia = 0.5 * (inertia + m * kRadius * kRadius);
  const Vec3 w_t(0.0, 4.0, -4.0);
  const Vec3 expected = -(k_r * dt + eta * 2.0 * std::sqrt(rolling_inertia * k_r)) * w_t;
  const Vec3 got = p.torque[i];
  EXPECT_NEAR((got - expected).norm(), 0.0, 1e-9 * expected.norm());
  EXPECT_LT(got.dot(wi - wj), 0.0);
  EXPECT_EQ(got.x(), 0.0);  // no torque about the normal: twisting is not resisted
}

namespace {

// A sphere balanced on another that rests on the floor, nudged sideways: it rolls off over the
// lower one, loading the pair's rolling spring.
Scene stack_scene() {
  Scene s = bare_scene();
  s.gravity = Vec3(0, 0, -kGravity);
  s.particle_particle = epsd(0.4, kRollingLength, 0.4, 0.3);
  s.particle_wall = epsd(0.6, kRollingLength, 0.4, 0.3);
  s.walls.push_back(Wall::plane("floor", Vec3::Zero(), Vec3::UnitZ()));
  return s;
}

// The pair's rolling torque on sphere 0, step by step.
std::vector<Vec3> pair_torques(int steps, int rebuild_every) {
  Simulation sim(stack_scene(),
                 {sphere(Vec3(0, 0, 0.5 * kDiameter - 1e-6), kDiameter),
                  sphere(Vec3(0, 0, 1.5 * kDiameter - 3e-6), kDiameter, Vec3(2e-3, 1e-3, 0))},
                 1e-5);
  std::vector<Vec3> out;
  for (int k = 1; k <= steps; ++k) {
    if (rebuild_every > 0 && k % rebuild_every == 0) sim.request_rebuild();
    sim.advance();
    const ContactList& pairs = sim.pair_contacts();
    Vec3 m = Vec3::Zero();
    for (std::size_t c = 0; c < pairs.size(); ++c) {
      const bool forward = sim.particles().id[pairs.particle[c]] == 0;
      m += forward ? pairs.rolling_torque[c] : Vec3(-pairs.rolling_torque[c]);
    }
    out.push_back(m);
  }
  return out;
}

}  // namespace

TEST(EpsdRollingRun, SpringSurvivesForcedRebuilds) {
  const std::vector<Vec3> plain = pair_torques(3000, 0), rebuilt = pair_torques(3000, 7);
  double scale = 0.0;
  for (const Vec3& m : plain) scale = std::max(scale, m.norm());
  ASSERT_GT(scale, 0.0) << "the pair's rolling spring was never loaded: the test tests nothing";
  for (std::size_t k = 0; k < plain.size(); ++k) {
    ASSERT_LT((plain[k] - rebuilt[k]).norm(), 1e-9 * scale) << "step " << k;
  }
}

TEST(EpsdRollingRun, SceneWithConstantRollingKeepsNoSpring) {
  Scene scene = stack_scene();
  scene.particle_particle.epsd_rolling = scene.particle_wall.epsd_rolling = false;
  Simulation sim(scene, {sphere(Vec3(0, 0, 0.5 * kDiameter - 1e-6), kDiameter)}, 1e-5);
  sim.advance();
  EXPECT_TRUE(sim.wall_contacts().rolling_spring.empty());
  EXPECT_TRUE(sim.wall_contacts().rolling_torque.empty());
  EXPECT_EQ(sim.effects().describe().find("EPSD"), std::string::npos);
  EXPECT_NE(Simulation(stack_scene(), {sphere(Vec3(0, 0, 0.004), kDiameter)}, 1e-5).effects().describe().find("EPSD spring"),
            std::string::npos);
}

namespace {

// A sphere resting on the floor, spinning about the vertical (its contact normal) at w0.
Simulation twisting_sphere(const Scene& scene, double spin, double dt) {
  return Simulation(scene, {sphere(Vec3(0, 0, kRadius - resting_overlap(scene)), kDiameter, Vec3::Zero(),
                                   Vec3(0, 0, spin))},
                    dt);
}

Scene torsion_floor_scene(double rolling_damping) {
  Scene s = floor_scene(rolling_damping);
  s.particle_wall.rolling_torsion = true;
  return s;
}

}  // namespace

TEST(EpsdRollingRun, WithoutTorsionATwistingSphereKeepsItsSpin) {
  // Ai et al.'s model resists rolling only, and a point contact has no tangential lever about
  // the normal: nothing slows a sphere spinning about it (so a heap of such spheres never rests).
  const Scene scene = floor_scene(0.3);
  Simulation sim = twisting_sphere(scene, 2.0, 4e-5);
  while (sim.time() < 0.5) sim.advance();
  EXPECT_NEAR(sim.particles().angular_velocity[0].z(), 2.0, 1e-9);
}

TEST(EpsdRollingRun, TorsionRocksATwistingSphereWithThePeriodOfTheSpringAndStopsIt) {
  // Twisting about the contact normal turns the sphere about its own centre: inertia (2/5) m R^2.
  const Scene undamped = torsion_floor_scene(0.0);
  const double inertia = 0.4 * sphere_mass(undamped, kDiameter) * kRadius * kRadius;
  const double k_r = resting_rolling_stiffness(undamped);
  const double omega = std::sqrt(k_r / inertia), w0 = 1.0;
  ASSERT_LT(w0 / omega, kRollingLength * sphere_mass(undamped, kDiameter) * kGravity / k_r) << "would mobilise";
  Simulation sim = twisting_sphere(undamped, w0, 4e-5);
  std::vector<double> crossings;
  double previous = w0;
  while (sim.time() < 3.2 * 2.0 * std::numbers::pi / omega) {
    sim.advance();
    const double w = sim.particles().angular_velocity[0].z();
    if ((w > 0) != (previous > 0)) crossings.push_back(sim.time() - sim.time_step() * w / (w - previous));
    previous = w;
  }
  ASSERT_GE(crossings.size(), 6u);
  const double period = 2.0 * (crossings.back() - crossings.front()) / double(crossings.size() - 1);
  EXPECT_NEAR(period, 2.0 * std::numbers::pi / omega, 0.01 * period);

  // With the default dashpot the twist dies out: the dashpot uses the rolling inertia
  // I + m R^2 = 3.5 I, so the twist's damping ratio is 0.3 sqrt(3.5) = 0.56.
  Simulation damped = twisting_sphere(torsion_floor_scene(0.3), w0, 4e-5);
  while (damped.time() < 1.0) damped.advance();
  EXPECT_LT(std::abs(damped.particles().angular_velocity[0].z()), 1e-3 * w0);
}

TEST(EpsdRollingRun, SavedTwistKeepsItsSignWhenThePairIsStoredTheOtherWayRound) {
  ParticleArrays p;
  p.add(7, Vec3::Zero(), Vec3::Zero(), Vec3::Zero(), kRadius, 2500.0);
  p.add(3, Vec3(kDiameter, 0, 0), Vec3::Zero(), Vec3::Zero(), kRadius, 2500.0);
  ContactEffects torsion;
  torsion.rolling = torsion.epsd_rolling = torsion.rolling_torsion = true;
  ContactList before;
  before.particle = {0};
  before.other = {1};
  before.prepare(torsion);
  before.rolling_spring[0] = Vec3(0, 1e-7, 0);
  before.rolling_twist[0] = 2e-7;
  // After a re-sort the same pair is found as (id 3, id 7), rows (0, 1) of the re-sorted particles:
  // the spring, a torque on `particle`, flips; the twist, a size along the normal from
  // `particle` to `other`, does not.
  const RowVector<std::uint32_t> old_ids = p.id;  // {7, 3}
  const std::vector<std::uint32_t> new_ids = {3, 7};
  ContactList after;
  after.particle = {0};
  after.other = {1};
  after.prepare(torsion);
  after.index_by_particle(2);
  carry_history(before, old_ids, rows_of_ids(new_ids, old_ids), after, true);
  EXPECT_EQ(after.rolling_spring[0], Vec3(0, -1e-7, 0));
  EXPECT_EQ(after.rolling_twist[0], 2e-7);
}
