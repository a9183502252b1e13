#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <stdexcept>

#include "analysis/formats/particle_import.hpp"
#include "cli/commands.hpp"
#include "cli/made_directory.hpp"
#include "cli/run_output.hpp"
#include "sim/run_driver.hpp"
#include "sim/scene/scene_error.hpp"
#include "sim/scene/scene_overrides.hpp"
#include "sim/scene/scene_parser.hpp"

namespace sandpile::cli {
namespace {

int code = 0;

struct RunArguments {
  std::string scene;
  std::string out;  // default: out/<scene file name without extension>, created
  int threads = 1;
  double progress = 5.0;
  bool force = false;
  std::string resume;  // a run directory to continue
  std::optional<double> checkpoint_every;
  std::vector<std::string> set;     // --set table.key=value
  std::optional<std::int64_t> seed;  // --seed N: run.seed
};

void report(const RunSummary& s, const std::string& out) {
  if (s.interrupted_by_signal != 0) {
    std::cout << "interrupted by signal " << s.interrupted_by_signal << " at t = " << s.simulated_time
              << " s (step " << s.steps << "): checkpoint written; continue with: sandpile run --resume " << out
              << "\n";
    set_exit_code(128 + s.interrupted_by_signal);
    return;
  }
  std::cout << "done: " << s.steps << " steps, " << s.simulated_time << " s simulated in " << s.wall_seconds
            << " s wall (" << s.particle_steps_per_second << " particle-steps/s)\n"
            << "particles on the plate: " << s.particles_on_plate << " of "
            << s.initial_particles + (s.insertion ? s.insertion->inserted : 0)
            << (s.insertion ? " (poured ones included)" : "") << "; "
            << (s.at_rest ? "at rest since t = " + std::to_string(*s.rest_time) + " s"
                          : std::string("not at rest at the end time"))
            << "\nwrote " << out << "/run.h5 (" << s.frames << " frames) and " << out << "/summary.json\n";
}

}  // namespace

int exit_code() { return code; }
void set_exit_code(int c) { code = c; }

void run_reporting_errors(const std::function<void()>& work) {
  try {
    work();
  } catch (const SceneError& e) {
    std::cerr << "error: " << e.what() << "\n";
    set_exit_code(2);
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    set_exit_code(1);
  }
}

void add_run_command(CLI::App& app) {
  auto args = std::make_shared<RunArguments>();
  CLI::App* run = app.add_subcommand("run", "simulate a scene, writing OUT/run.h5 and OUT/summary.json");
  run->add_option("scene", args->scene, "scene file (TOML, see docs/SCENE.md)");
  run->add_option("--out", args->out,
                  "output directory; its parent must exist (default: out/SCENE_NAME, created)");
  run->add_option("--threads", args->threads, "OpenMP threads")->check(CLI::Range(1, 1024))->capture_default_str();
  run->add_option("--progress", args->progress, "seconds of wall time between progress lines (0: none)")
      ->capture_default_str();
  run->add_flag("--force", args->force, "overwrite an existing OUT/run.h5");
  run->add_option("--resume", args->resume,
                  "continue the interrupted run in this directory from its checkpoint (no SCENE)");
  run->add_option("--checkpoint-every", args->checkpoint_every,
                  "simulated seconds between checkpoints (default: the scene's checkpoint_interval, else its "
                  "output interval; 0: none)")
      ->check(CLI::NonNegativeNumber);
  run->add_option("--set", args->set, "override a scene key: --set table.key=value (repeatable; docs/SCENE.md)");
  run->add_option("--seed", args->seed, "seed of the random fill (same as --set run.seed=N)");
  run->callback([args] {
    run_reporting_errors([&] {
      RunOptions options;
      options.threads = args->threads;
      options.progress_every_seconds = args->progress;
      options.force = args->force;
      options.checkpoint_interval = args->checkpoint_every;
      options.stop_on_signals = true;
      if (!args->resume.empty()) {
        if (!args->scene.empty() || !args->out.empty()) {
          throw std::runtime_error("--resume DIR continues the run in DIR with its stored scene: give no SCENE or --out");
        }
        options.out_dir = args->resume;
        report(resume_run(options, std::cout), args->resume);
        return;
      }
      if (args->scene.empty()) throw std::runtime_error("run: give a SCENE file (or --resume DIR)");
      std::vector<SceneOverride> overrides;
      if (args->seed) overrides.push_back({"run.seed", std::to_string(*args->seed)});
      for (const std::string& s : args->set) overrides.push_back(parse_override(s));
      Scene scene = load_scene_with_overrides(args->scene, overrides);
      load_imported_particles(scene);  // [particles] from = "file"
      const MadeDirectory made(output_directory_of(args->scene, args->out));
      args->out = prepare_output_directory(args->scene, args->out).string();
      options.out_dir = args->out;
      report(run_scene(scene, options, std::cout), args->out);
    });
  });
}

}  // namespace sandpile::cli
