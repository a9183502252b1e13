// Particle-steps per second on the settled bed of a scene: the spheres are first let settle with
// every wall kept (gates never open) for --settle seconds, untimed; then --steps steps of that
// static bed, where contacts are many and lasting (the case issue 8's peer comparison uses), are
// timed from the same settled state --repeats times. Prints each rate and the median.
// --save-bed writes the settled spheres (x y z vx vy vz wx wy wz d per line) and --bed starts from
// such a file instead of settling, so profilers and the peer codes see the same bed quickly.
// --copies K times K copies of the bed at once instead, one per thread and each on that thread
// alone, and counts the particle-steps of all: work that shares nothing, so what K cores give
// at best, the ceiling that --threads K (one bed shared by K threads) is measured against.
// --rebuild-every K rebuilds the neighbour lists before every K-th step (a settled bed never
// needs one): against a run without, what a rebuild costs on this bed.
#include <CLI/CLI.hpp>
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <fstream>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <limits>
#include <vector>

#include "sim/physics/time_step.hpp"
#include "sim/scene/random_fill.hpp"
#include "sim/scene/scene_parser.hpp"
#include "sim/run_cadence.hpp"
#include "sim/simulation.hpp"

using namespace sandpile;

namespace {

std::size_t touching(const ContactList& contacts) {
  return std::size_t(std::count_if(contacts.overlap.begin(), contacts.overlap.end(), [](double d) { return d > 0.0; }));
}

// FNV-1a over the bits of positions, velocities and spins: equal fingerprints, equal states.
std::uint64_t fingerprint(const ParticleArrays& p) {
  std::uint64_t hash = 1469598103934665603ull;
  auto mix = [&](const RowVector<Vec3>& values) {
    const auto* bytes = reinterpret_cast<const unsigned char*>(values.data());
    for (std::size_t b = 0; b < values.size() * sizeof(Vec3); ++b) hash = (hash ^ bytes[b]) * 1099511628211ull;
  };
  mix(p.position);
  mix(p.velocity);
  mix(p.angular_velocity);
  return hash;
}

void save_bed(const ParticleArrays& p, const std::string& path) {
  std::ofstream out(path);
  out.precision(17);
  for (std::size_t i = 0; i < p.size(); ++i) {
    out << p.position[i].transpose() << ' ' << p.velocity[i].transpose() << ' '
        << p.angular_velocity[i].transpose() << ' ' << 2.0 * p.radius[i] << '\n';
  }
  if (!out) throw std::runtime_error(path + ": cannot write the bed");
}

std::vector<ParticleSpec> load_bed(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot read the bed");
  std::vector<ParticleSpec> bed;
  ParticleSpec s;
  while (in >> s.position.x() >> s.position.y() >> s.position.z() >> s.velocity.x() >> s.velocity.y() >>
         s.velocity.z() >> s.angular_velocity.x() >> s.angular_velocity.y() >> s.angular_velocity.z() >>
         s.diameter) {
    bed.push_back(s);
  }
  if (bed.empty()) throw std::runtime_error(path + ": no spheres (expected x y z vx vy vz wx wy wz d per line)");
  return bed;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"settled-bed benchmark: particle-steps/s of a static bed with lasting contacts"};
  std::string scene_path = "data/scenes/zhou2001_base.toml";
  int steps = 20000, repeats = 3, threads = 1, copies = 1, rebuild_every = 0;
  double settle = 1.0;
  app.add_option("--scene", scene_path)->capture_default_str();
  app.add_option("--settle", settle, "simulated seconds of settling before timing")->capture_default_str();
  app.add_option("--steps", steps)->capture_default_str();
  app.add_option("--repeats", repeats)->capture_default_str();
  app.add_option("--threads", threads)->capture_default_str()->check(CLI::Range(1, 1024));
  app.add_option("--copies", copies, "time this many copies of the bed at once, one thread each (with --threads 1)")
      ->capture_default_str()
      ->check(CLI::Range(1, 1024));
  app.add_option("--rebuild-every", rebuild_every, "rebuild the neighbour lists before every K-th step (0: never)")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  bool whole_team = false;
  app.add_flag("--whole-team", whole_team,
               "every timed step on all --threads, without the trials of one thread: times the team itself");
  std::string bed_in, bed_out;
  app.add_option("--bed", bed_in, "start from this bed file instead of settling");
  app.add_option("--save-bed", bed_out, "write the settled bed to this file");
  CLI11_PARSE(app, argc, argv);
  if (copies > 1 && threads > 1) {
    std::cerr << "bench_settled_bed: --copies " << copies << " runs each copy on one thread; it needs --threads 1, not "
              << threads << "\n";
    return 1;
  }
  omp_set_num_threads(threads);
  if (copies > omp_get_num_procs()) {
    std::cerr << "bench_settled_bed: warning: " << copies << " copies on " << omp_get_num_procs()
              << " cores: they share cores, so the rate is not what " << copies << " cores give\n";
  }
  try {  // a bad scene or bed file: its message, not an abort
    Scene scene = load_scene(scene_path);
    for (Wall& w : scene.walls) w.removed_at = std::numeric_limits<double>::infinity();
    scene.sink_below_height.reset();
    const auto particles = initial_particles(scene);
    const double dt = choose_time_step(scene, particles).time_step;
    if (!bed_in.empty()) {
      scene.fill.reset();
      scene.particles = load_bed(bed_in);
      settle = 0.0;
    }
    Simulation settled(scene, bed_in.empty() ? particles : scene.particles, dt);
    while (settled.time() < settle) settled.advance();
    if (!bed_out.empty()) save_bed(settled.particles(), bed_out);

    std::cout << "scene " << scene_path << (bed_in.empty() ? "" : ", bed " + bed_in) << ", settled for " << settle << " s: " << settled.particles().size()
              << " spheres, " << touching(settled.pair_contacts()) << " touching pairs of "
              << settled.pair_contacts().size() << " candidates, " << touching(settled.wall_contacts())
              << " wall contacts; dt " << dt << " s; skin " << scene.neighbor_skin << " m; " << steps << " steps, " << threads << " thread(s)"
              << (copies > 1 ? ", " + std::to_string(copies) + " copies at once" : std::string()) << "\n";
    // Steps that keep their contacts' results where a run of the scene would (run_cadence.hpp).
    const RunCadence cadence = RunCadence::endless(scene, dt);
    std::vector<double> rates;
    for (int r = 0; r < repeats; ++r) {
      std::vector<Simulation> sims(std::size_t(copies), settled);
      if (whole_team) {
        for (Simulation& s : sims) s.run_whole_team_always();
      }
      const Simulation& sim = sims.front();
      const std::uint64_t rebuilds_before = sim.rebuilds(), one_thread_before = sim.steps_on_one_thread();
      // The timed steps of one bed (a rebuild asked for first, every --rebuild-every steps).
      const auto run_steps = [&](Simulation& bed) {
        for (int k = 0; k < steps; ++k) {
          if (rebuild_every > 0 && k % rebuild_every == 0) bed.request_rebuild();
          bed.advance(cadence.reads_contacts_after(bed.step() + 1));
        }
      };
      const auto start = std::chrono::steady_clock::now();
      if (copies == 1) {  // outside any region, so its own team (--threads) can form
        run_steps(sims.front());
      } else {
        // Each copy on one thread of this team; inside, omp_get_max_threads() is 1 (set above),
        // so a copy wakes no team of its own. A smaller team (OMP_THREAD_LIMIT) would run copies
        // one after another and time something else: refused below.
        int team = 0;
#pragma omp parallel num_threads(copies)
        {
#pragma omp single
          team = omp_get_num_threads();
          for (int c = omp_get_thread_num(); c < copies; c += omp_get_num_threads()) run_steps(sims[std::size_t(c)]);
        }
        if (team < copies) {
          throw std::runtime_error("--copies " + std::to_string(copies) + ": OpenMP gave " + std::to_string(team) +
                                   " threads, so the copies did not run at once (OMP_THREAD_LIMIT?)");
        }
      }
      const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      rates.push_back(double(copies) * double(steps) * double(sim.particles().size()) / seconds);
      // The copies start alike and share nothing, so they must end alike to the bit.
      for (const Simulation& other : sims) {
        if (fingerprint(other.particles()) != fingerprint(sim.particles())) {
          throw std::runtime_error("the copies of the bed ended in different states: they are not independent");
        }
      }
      if (r == 0) std::cout << "  state fingerprint " << std::hex << fingerprint(sim.particles()) << std::dec << "\n";
      std::cout << "  run " << r + 1 << ": " << std::fixed << std::setprecision(3) << seconds << " s, "
                << std::setprecision(0) << rates.back() << " particle-steps/s, "
                << sim.rebuilds() - rebuilds_before << " rebuilds, "
                << sim.steps_on_one_thread() - one_thread_before << " steps on one thread\n";
    }
    std::sort(rates.begin(), rates.end());
    std::cout << "median " << std::fixed << std::setprecision(0) << rates[rates.size() / 2]
              << " particle-steps/s\n";
  } catch (const std::exception& e) {
    std::cerr << "bench_settled_bed: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
