// `sandpile stress`: coarse-grained continuum fields of a frame (density, velocity, kinetic,
// contact and wall stress) on a grid, as VTK image data for ParaView, with each frame's momentum
// balance and the walls' traction on the base in DIR/stress.json (docs/NETWORK.md).
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>

#include "cli/commands.hpp"
#include "cli/region_option.hpp"
#include "cli/frame_source.hpp"
#include "cli/stress_report.hpp"
#include "viz/field_files.hpp"
#include "viz/vtk_files.hpp"

namespace sandpile::cli {
namespace {

struct StressArguments {
  FrameSource source;
  StressOptions options;
  std::string out;
  bool all_frames = false;
};

void write_text(const std::filesystem::path& path, const std::string& text) {
  if (!(std::ofstream(path) << text)) throw std::runtime_error(path.string() + ": cannot write");
}

void run_stress(StressArguments& args) {
  const std::string& input = args.source.input();
  args.source.require_run_contacts("contact stress");
  std::vector<Frame> frames = args.all_frames ? args.source.load_series() : std::vector<Frame>{args.source.load()};
  if (args.all_frames) {
    // A run's first frame (and any before the first contact) has no contacts: skipped, and said.
    std::size_t skipped = 0;
    std::erase_if(frames, [&](const Frame& f) { return f.contacts.empty() ? (++skipped, true) : false; });
    if (frames.empty()) throw std::runtime_error(input + ": no frame has contacts; the stress fields need contact forces");
    if (skipped) std::cout << "skipped " << skipped << " frame(s) without contacts\n";
  }
  const std::filesystem::path dir(args.out);
  nlohmann::ordered_json summary;
  summary["frames"] = nlohmann::ordered_json::array();
  std::vector<PvdEntry> series;
  for (const Frame& frame : frames) {
    StressReport report = stress_report(args.source, frame, args.options);
    try {  // only once a frame was measured: a refusal leaves nothing behind
      std::filesystem::create_directories(dir);
    } catch (const std::filesystem::filesystem_error& e) {
      throw std::runtime_error("--out " + args.out + ": cannot make the directory (" + e.code().message() + ")");
    }
    const std::string stem = "fields_" + std::to_string(frame.step);
    write_fields_vti(report.fields, report.balance, dir / (stem + ".vti"));
    report.json["files"] = {{"vti", stem + ".vti"}};
    if (args.options.csv) {
      write_text(dir / (stem + ".csv"), report.csv);
      report.json["files"]["csv"] = stem + ".csv";
    }
    series.push_back({frame.time, stem + ".vti"});
    const auto& b = report.json["balance"];
    std::cout << "step " << frame.step << ": " << report.fields.grid.size() << " grid points, balance residual "
              << b["relative_residual"].dump() << " of rho g over " << b["interior_points"].get<std::size_t>()
              << " interior points, walls carry " << report.json["wall_force_over_weight"].dump() << " of the region's weight\n";
    if (report.json["wall_contacts"].get<std::size_t>() == 0) {
      std::cout << "note: the frame has no wall contacts (for dumps, give --wall-contacts): no wall force, no base traction, "
                   "and the balance misses the walls' support\n";
    }
    summary["frames"].push_back(std::move(report.json));
    // Written after every frame: a stopped command keeps what it measured.
    write_pvd(series, dir / "fields.pvd");
    write_text(dir / "stress.json", summary.dump(2) + "\n");
  }
  std::cout << "wrote " << (dir / "stress.json").string() << " and " << (dir / "fields.pvd").string() << "\n";
}

}  // namespace

void add_stress_command(CLI::App& app) {
  auto args = std::make_shared<StressArguments>();
  CLI::App* command = app.add_subcommand(
      "stress", "coarse-grained density, velocity and stress fields of a frame on a grid (VTK image data), with their "
                "momentum balance and the walls' traction on the base (DIR/stress.json; docs/NETWORK.md)");
  args->source.add_options(*command);
  command->add_option("--out", args->out, "output directory (created)")->required()->check(CLI::NonexistentPath | CLI::ExistingDirectory);
  add_region_option(*command, args->options.region, "; the grid covers it with one kernel cutoff around");
  command->add_option("--kernel", args->options.kernel, "coarse-graining kernel: lucy or gaussian")->capture_default_str();
  command->add_option("--width", args->options.width,
                      "the kernel's width, its standard deviation along each axis (m; default: the mean diameter)");
  command->add_option("--spacing", args->options.spacing, "grid spacing (m; default: half the width)");
  command->add_option("--density", args->options.density, "particle density, kg/m^3 (default: the scene's)");
  command->add_option("--material-share", args->options.material_share,
                      "the balance is summed where the density is at least this share of the largest")
      ->capture_default_str();
  command->add_flag("--csv", args->options.csv, "also write each frame's fields at every grid point as CSV");
  command->add_flag("--all-frames", args->all_frames, "every frame of the input, not only --frame (a .pvd series)");
  command->callback([args] { run_reporting_errors([&] { run_stress(*args); }); });
}

}  // namespace sandpile::cli
