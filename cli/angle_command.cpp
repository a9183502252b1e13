// `sandpile angle` (JSON) and `sandpile profile` (CSV): the heap's repose angle and surface.
#include <fstream>
#include <iostream>
#include <memory>

#include <nlohmann/json.hpp>

#include "analysis/tail_criteria.hpp"
#include "cli/angle_report.hpp"
#include "cli/axisymmetric_angle_report.hpp"
#include "cli/drum_angle_report.hpp"
#include "cli/commands.hpp"
#include "cli/frame_source.hpp"

namespace sandpile::cli {
namespace {

struct AngleArguments {
  FrameSource source;
  AngleOptions options{.method = method_name(kDefaultAngleMethod)};
  std::string out;
};

void write_output(const std::string& path, const std::string& text) {
  if (path.empty()) {
    std::cout << text;
    return;
  }
  std::ofstream out(path);
  if (!out) throw std::runtime_error(path + ": cannot write");
  out << text;
}

void add_common(CLI::App* c, AngleArguments& a) {
  a.source.add_options(*c);
  c->add_option("--bin", a.options.bin, "profile bin width in sphere diameters")->capture_default_str();
  c->add_option("--out", a.out, "write to this file instead of standard output");
}

}  // namespace

void add_angle_commands(CLI::App& app) {
  auto args = std::make_shared<AngleArguments>();
  CLI::App* angle = app.add_subcommand("angle", "angle of repose of the heap on the plate (JSON)");
  add_common(angle, *args);
  angle->add_option("--window-fraction", args->options.window_fraction,
                    "fit the slope between these fractions of each side's height (default 0.2 0.8)")
      ->expected(2);
  angle->add_option("--window-distance", args->options.window_distance,
                    "fit the slope between these distances from the plate edge, in diameters")
      ->expected(2);
  angle->add_option("--alpha-probe", args->options.alpha_probe,
                    "probe radius of the alpha-shape surface method, in diameters")->capture_default_str();
  angle->add_option("--method", args->options.method,
                    "tail criterion of the fit (height_fraction, apex_distance, foot_layer, slope_run; "
                    "docs/ANALYSIS.md); --window-* choose a fixed window instead")
      ->capture_default_str();
  auto azimuths = std::make_shared<int>(4);
  angle->add_option("--azimuths", *azimuths,
                    "a heap round an axis: the silhouettes' views, at k 180/N degrees (docs/ANALYSIS.md)")
      ->capture_default_str();
  auto drum_from = std::make_shared<std::optional<double>>();
  angle->add_option("--from", *drum_from,
                    "a rotating drum: average the frames from this time (s; default one revolution after the spin is steady)");
  angle->callback([angle, args, azimuths, drum_from] {
    const std::optional<double>& drum_from_time = *drum_from;
    run_reporting_errors([&] {
      const auto given = [&](const char* option) { return angle->count(option) > 0; };
      if (const std::optional<SceneDrum> drum = args->source.drum()) {
        for (const char* option : {"--frame", "--time", "--plate", "--axis", "--azimuths"}) {
          if (given(option)) {
            throw std::runtime_error(std::string(option) + ": a rotating drum's angle is averaged over its frames from "
                                     "--from on; there is no frame, plate or axis to choose");
          }
        }
        // The dynamic angle: every frame from a revolution after the spin became steady (or --from).
        const double from = drum_from_time ? *drum_from_time : drum->averaged_from();
        const std::vector<Frame> frames = args->source.load_series(false);
        const double d = frames.empty() ? 0.0 : typical_diameter(frames.back());
        write_output(args->out, drum_angle_report(frames, drum->axis, d, args->options.bin, from, args->source.input()).dump(2) + "\n");
        return;
      }
      if (drum_from_time) throw std::runtime_error("--from: for a rotating drum's run only");
      const Frame frame = args->source.load(false);
      const std::optional<HeapAxis> axis = args->source.heap_axis();
      if (!axis && given("--azimuths")) throw std::runtime_error("--azimuths: for a heap round an axis only (the slot's heap has two sides)");
      const nlohmann::ordered_json j =
          axis ? axisymmetric_angle_report(frame, *axis, typical_diameter(frame, *axis), args->options, *azimuths,
                                           args->source.input())
               : angle_report(frame, args->source.plate_geometry(), args->options, args->source.input());
      write_output(args->out, j.dump(2) + "\n");
    });
  });

  auto profile_args = std::make_shared<AngleArguments>();
  auto method = std::make_shared<std::string>("bins");
  CLI::App* profile = app.add_subcommand("profile", "surface profile of the heap on the plate (CSV)");
  add_common(profile, *profile_args);
  profile->add_option("--method", *method, "bins (highest top per bin) or alpha (every exposed sphere)")
      ->check(CLI::IsMember({"bins", "alpha"}))->capture_default_str();
  profile->add_option("--alpha-probe", profile_args->options.alpha_probe, "alpha-shape probe radius, in diameters")
      ->capture_default_str();
  profile->callback([profile_args, method] {
    run_reporting_errors([&] {
      const Frame frame = profile_args->source.load(false);
      const SurfaceProfile p = chosen_profile(frame, profile_args->source.plate_geometry(), *method,
                                              profile_args->options.bin, profile_args->options.alpha_probe);
      std::ostringstream csv;
      csv.precision(17);  // every digit: a user refitting these points gets the fit `sandpile angle` reports
      csv << "side,distance_from_edge_m,x_m,height_m\n";
      for (const auto& [name, side] : {std::pair{"left", &p.left}, std::pair{"right", &p.right}}) {
        for (const ProfilePoint& q : *side) csv << name << "," << q.distance_from_edge << "," << q.x << "," << q.height << "\n";
      }
      write_output(profile_args->out, csv.str());
    });
  });
}

}  // namespace sandpile::cli
