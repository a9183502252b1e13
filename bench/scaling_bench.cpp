// Cost against N: particle-steps per second and peak memory per particle for a wide bed of N
// spheres. The bed is a square lattice of --layers layers, spacing (1 - 1e-3) d, resting on a
// floor plane under gravity, with the base scene's material and contact law: every sphere starts
// in lasting contact with its lattice neighbours (about 3 pairs and a wall per sphere in the
// bottom layer), as in a settled bed, without the minutes of settling a random fill would need.
// Timed: --steps steps after one untimed step (which builds the neighbour list). Peak memory is
// the process's maximum resident set (getrusage) after the run, divided by N: it includes the
// executable and libraries, which matters only at small N.
#include <CLI/CLI.hpp>
#include <omp.h>
#include <sys/resource.h>

#include <chrono>
#include <cmath>
#include <iomanip>
#include <iostream>

#include "sim/physics/time_step.hpp"
#include "sim/scene/scene_parser.hpp"
#include "sim/simulation.hpp"

using namespace sandpile;

namespace {

std::vector<ParticleSpec> lattice_bed(std::size_t count, int layers, double diameter) {
  const double spacing = diameter * (1.0 - 1e-3);
  const auto side = std::size_t(std::ceil(std::sqrt(double(count) / layers)));
  std::vector<ParticleSpec> bed;
  bed.reserve(count);
  for (std::size_t k = 0; bed.size() < count; ++k) {
    const std::size_t layer = k / (side * side), row = (k / side) % side, column = k % side;
    const Vec3 x(double(column) * spacing, double(row) * spacing, 0.5 * spacing + double(layer) * spacing);
    bed.push_back(ParticleSpec{x, Vec3::Zero(), Vec3::Zero(), diameter});
  }
  return bed;
}

double peak_resident_bytes() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return double(usage.ru_maxrss) * 1024.0;  // Linux reports kilobytes
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"scaling benchmark: particle-steps/s and peak memory per particle for a wide settled bed of N spheres"};
  std::string scene_path = "data/scenes/zhou2001_base.toml";
  std::size_t count = 2000;
  int steps = 200, layers = 10, threads = 1;
  app.add_option("--scene", scene_path, "material and contact law from this scene")->capture_default_str();
  app.add_option("-n,--count", count, "spheres")->capture_default_str()->check(CLI::Range(std::size_t(1), std::size_t(100000000)));
  app.add_option("--layers", layers)->capture_default_str()->check(CLI::Range(1, 1000));
  app.add_option("--steps", steps)->capture_default_str()->check(CLI::Range(1, 100000000));
  app.add_option("--threads", threads)->capture_default_str()->check(CLI::Range(1, 1024));
  CLI11_PARSE(app, argc, argv);
  omp_set_num_threads(threads);

  Scene scene = load_scene(scene_path);
  const double diameter = scene.fill ? scene.fill->diameter : 0.01;
  scene.fill.reset();
  scene.heap_region.reset();
  scene.sink_below_height.reset();
  scene.walls = {Wall::plane("floor", Vec3::Zero(), Vec3::UnitZ())};
  const std::vector<ParticleSpec> bed = lattice_bed(count, layers, diameter);
  // The scene's own rule for dt (its fraction of the Rayleigh and Hertz times of these spheres).
  Simulation sim(scene, bed, choose_time_step(scene, bed).time_step);
  sim.advance();
  const auto start = std::chrono::steady_clock::now();
  for (int k = 0; k < steps; ++k) sim.advance();
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::size_t touching = 0;
  for (double d : sim.pair_contacts().overlap) touching += d > 0.0;
  const double rate = double(steps) * double(count) / seconds;
  std::cout << std::setprecision(4) << "N " << count << ", " << layers << " layers, " << threads << " thread(s): "
            << steps << " steps in " << seconds << " s, " << rate << " particle-steps/s, "
            << double(touching) / double(count) << " touching pairs per sphere, peak memory "
            << peak_resident_bytes() / double(count) << " bytes per particle\n";
}
