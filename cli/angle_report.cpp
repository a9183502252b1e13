// The report of `sandpile angle`, built once for the command line and the Python module.
#include "cli/angle_report.hpp"

#include <stdexcept>

#include "analysis/alpha_surface.hpp"
#include "analysis/heap_verdict.hpp"
#include "analysis/repose_angle.hpp"
#include "analysis/tail_criteria.hpp"
#include "cli/frame_source.hpp"

namespace sandpile::cli {
namespace {

using Json = nlohmann::ordered_json;

Json angle_json(const AngleResult& r, const std::string& window) {
  Json j{{"ok", r.ok}, {"sides_used", r.sides_used}};
  if (r.ok) {
    j["angle_degrees"] = r.angle_degrees;
    j["angle_error_degrees"] = r.angle_error_degrees;
  } else {
    j["angle_degrees"] = nullptr;
  }
  if (!r.problem.empty()) j["problem"] = r.problem;
  j["window"] = window;
  j["left"] = side_json(r.left);
  j["right"] = side_json(r.right);
  return j;
}

// One tail criterion on one profile: the default result, and the spread over its neighbours.
Json measured_json(const MeasuredAngle& m) {
  Json j = angle_json(m.result, describe(m.method, default_parameters(m.method)));
  Json variants = Json::array();
  for (const auto& [p, r] : m.variants) {
    Json v{{"a", p.a}, {"b", p.b}};
    v["angle_degrees"] = r.ok ? Json(r.angle_degrees) : Json(nullptr);
    if (r.left.ok) v["left_degrees"] = r.left.angle_degrees;
    if (r.right.ok) v["right_degrees"] = r.right.angle_degrees;
    variants.push_back(v);
  }
  j["method"] = method_name(m.method);
  j["sensitivity_range_degrees"] = m.sensitivity_range_degrees;
  j["sensitivity_range_left_degrees"] = m.sensitivity_range_left;
  j["sensitivity_range_right_degrees"] = m.sensitivity_range_right;
  j["sensitivity"] = variants;
  return j;
}

FitWindow chosen_window(const AngleOptions& a, double diameter) {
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

// A result whose heap did not form keeps its fit for the record, but gives no angle.
void mark_no_heap(Json& r, const std::string& reason) {
  if (r["ok"].get<bool>()) {
    r["fitted_angle_degrees"] = r["angle_degrees"];
    r["fitted_angle_error_degrees"] = r["angle_error_degrees"];
    r.erase("angle_error_degrees");
  }
  r["ok"] = false;
  r["angle_degrees"] = nullptr;
  r["no_heap"] = true;
  r["problem"] = "no heap: " + reason;
}

}  // namespace

Json side_json(const SideFit& s) {
  if (!s.ok) return Json{{"ok", s.ok}, {"problem", s.problem}, {"points", s.points}};
  return Json{{"ok", s.ok},
              {"angle_degrees", s.angle_degrees},
              {"angle_error_degrees", s.angle_error_degrees},
              {"slope", s.slope},
              {"slope_error", s.slope_error},
              {"intercept_m", s.intercept},
              {"r_squared", s.r_squared},
              {"fitted_from_m", s.from},
              {"fitted_to_m", s.to},
              {"points", s.points}};
}

Json angle_report(const Frame& frame, const PlateGeometry& plate, const AngleOptions& options, const std::string& input) {
  const AngleMethod method = options.method.empty() ? kDefaultAngleMethod : method_from_name(options.method);
  const double d = typical_diameter(frame, plate);
  const SurfaceProfile profile = surface_profile(frame, plate, options.bin * d);
  // The second surface, side by side: every exposed surface sphere of a CGAL alpha shape.
  const SurfaceProfile exposed = alpha_shape_profile(frame, plate, options.alpha_probe * d);
  Json bins_methods = Json::object(), alpha_methods = Json::object();
  for (AngleMethod m : all_angle_methods()) {
    bins_methods[method_name(m)] = measured_json(measure_with_sensitivity(profile, m, d));
    alpha_methods[method_name(m)] = measured_json(measure_with_sensitivity(exposed, m, d));
  }
  Json result, alpha_result;
  AngleResult chosen;  // the criterion's fit on the bins surface, which the heap verdict reads
  double sensitivity = 0.0;
  Json sensitivity_list = Json::array();
  auto sensitivity_entry = [](double a, double b, const AngleResult& r) {
    return Json{{"a", a}, {"b", b}, {"angle_degrees", r.ok ? Json(r.angle_degrees) : Json(nullptr)}};
  };
  if (!options.window_distance.empty() || !options.window_fraction.empty()) {
    const FitWindow window = chosen_window(options, d);
    chosen = repose_angle(profile, window);
    result = angle_json(chosen, window.describe());
    alpha_result = angle_json(repose_angle(exposed, window), window.describe());
    double lowest = 1e300, highest = -1e300;
    for (const SensitivityEntry& e : window_sensitivity(profile)) {
      if (e.result.ok) lowest = std::min(lowest, e.result.angle_degrees), highest = std::max(highest, e.result.angle_degrees);
      sensitivity_list.push_back(sensitivity_entry(e.window.lower, e.window.upper, e.result));
    }
    if (lowest <= highest) sensitivity = highest - lowest;
  } else {
    const MeasuredAngle m = measure_with_sensitivity(profile, method, d);
    chosen = m.result;
    result = measured_json(m);
    alpha_result = measured_json(measure_with_sensitivity(exposed, method, d));
    sensitivity = m.sensitivity_range_degrees;
    for (const auto& [p, r] : m.variants) sensitivity_list.push_back(sensitivity_entry(p.a, p.b, r));
  }
  const HeapVerdict verdict = heap_verdict(profile, chosen, d);
  Json heap{{"formed", verdict.formed}};
  if (!verdict.formed) {
    heap["reason"] = verdict.reason;
    mark_no_heap(result, verdict.reason);
    mark_no_heap(alpha_result, verdict.reason);
    // Every criterion's entry too: the method comparison (scripts/compare-angle-methods) must not
    // count a layer's fit as an angle.
    for (Json* methods : {&bins_methods, &alpha_methods}) {
      for (auto& [name, entry] : methods->items()) mark_no_heap(entry, verdict.reason);
    }
  }
  alpha_result["exposed_spheres"] = exposed.left.size() + exposed.right.size();
  alpha_result["probe_radius_m"] = options.alpha_probe * d;
  Json j{{"input", input}, {"time", frame.time}, {"step", frame.step},
         {"plate", {{"x_min_m", plate.x_min}, {"x_max_m", plate.x_max}, {"top_m", plate.top}}},
         {"diameter_m", d}, {"diameter_from", typical_diameter_source(frame)}, {"bin_width_m", profile.bin_width},
         {"heap_particles", profile.heap_particles}, {"heap_height_m", profile.heap_height},
         {"surface", "highest sphere top per bin"},
         {"heap", heap},
         {"result", result},
         {"alpha_shape_result", alpha_result},
         {"window_sensitivity", sensitivity_list},
         {"sensitivity_range_degrees", sensitivity},
         {"methods", {{"bins", bins_methods}, {"alpha_shape", alpha_methods}}}};
  return j;
}

SurfaceProfile chosen_profile(const Frame& frame, const PlateGeometry& plate, const std::string& method, double bin,
                              double alpha_probe) {
  const double d = typical_diameter(frame, plate);
  if (method == "alpha") return alpha_shape_profile(frame, plate, alpha_probe * d);
  if (method != "bins") throw std::invalid_argument("profile method \"" + method + "\": expected bins or alpha");
  return surface_profile(frame, plate, bin * d);
}

}  // namespace sandpile::cli
