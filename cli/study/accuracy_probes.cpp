#include "cli/study/accuracy_probes.hpp"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numbers>

#include "sim/observables.hpp"
#include "sim/physics/time_step.hpp"
#include "sim/scene/random_fill.hpp"
#include "sim/scene/scene_parser.hpp"
#include "sim/simulation.hpp"

namespace sandpile {

namespace {

ImpactErrors one_impact(const Material& material, double diameter, double speed, double time_step, double gap) {
  Scene scene;
  scene.source_path = "impact probe";
  scene.material = material;
  scene.neighbor_skin = 0.3 * diameter;
  const std::vector<ParticleSpec> pair{{Vec3(0, 0, 0), Vec3(0, 0, 0.5 * speed), Vec3::Zero(), diameter},
                                       {Vec3(0, 0, diameter + gap), Vec3(0, 0, -0.5 * speed), Vec3::Zero(), diameter}};
  Simulation sim(scene, pair, time_step);
  const double mass = material.density * std::numbers::pi * diameter * diameter * diameter / 6.0;
  const double reduced_mass = 0.5 * mass, reduced_radius = 0.25 * diameter;
  const double modulus = material.effective_modulus();
  // Hertz theory: the deepest overlap from the energy balance (1/2) m* v^2 = (8/15) E* sqrt(R*) d^(5/2),
  // and the duration t_c = 2.9432 d_max / v (the integral of the same balance).
  const double max_overlap =
      std::pow(15.0 * reduced_mass * speed * speed / (16.0 * modulus * std::sqrt(reduced_radius)), 0.4);
  const double duration = 2.9432 * max_overlap / speed;
  ImpactErrors e;
  e.time_step = time_step;
  e.steps_per_contact = duration / time_step;
  double deepest = 0.0, start = -1.0, end = -1.0;
  auto gap_now = [&] { return (sim.particles().position[1] - sim.particles().position[0]).norm() - diameter; };
  while (end < 0.0 && sim.time() < 20.0 * duration + 10.0 * time_step) {
    const double before = gap_now();
    sim.advance();
    const double after = gap_now();
    if (!std::isfinite(after)) break;
    // Crossings of zero gap, placed by linear interpolation within the step.
    if (before > 0 && after <= 0) start = sim.time() - time_step * (-after) / (before - after);
    deepest = std::max(deepest, -after);
    if (start >= 0 && before <= 0 && after > 0) end = sim.time() - time_step * after / (after - before);
  }
  e.separated = end >= 0.0;
  const auto& v = sim.particles().velocity;
  const double out_speed = std::abs(v[1].z() - v[0].z());
  e.max_overlap_error = deepest / max_overlap - 1.0;
  e.duration_error = e.separated ? (end - start) / duration - 1.0 : std::numeric_limits<double>::quiet_NaN();
  e.restitution_error = e.separated ? out_speed / speed - 1.0 : std::numeric_limits<double>::quiet_NaN();
  return e;
}

}  // namespace

ImpactErrors hertz_impact_errors(const Material& material, double diameter, double speed, double time_step) {
  // Where in a step the contact begins changes the error of that one impact (coarse steps can be
  // lucky); the worst of eight evenly spaced phases is the error a user can count on.
  constexpr int kPhases = 8;
  ImpactErrors worst;
  for (int k = 0; k < kPhases; ++k) {
    const double gap = (k + 0.5) / kPhases * speed * time_step;
    const ImpactErrors e = one_impact(material, diameter, speed, time_step, gap);
    if (k == 0) {
      worst = e;
      continue;
    }
    auto keep_larger = [](double& kept, double candidate) {
      if (!(std::abs(kept) >= std::abs(candidate))) kept = candidate;  // NaN (never separated) wins
    };
    keep_larger(worst.max_overlap_error, e.max_overlap_error);
    keep_larger(worst.duration_error, e.duration_error);
    keep_larger(worst.restitution_error, e.restitution_error);
    worst.separated = worst.separated && e.separated;
  }
  return worst;
}

EnergyDrift undamped_pack_drift(const std::filesystem::path& scene_file, double time_step_fraction, double span,
                                int threads, const Material& material) {
  Scene scene = load_scene(scene_file);
  scene.material = material;
  // Conservative: no damping and no friction of either kind, every wall kept.
  for (ContactCoefficients* c : {&scene.particle_particle, &scene.particle_wall}) {
    c->damping = 0.0;
    c->sliding_friction = 0.0;
    c->rolling_friction = 0.0;
  }
  for (Wall& w : scene.walls) w.removed_at = std::numeric_limits<double>::infinity();
  scene.sink_below_height.reset();
  scene.time_step.reset();
  scene.time_step_fraction = time_step_fraction;
  const std::vector<ParticleSpec> particles = initial_particles(scene);
  const double dt = choose_time_step(scene, particles).time_step;
  omp_set_num_threads(threads);
  Simulation sim(scene, particles, dt);
  EnergyDrift d;
  d.time_step = dt;
  d.particles = particles.size();
  const double start_energy = observe(sim).mechanical_energy();
  double largest_kinetic = 0.0, largest_error = 0.0;
  const auto t0 = std::chrono::steady_clock::now();
  // Sampled every 10 steps: the drift is a slow accumulation, and observing costs a pass over N.
  while (sim.time() < span) {
    sim.advance();
    if (sim.step() % 10 != 0) continue;
    const Observables o = observe(sim);
    if (!std::isfinite(o.mechanical_energy())) {
      d.finite = false;
      break;
    }
    largest_kinetic = std::max(largest_kinetic, o.kinetic_energy());
    largest_error = std::max(largest_error, std::abs(o.mechanical_energy() - start_energy));
  }
  d.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  d.steps = sim.step();
  d.relative_drift = largest_kinetic > 0 ? largest_error / largest_kinetic : std::numeric_limits<double>::quiet_NaN();
  return d;
}

}  // namespace sandpile
