// `sandpile angle` (JSON) and `sandpile profile` (CSV): the heap's repose angle and surface.
#include <fstream>
#include <iostream>
#include <memory>

#include "analysis/alpha_surface.hpp"
#include "analysis/repose_angle.hpp"
#include "analysis/tail_criteria.hpp"
#include "cli/commands.hpp"
#include "cli/frame_source.hpp"
#include "sim/io/json_writer.hpp"

namespace sandpile::cli {
namespace {

struct AngleArguments {
  FrameSource source;
  double bin = 1.0;                     // units of d
  std::vector<double> window_fraction;  // lower upper
  std::vector<double> window_distance;  // lower upper, units of d
  double alpha_probe = 1.0;             // units of d
  std::string method = method_name(kDefaultAngleMethod);
  std::string out;
};

JsonObject side_json(const SideFit& s) {
  JsonObject j;
  j.add("ok", s.ok);
  if (!s.ok) return j.add("problem", s.problem).add("points", s.points);
  return j.add("angle_degrees", s.angle_degrees)
      .add("angle_error_degrees", s.angle_error_degrees)
      .add("slope", s.slope)
      .add("slope_error", s.slope_error)
      .add("intercept_m", s.intercept)
      .add("r_squared", s.r_squared)
      .add("fitted_from_m", s.from)
      .add("fitted_to_m", s.to)
      .add("points", s.points);
}

JsonObject angle_json(const AngleResult& r, const std::string& window) {
  JsonObject j;
  j.add("ok", r.ok).add("sides_used", r.sides_used);
  if (r.ok) j.add("angle_degrees", r.angle_degrees).add("angle_error_degrees", r.angle_error_degrees);
  else j.add_null("angle_degrees");
  if (!r.problem.empty()) j.add("problem", r.problem);
  return j.add("window", window).add("left", side_json(r.left)).add("right", side_json(r.right));
}

// One tail criterion on one profile: the default result, and the spread over its neighbours.
JsonObject measured_json(const MeasuredAngle& m) {
  JsonObject j = angle_json(m.result, describe(m.method, default_parameters(m.method)));
  std::vector<JsonObject> variants;
  for (const auto& [p, r] : m.variants) {
    JsonObject v;
    v.add("a", p.a).add("b", p.b);
    if (r.ok) v.add("angle_degrees", r.angle_degrees);
    else v.add_null("angle_degrees");
    if (r.left.ok) v.add("left_degrees", r.left.angle_degrees);
    if (r.right.ok) v.add("right_degrees", r.right.angle_degrees);
    variants.push_back(v);
  }
  return j.add("method", method_name(m.method))
      .add("sensitivity_range_degrees", m.sensitivity_range_degrees)
      .add("sensitivity_range_left_degrees", m.sensitivity_range_left)
      .add("sensitivity_range_right_degrees", m.sensitivity_range_right)
      .add("sensitivity", variants);
}

FitWindow chosen_window(const AngleArguments& a, double diameter) {
  FitWindow w;
  if (!a.window_distance.empty()) {
    w.kind = FitWindow::Kind::distance_from_edge;
    w.lower = a.window_distance[0] * diameter;
    w.upper = a.window_distance[1] * diameter;
  } else if (!a.window_fraction.empty()) {
    w.lower = a.window_fraction[0];
    w.upper = a.window_fraction[1];
  }
  if (!(w.upper > w.lower)) throw std::runtime_error("the fit window's upper bound must exceed its lower bound");
  return w;
}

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
  c->add_option("--bin", a.bin, "profile bin width in sphere diameters")->capture_default_str();
  c->add_option("--out", a.out, "write to this file instead of standard output");
}

}  // namespace

