// `sandpile study accuracy --out DIR`: what accuracy costs (docs/ACCURACY.md). Two parts:
//   1. probes (in this process, seconds to minutes): a Hertz impact against theory and the energy
//      drift of an undamped frictionless pack, for each time-step fraction and Young's modulus,
//      with their wall time; written to DIR/probes.csv;
//   2. the heap itself: the accuracy_* sweeps of data/sweeps (time-step fraction, modulus, skin,
//      tangential model, rolling model, 3 seeds each), run resumably into DIR/<sweep>/ like `sandpile sweep`.
// --quick: the CI scene, fewer settings, one seed; it fails unless every probe error falls as dt
// falls. scripts/make-accuracy-doc turns the committed copy (data/accuracy/) into the doc.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>
#include <thread>

#include "cli/commands.hpp"
#include "cli/study/accuracy_probes.hpp"
#include "cli/sweep/sweep_point.hpp"
#include "cli/sweep/sweep_session.hpp"
#include "sim/physics/time_step.hpp"
#include "sim/scene/random_fill.hpp"
#include "sim/scene/scene_parser.hpp"

namespace sandpile::cli {
namespace {

struct StudyArguments {
  std::string out;
  std::string data = SANDPILE_DATA_DIR;
  bool quick = false, probes_only = false;
  int threads = 1;
  int jobs = 0;
};

struct ProbeRow {
  std::string knob;
  double value = 0.0;
  ImpactErrors impact;
  EnergyDrift drift;
};

std::string number(double v) {
  std::ostringstream s;
  s << std::setprecision(6) << v;
  return s.str();
}

// Each error must shrink as the step shrinks (rows in falling dt). Returns the violations.
std::vector<std::string> errors_that_do_not_fall(const std::vector<ProbeRow>& by_falling_dt) {
  std::vector<std::string> problems;
  auto check = [&](const char* what, auto error) {
    for (std::size_t k = 1; k < by_falling_dt.size(); ++k) {
      const double coarse = std::abs(error(by_falling_dt[k - 1])), fine = std::abs(error(by_falling_dt[k]));
      if (!(fine < coarse)) {
        problems.push_back(std::string(what) + " does not fall from fraction " + number(by_falling_dt[k - 1].value) +
                           " (" + number(coarse) + ") to " + number(by_falling_dt[k].value) + " (" + number(fine) + ")");
      }
    }
  };
  check("the impact's overlap error", [](const ProbeRow& r) { return r.impact.max_overlap_error; });
  check("the impact's restitution error", [](const ProbeRow& r) { return r.impact.restitution_error; });
  check("the pack's energy drift", [](const ProbeRow& r) { return r.drift.relative_drift; });
  return problems;
}

std::vector<ProbeRow> run_probes(const StudyArguments& a, const std::filesystem::path& scene_file) {
  const Scene scene = load_scene(scene_file);
  const std::vector<ParticleSpec> particles = initial_particles(scene);
  const std::vector<double> fractions =
      a.quick ? std::vector<double>{0.2, 0.1, 0.05, 0.02} : std::vector<double>{0.4, 0.3, 0.2, 0.1, 0.05, 0.02, 0.01};
  const std::vector<double> moduli = a.quick ? std::vector<double>{2.16e6, 1e7} : std::vector<double>{2.16e6, 1e7, 1e8};
  const double span = a.quick ? 0.3 : 1.0;  // simulated seconds of the pack: its fall, landing and bouncing
  std::vector<ProbeRow> rows;
  auto probe = [&](const std::string& knob, double value, const Material& material, double fraction) {
    Scene s = scene;
    s.material = material;
    s.time_step.reset();
    s.time_step_fraction = fraction;
    const TimeStepChoice choice = choose_time_step(s, particles);
    const double dt = choice.time_step;  // fraction x min(T_R, t_c), as a run would choose it
    ProbeRow r{knob, value, hertz_impact_errors(material, scene.largest_diameter(), choice.impact_speed, dt), {}};
    r.drift = undamped_pack_drift(scene_file, fraction, span, a.threads, material);
    std::cout << std::left << std::setw(22) << knob << std::setw(10) << number(value) << std::right
              << " dt " << std::scientific << std::setprecision(2) << dt << "  overlap " << r.impact.max_overlap_error
              << "  restitution " << r.impact.restitution_error << "  drift " << r.drift.relative_drift
              << std::defaultfloat << "  (" << std::fixed << std::setprecision(1) << r.drift.wall_seconds << " s)"
              << std::defaultfloat << std::endl;  // flushed: each probe takes seconds to a minute
    rows.push_back(r);
  };
  std::cout << "probes on " << scene_file.string() << " (" << particles.size() << " spheres, pack span " << span
            << " s)\n";
  for (double f : fractions) probe("time_step_fraction", f, scene.material, f);
  for (double e : moduli) {
    Material m = scene.material;
    m.youngs_modulus = e;
    probe("youngs_modulus_Pa", e, m, scene.time_step_fraction);
  }
  return rows;
}

void write_probes(const std::vector<ProbeRow>& rows, const std::filesystem::path& file) {
  std::ostringstream csv;
  csv << "knob,value,time_step_s,steps_per_contact,impact_overlap_error,impact_duration_error,"
         "impact_restitution_error,impact_separated,pack_spheres,pack_steps,pack_energy_drift,pack_finite,"
         "pack_wall_seconds,pack_particle_steps_per_second\n";
  csv << std::setprecision(8);
  for (const ProbeRow& r : rows) {
    const double throughput = r.drift.wall_seconds > 0
                                  ? double(r.drift.steps) * double(r.drift.particles) / r.drift.wall_seconds
                                  : 0.0;
    csv << r.knob << "," << r.value << "," << r.impact.time_step << "," << r.impact.steps_per_contact << ","
        << r.impact.max_overlap_error << "," << r.impact.duration_error << "," << r.impact.restitution_error << ","
        << (r.impact.separated ? "true" : "false") << "," << r.drift.particles << "," << r.drift.steps << ","
        << r.drift.relative_drift << "," << (r.drift.finite ? "true" : "false") << "," << r.drift.wall_seconds
        << "," << throughput << "\n";
  }
  write_atomically(file, csv.str());
}

void run_accuracy_study(const StudyArguments& a) {
  const std::filesystem::path data = a.data, out = a.out;
  const std::filesystem::path scene_file = data / "scenes" / (a.quick ? "zhou2001_ci.toml" : "zhou2001_base.toml");
  const std::vector<std::string> sweeps{"accuracy_time_step", "accuracy_modulus", "accuracy_skin",
                                        "accuracy_tangential", "accuracy_rolling"};
  // Every sweep's scenes are read before anything runs: a broken file stops the study at once.
  std::vector<Sweep> loaded;
  for (const std::string& name : sweeps) {
    loaded.push_back(load_sweep(data / "sweeps" / (name + ".toml"), a.quick));
    validate_sweep(loaded.back());
  }
  std::filesystem::create_directories(out);

  const std::vector<ProbeRow> rows = run_probes(a, scene_file);
  write_probes(rows, out / "probes.csv");
  std::vector<ProbeRow> by_fraction;
  for (const ProbeRow& r : rows) {
    // Fractions above 1/pi are beyond the stability bound the scene parser enforces: shown, not checked.
    if (r.knob == "time_step_fraction" && r.value <= 1.0 / M_PI) by_fraction.push_back(r);
  }
  const std::vector<std::string> problems = errors_that_do_not_fall(by_fraction);
  for (const std::string& p : problems) std::cerr << "error: " << p << "\n";
  if (problems.empty()) std::cout << "every probe error falls as dt falls\n";
  if (!problems.empty()) set_exit_code(1);
  std::cout << "wrote " << (out / "probes.csv").string() << "\n";
  if (a.probes_only) return;

  const FarmOptions options{a.jobs > 0 ? a.jobs : std::max(1, int(std::thread::hardware_concurrency()) / a.threads),
                            a.threads, false};
  for (const Sweep& sweep : loaded) {
    const SweepSessionOutcome o = run_sweep_session(sweep, out / sweep.name, options, std::cout);
    std::cout << "wrote " << (out / sweep.name / "results.csv").string() << ": " << o.table.finished << " finished, "
              << o.table.failed << " failed, " << o.table.pending << " pending\n";
    if (o.points_failed > 0 || o.table.failed > 0) set_exit_code(1);
  }
}

}  // namespace

void add_study_command(CLI::App& app) {
  CLI::App* study = app.add_subcommand("study", "the studies behind docs/ (accuracy: docs/ACCURACY.md)");
  study->require_subcommand(1);
  auto args = std::make_shared<StudyArguments>();
  CLI::App* accuracy = study->add_subcommand(
      "accuracy", "what accuracy costs: probes against theory and the heap against the time step, modulus, skin, "
                  "tangential and rolling model (resumable), into DIR");
  accuracy->add_option("--out", args->out, "output directory (created; a rerun skips finished heap runs)")->required();
  accuracy->add_flag("--quick", args->quick, "CI size: the small scene, fewer settings, one seed; fails unless "
                                             "the errors fall as dt falls");
  accuracy->add_flag("--probes-only", args->probes_only, "the probes only, no heap runs");
  accuracy->add_option("--data", args->data, "the data folder holding scenes/ and sweeps/")
      ->check(CLI::ExistingDirectory)->capture_default_str();
  accuracy->add_option("--threads", args->threads, "OpenMP threads per run")->check(CLI::Range(1, 1024))
      ->capture_default_str();
  accuracy->add_option("--jobs", args->jobs, "heap runs at once (default: cores / threads)")->check(CLI::Range(1, 4096));
  accuracy->callback([args] { run_reporting_errors([&] { run_accuracy_study(*args); }); });
}

}  // namespace sandpile::cli
