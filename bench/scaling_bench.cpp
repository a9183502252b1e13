// Cost against N: particle-steps per second and peak memory per particle for a wide bed of N
// spheres. The bed is a square lattice of --layers layers, spacing (1 - 1e-3) d, resting on a
// floor plane under gravity, between side walls, with the base scene's material and contact law:
// every sphere starts in lasting contact with its lattice neighbours (about 3 pairs per sphere),
// as in a settled bed, without the minutes of settling a random fill would need.
// Timed: --steps steps after one untimed step (which builds the neighbour list). Peak memory is
// the process's peak resident set after the run, divided by N: it includes the executable and
// libraries, which matters only at small N.
#include <CLI/CLI.hpp>
#include <omp.h>

#include <chrono>
#include <cmath>
#include <fstream>
#include <limits>
#include <string>
#include <iomanip>
#include <iostream>

#include "sim/physics/time_step.hpp"
#include "sim/scene/scene_parser.hpp"
#include "sim/run_cadence.hpp"
#include "sim/simulation.hpp"

using namespace sandpile;

namespace {

double lattice_spacing(double diameter) { return diameter * (1.0 - 1e-3); }
std::size_t lattice_side(std::size_t count, int layers) { return std::size_t(std::ceil(std::sqrt(double(count) / layers))); }

std::vector<ParticleSpec> lattice_bed(std::size_t count, int layers, double diameter) {
  const double spacing = lattice_spacing(diameter);
  const std::size_t side = lattice_side(count, layers);
  std::vector<ParticleSpec> bed;
  bed.reserve(count);
  for (std::size_t k = 0; bed.size() < count; ++k) {
    const std::size_t layer = k / (side * side), row = (k / side) % side, column = k % side;
    const Vec3 x(double(column) * spacing, double(row) * spacing, 0.5 * spacing + double(layer) * spacing);
    bed.push_back(ParticleSpec{x, Vec3::Zero(), Vec3::Zero(), diameter});
  }
  return bed;
}

// The process's peak resident set, VmHWM of /proc/self/status (getrusage's ru_maxrss would carry
// the high-water mark of whatever process exec'd this one).
double peak_resident_bytes() {
  std::ifstream status("/proc/self/status");
  std::string key;
  double kilobytes = 0.0;
  while (status >> key) {
    if (key == "VmHWM:") {
      status >> kilobytes;
      break;
    }
    status.ignore(std::numeric_limits<std::streamsize>::max(), '\n');
  }
  return kilobytes * 1024.0;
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
  // Side walls as far from the outer spheres as neighbours are from each other, so every sphere
  // is pressed alike sideways and the lattice does not spread.
  const double spacing = lattice_spacing(diameter);
  const double far = (double(lattice_side(count, layers)) - 0.5) * spacing;
  scene.walls = {Wall::plane("floor", Vec3::Zero(), Vec3::UnitZ()),
                 Wall::plane("left", Vec3(-0.5 * spacing, 0, 0), Vec3::UnitX()),
                 Wall::plane("right", Vec3(far, 0, 0), -Vec3::UnitX()),
                 Wall::plane("front", Vec3(0, -0.5 * spacing, 0), Vec3::UnitY()),
                 Wall::plane("rear", Vec3(0, far, 0), -Vec3::UnitY())};
  const std::vector<ParticleSpec> bed = lattice_bed(count, layers, diameter);
  // The scene's own rule for dt (its fraction of the Rayleigh and Hertz times of these spheres).
  const double dt = choose_time_step(scene, bed).time_step;
  Simulation sim(scene, bed, dt);
  sim.advance();
  // Steps that keep their contacts' results where a run would (run_cadence.hpp), and the last,
  // whose touching pairs are counted below.
  const RunCadence cadence = RunCadence::endless(scene, dt);
  const auto start = std::chrono::steady_clock::now();
  for (int k = 0; k < steps; ++k) sim.advance(k + 1 == steps || cadence.reads_contacts_after(sim.step() + 1));
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::size_t touching = 0;
  for (double d : sim.pair_contacts().overlap) touching += d > 0.0;
  const double rate = double(steps) * double(count) / seconds;
  std::cout << std::setprecision(4) << "N " << count << ", " << layers << " layers, " << threads << " thread(s): "
            << steps << " steps in " << seconds << " s, " << rate << " particle-steps/s, "
            << double(touching) / double(count) << " touching pairs per sphere, peak memory "
            << peak_resident_bytes() / double(count) << " bytes per particle\n";
}