void add_angle_commands(CLI::App& app) {
  auto args = std::make_shared<AngleArguments>();
  CLI::App* angle = app.add_subcommand("angle", "angle of repose of the heap on the plate (JSON)");
  add_common(angle, *args);
  angle->add_option("--window-fraction", args->window_fraction,
                    "fit the slope between these fractions of each side's height (default 0.2 0.8)")
      ->expected(2);
  angle->add_option("--window-distance", args->window_distance,
                    "fit the slope between these distances from the plate edge, in diameters")
      ->expected(2);
  angle->add_option("--alpha-probe", args->alpha_probe,
                    "probe radius of the alpha-shape surface method, in diameters")->capture_default_str();
  angle->add_option("--method", args->method,
                    "tail criterion of the fit (height_fraction, apex_distance, foot_layer, slope_run; "
                    "docs/ANALYSIS.md); --window-* choose a fixed window instead")
      ->capture_default_str();
  angle->callback([args] {
    run_reporting_errors([&] {
      const AngleMethod method = method_from_name(args->method);
      const Frame frame = args->source.load(false);
      const PlateGeometry plate = args->source.plate_geometry();
      const double d = typical_diameter(frame, plate);
      const SurfaceProfile profile = surface_profile(frame, plate, args->bin * d);
      // The second surface, side by side: every exposed surface sphere of a CGAL alpha shape.
      const SurfaceProfile exposed = alpha_shape_profile(frame, plate, args->alpha_probe * d);
      JsonObject bins_methods, alpha_methods;
      for (AngleMethod m : all_angle_methods()) {
        bins_methods.add(method_name(m), measured_json(measure_with_sensitivity(profile, m, d)));
        alpha_methods.add(method_name(m), measured_json(measure_with_sensitivity(exposed, m, d)));
      }
      JsonObject result, alpha_result;
      double sensitivity = 0.0;
      std::vector<JsonObject> sensitivity_list;
      if (!args->window_distance.empty() || !args->window_fraction.empty()) {
        const FitWindow window = chosen_window(*args, d);
        result = angle_json(repose_angle(profile, window), window.describe());
        alpha_result = angle_json(repose_angle(exposed, window), window.describe());
        double lowest = 1e300, highest = -1e300;
        for (const SensitivityEntry& e : window_sensitivity(profile)) {
          if (e.result.ok) lowest = std::min(lowest, e.result.angle_degrees), highest = std::max(highest, e.result.angle_degrees);
          JsonObject s;
          s.add("a", e.window.lower).add("b", e.window.upper);
          if (e.result.ok) s.add("angle_degrees", e.result.angle_degrees);
          else s.add_null("angle_degrees");
          sensitivity_list.push_back(s);
        }
        if (lowest <= highest) sensitivity = highest - lowest;
      } else {
        const MeasuredAngle m = measure_with_sensitivity(profile, method, d);
        result = measured_json(m);
        alpha_result = measured_json(measure_with_sensitivity(exposed, method, d));
        sensitivity = m.sensitivity_range_degrees;
        for (const auto& [p, r] : m.variants) {
          JsonObject s;
          s.add("a", p.a).add("b", p.b);
          if (r.ok) s.add("angle_degrees", r.angle_degrees);
          else s.add_null("angle_degrees");
          sensitivity_list.push_back(s);
        }
      }
      JsonObject j;
      JsonObject plate_json;
      plate_json.add("x_min_m", plate.x_min).add("x_max_m", plate.x_max).add("top_m", plate.top);
      JsonObject methods;
      methods.add("bins", bins_methods).add("alpha_shape", alpha_methods);
      j.add("input", args->source.input()).add("time", frame.time).add("step", (long long)frame.step)
          .add("plate", plate_json)
          .add("diameter_m", d).add("bin_width_m", profile.bin_width)
          .add("heap_particles", profile.heap_particles).add("heap_height_m", profile.heap_height)
          .add("surface", "highest sphere top per bin")
          .add("result", result)
          .add("alpha_shape_result", alpha_result.add("exposed_spheres", exposed.left.size() + exposed.right.size())
                                                 .add("probe_radius_m", args->alpha_probe * d))
          .add("window_sensitivity", sensitivity_list)
          .add("sensitivity_range_degrees", sensitivity)
          .add("methods", methods);
      write_output(args->out, j.str() + "\n");
    });
  });

  auto profile_args = std::make_shared<AngleArguments>();
  auto method = std::make_shared<std::string>("bins");
  CLI::App* profile = app.add_subcommand("profile", "surface profile of the heap on the plate (CSV)");
  add_common(profile, *profile_args);
  profile->add_option("--method", *method, "bins (highest top per bin) or alpha (every exposed sphere)")
      ->check(CLI::IsMember({"bins", "alpha"}))->capture_default_str();
  profile->add_option("--alpha-probe", profile_args->alpha_probe, "alpha-shape probe radius, in diameters")
      ->capture_default_str();
  profile->callback([profile_args, method] {
    run_reporting_errors([&] {
      const Frame frame = profile_args->source.load(false);
      const PlateGeometry plate = profile_args->source.plate_geometry();
      const double d = typical_diameter(frame, plate);
      const SurfaceProfile p = *method == "alpha" ? alpha_shape_profile(frame, plate, profile_args->alpha_probe * d)
                                                  : surface_profile(frame, plate, profile_args->bin * d);
      std::ostringstream csv;
      csv << "side,distance_from_edge_m,x_m,height_m\n";
      for (const auto& [name, side] : {std::pair{"left", &p.left}, std::pair{"right", &p.right}}) {
        for (const ProfilePoint& q : *side) csv << name << "," << q.distance_from_edge << "," << q.x << "," << q.height << "\n";
      }
      write_output(profile_args->out, csv.str());
    });
  });
}

}  // namespace sandpile::cli
