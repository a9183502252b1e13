#include <filesystem>
#include <iostream>
#include <memory>
#include <stdexcept>

#include "cli/commands.hpp"
#include "sim/run_driver.hpp"
#include "sim/scene/scene_error.hpp"
#include "sim/scene/scene_parser.hpp"

namespace sandpile::cli {
namespace {

int code = 0;

struct RunArguments {
  std::string scene;
  std::string out;  // default: out/<scene file name without extension>, created
  int threads = 1;
  double progress = 5.0;
};

// No --out: out/<scene name>, ours to create. A named directory may lack only its last level;
// a missing parent is a mistake worth telling (run_scene then checks it is writable).
void prepare_output_directory(RunArguments& args) {
  std::filesystem::path out = args.out;
  if (!args.out.empty() && std::filesystem::exists(out) && !std::filesystem::is_directory(out)) {
    throw std::runtime_error(args.out + ": is a file, not a directory; --out names the directory that "
                             "run.h5 and summary.json are written into");
  }
  if (args.out.empty()) {
    out = std::filesystem::path("out") / std::filesystem::path(args.scene).stem();
    std::filesystem::create_directories(out);
  } else if (!std::filesystem::exists(out) && std::filesystem::is_directory(out.parent_path().empty() ? "." : out.parent_path())) {
    std::filesystem::create_directory(out);
  }
  args.out = out.string();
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
  run->add_option("scene", args->scene, "scene file (TOML, see docs/SCENE.md)")->required();
  run->add_option("--out", args->out,
                  "output directory; its parent must exist (default: out/SCENE_NAME, created)");
  run->add_option("--threads", args->threads, "OpenMP threads")->check(CLI::Range(1, 1024))->capture_default_str();
  run->add_option("--progress", args->progress, "seconds of wall time between progress lines (0: none)")
      ->capture_default_str();
  run->callback([args] {
    run_reporting_errors([&] {
      const Scene scene = load_scene(args->scene);
      prepare_output_directory(*args);
      const RunSummary s = run_scene(scene, RunOptions{args->out, args->threads, args->progress}, std::cout);
      std::cout << "done: " << s.steps << " steps, " << s.simulated_time << " s simulated in "
                << s.wall_seconds << " s wall (" << s.particle_steps_per_second
                << " particle-steps/s)\n"
                << "particles on the plate: " << s.particles_on_plate << " of " << s.initial_particles
                << "; " << (s.at_rest ? "at rest since t = " + std::to_string(*s.rest_time) + " s"
                                      : std::string("not at rest at the end time"))
                << "\nwrote " << args->out << "/run.h5 (" << s.frames << " frames) and "
                << args->out << "/summary.json\n";
    });
  });
}

}  // namespace sandpile::cli
