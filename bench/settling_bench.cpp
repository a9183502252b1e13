// Particle-steps per second on the settling phase of the reference scene (all spheres, the
// gates closed), for the full Table I law and with each effect switched off, so the cost of
// every effect is measured rather than claimed. Prints the median of the repeats.
#include <CLI/CLI.hpp>
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <iomanip>
#include <iostream>

#include "sim/scene/random_fill.hpp"
#include "sim/scene/scene_parser.hpp"
#include "sim/run_cadence.hpp"
#include "sim/simulation.hpp"
#include "sim/physics/time_step.hpp"

using namespace sandpile;

namespace {

struct Variant {
  const char* name;
  void (*apply)(Scene&);
};

const Variant kVariants[] = {
    {"full Table I law", [](Scene&) {}},
    {"no rolling friction", [](Scene& s) { s.particle_particle.rolling_friction = s.particle_wall.rolling_friction = 0; }},
    {"no damping", [](Scene& s) { s.particle_particle.damping = s.particle_wall.damping = 0; }},
    {"no tangential force", [](Scene& s) { s.particle_particle.sliding_friction = s.particle_wall.sliding_friction = 0; }},
    {"Hertz only", [](Scene& s) {
       s.particle_particle = s.particle_wall = ContactCoefficients{0, 0, 0};
     }},
};

double particle_steps_per_second(const Scene& scene, int steps) {
  const auto particles = initial_particles(scene);
  const double dt = choose_time_step(scene, particles).time_step;
  Simulation sim(scene, particles, dt);
  const RunCadence cadence = RunCadence::endless(scene, dt);  // as a run would step (run_cadence.hpp)
  const auto start = std::chrono::steady_clock::now();
  for (int k = 0; k < steps; ++k) sim.advance(cadence.reads_contacts_after(sim.step() + 1));
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return double(steps) * double(sim.particles().size()) / seconds;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"settling-phase benchmark of a scene (default: the reference scene)"};
  std::string scene_path = "data/scenes/zhou2001_base.toml";
  int steps = 20000, repeats = 3, threads = 1;
  bool all_variants = false;
  app.add_option("--scene", scene_path)->capture_default_str();
  app.add_option("--steps", steps)->capture_default_str();
  app.add_option("--repeats", repeats)->capture_default_str();
  app.add_option("--threads", threads)->capture_default_str();
  app.add_flag("--effects", all_variants, "also time the scene with each effect switched off");
  CLI11_PARSE(app, argc, argv);
  omp_set_num_threads(threads);

  const Scene base = load_scene(scene_path);
  if (steps * choose_time_step(base, initial_particles(base)).time_step > base.rest_check_from &&
      base.rest_check_from > 0) {
    std::cerr << "note: " << steps << " steps run past the gates' opening; the tail is discharge, not settling\n";
  }
  std::cout << "scene " << scene_path << ", " << steps << " steps, " << threads << " thread(s), median of "
            << repeats << "\n";
  double reference = 0.0;
  for (const Variant& v : kVariants) {
    Scene scene = base;
    v.apply(scene);
    std::vector<double> rates;
    for (int r = 0; r < repeats; ++r) rates.push_back(particle_steps_per_second(scene, steps));
    std::sort(rates.begin(), rates.end());
    const double median = rates[rates.size() / 2];
    if (reference == 0.0) reference = median;
    std::cout << std::left << std::setw(22) << v.name << std::right << std::fixed << std::setprecision(0)
              << std::setw(12) << median << " particle-steps/s" << std::setprecision(2) << "  x"
              << median / reference << "  (min " << std::setprecision(0) << rates.front() << ", max "
              << rates.back() << ")\n";
    if (!all_variants) break;
  }
}
