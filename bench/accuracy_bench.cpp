// What accuracy costs: for a range of time-step fractions (dt = fraction x min(T_R, t_c) of the
// reference scene), the error of a head-on sphere-sphere impact at the scene's largest impact
// speed against Hertz theory (maximum overlap, contact duration, restitution 1), and the wall time
// one simulated second of the reference scene costs at that step (timed over its first --span s).
#include <CLI/CLI.hpp>
#include <omp.h>

#include <chrono>
#include <cmath>
#include <iomanip>
#include <iostream>

#include "sim/scene/random_fill.hpp"
#include "sim/scene/scene_parser.hpp"
#include "sim/simulation.hpp"
#include "sim/physics/time_step.hpp"

using namespace sandpile;

namespace {

struct ImpactError {
  double overlap, duration, restitution;
};

// Undamped, frictionless copy of the scene's material; two spheres meeting at `speed`.
ImpactError impact_error(const Scene& reference, double diameter, double speed, double time_step) {
  Scene scene;
  scene.source_path = "impact";
  scene.material = reference.material;
  scene.neighbor_skin = 0.3 * diameter;
  const double gap = 1e-6;
  std::vector<ParticleSpec> pair{{Vec3(0, 0, 0), Vec3(0, 0, 0.5 * speed), Vec3::Zero(), diameter},
                                 {Vec3(0, 0, diameter + gap), Vec3(0, 0, -0.5 * speed), Vec3::Zero(), diameter}};
  Simulation sim(scene, pair, time_step);
  const double m = scene.material.density * M_PI * diameter * diameter * diameter / 6.0;
  const double reduced_mass = 0.5 * m, reduced_radius = 0.25 * diameter, e = scene.material.effective_modulus();
  // Hertz theory: d_max from the energy balance, t_c = 2.943 d_max / v.
  const double max_overlap = std::pow(15.0 * reduced_mass * speed * speed / (16.0 * e * std::sqrt(reduced_radius)), 0.4);
  const double duration = 2.9432 * max_overlap / speed;
  double deepest = 0.0, start = -1.0, end = -1.0;
  auto gap_now = [&] { return (sim.particles().position[1] - sim.particles().position[0]).norm() - diameter; };
  while (end < 0.0 && sim.time() < 100 * duration) {
    const double before = gap_now();
    sim.advance();
    const double after = gap_now();
    if (before > 0 && after <= 0) start = sim.time() - time_step * (-after) / (before - after);
    deepest = std::max(deepest, -after);
    if (start >= 0 && before <= 0 && after > 0) end = sim.time() - time_step * after / (after - before);
  }
  const auto& v = sim.particles().velocity;
  const double out_speed = std::abs(v[1].z() - v[0].z());
  return {deepest / max_overlap - 1.0, (end - start) / duration - 1.0, out_speed / speed - 1.0};
}

// Wall seconds to simulate the scene's first `span` seconds (the fill falling and landing): the
// same physical stretch at every step size, so the costs compare.
double wall_seconds_for(const Scene& scene, const std::vector<ParticleSpec>& particles, double dt, double span) {
  Simulation sim(scene, particles, dt);
  const auto t0 = std::chrono::steady_clock::now();
  while (sim.time() < span) sim.advance();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"accuracy versus cost of the time step"};
  std::string scene_path = "data/scenes/zhou2001_base.toml";
  int threads = 1;
  double span = 0.5;
  app.add_option("--scene", scene_path)->capture_default_str();
  app.add_option("--span", span, "simulated seconds timed per fraction (from the start)")->capture_default_str();
  app.add_option("--threads", threads)->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  omp_set_num_threads(threads);

  const Scene scene = load_scene(scene_path);
  const auto particles = initial_particles(scene);
  const TimeStepChoice base = choose_time_step(scene, particles);
  const double bound = std::min(base.rayleigh_time, base.contact_duration);
  const double diameter = scene.largest_diameter();
  std::cout << scene_path << ": min(T_R, t_c) = " << bound << " s, impact speed " << base.impact_speed
            << " m/s, " << particles.size() << " spheres, " << threads << " thread(s)\n";
  std::cout << "fraction        dt  steps/t_c  overlap err  duration err  restitution err  wall s per simulated s\n";
  for (double fraction : {0.01, 0.02, 0.05, 0.1, 0.2, 0.3}) {
    const double dt = fraction * bound;
    const ImpactError e = impact_error(scene, diameter, base.impact_speed, dt);
    const double wall_per_second = wall_seconds_for(scene, particles, dt, span) / span;
    std::cout << std::setw(8) << fraction << std::scientific << std::setprecision(2) << std::setw(10) << dt
              << std::fixed << std::setprecision(1) << std::setw(11) << base.contact_duration / dt
              << std::scientific << std::setprecision(2) << std::setw(13) << e.overlap << std::setw(14)
              << e.duration << std::setw(17) << e.restitution << std::fixed << std::setprecision(1)
              << std::setw(24) << wall_per_second << "\n"
              << std::defaultfloat;
  }
}
