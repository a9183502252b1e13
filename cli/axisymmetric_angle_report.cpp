#include "cli/axisymmetric_angle_report.hpp"

#include <stdexcept>

#include "analysis/heap_verdict.hpp"
#include "analysis/tail_criteria.hpp"

namespace sandpile::cli {
namespace {

using Json = nlohmann::ordered_json;

// The radial profile has one side, all the way round: its fit is the result.
Json radial_json(const MeasuredAngle& m) {
  const SideFit& side = m.result.left;
  Json j{{"ok", side.ok}};
  j["angle_degrees"] = side.ok ? Json(side.angle_degrees) : Json(nullptr);
  if (side.ok) j["angle_error_degrees"] = side.angle_error_degrees;
  else j["problem"] = side.problem;
  j["profile"] = "radial: each ring's height the mean of its cells' highest tops";
  j["method"] = method_name(m.method);
  j["window"] = describe(m.method, default_parameters(m.method));
  j["side"] = side_json(side);
  j["sensitivity_range_degrees"] = m.sensitivity_range_left;
  Json variants = Json::array();
  for (const auto& [p, r] : m.variants) {
    variants.push_back(Json{{"a", p.a}, {"b", p.b}, {"angle_degrees", r.left.ok ? Json(r.left.angle_degrees) : Json(nullptr)}});
  }
  j["sensitivity"] = variants;
  return j;
}

Json silhouette_json(const AxisymmetricAngle& a) {
  Json views = Json::array();
  for (std::size_t k = 0; k < a.silhouettes.size(); ++k) {
    const MeasuredAngle& m = a.silhouettes[k];
    views.push_back(Json{{"azimuth_degrees", a.azimuths_degrees[k]},
                         {"left", side_json(m.result.left)},
                         {"right", side_json(m.result.right)},
                         {"sensitivity_range_degrees", m.sensitivity_range_degrees}});
  }
  Json j{{"azimuths", a.silhouettes.size()}, {"sides_fitted", a.silhouette_sides}};
  j["mean_degrees"] = a.silhouette_sides > 0 ? Json(a.silhouette_mean_degrees) : Json(nullptr);
  j["sd_degrees"] = a.silhouette_sides > 1 ? Json(a.silhouette_sd_degrees) : Json(nullptr);
  j["se_degrees"] = a.silhouette_sides > 1 ? Json(a.silhouette_se_degrees) : Json(nullptr);
  j["views"] = views;
  return j;
}

}  // namespace

Json axisymmetric_angle_report(const Frame& frame, const HeapAxis& axis, double diameter, const AngleOptions& options,
                               int azimuths, const std::string& input) {
  if (!options.window_fraction.empty() || !options.window_distance.empty()) {
    throw std::invalid_argument("--window-fraction and --window-distance are for the slot's two-sided profile; "
                                "a heap round an axis is fitted with --method (its criteria)");
  }
  if (!(options.bin > 0.0)) throw std::invalid_argument("--bin: expected a positive width in diameters");
  if (azimuths < 1) throw std::invalid_argument("--azimuths: expected at least 1 view");
  const AngleMethod method = options.method.empty() ? kDefaultAngleMethod : method_from_name(options.method);
  const AxisymmetricAngle a =
      measure_axisymmetric_heap(frame, axis, diameter, azimuths, method, options.bin * diameter);
  Json result = radial_json(a.radial);
  const HeapVerdict verdict = heap_verdict(a.radial_profile, a.radial.result, diameter);
  Json heap{{"formed", verdict.formed}};
  if (!verdict.formed) {
    heap["reason"] = verdict.reason;
    if (result["ok"].get<bool>()) result["fitted_angle_degrees"] = result["angle_degrees"];
    result["ok"] = false;
    result["angle_degrees"] = nullptr;
    result["no_heap"] = true;
    result["problem"] = "no heap: " + verdict.reason;
  }
  return Json{{"input", input},
              {"time", frame.time},
              {"step", frame.step},
              {"geometry", "axisymmetric"},
              {"axis", {{"x_m", axis.x}, {"y_m", axis.y}, {"base_m", axis.base},
                        {"edge_radius_m", a.edge_radius},
                        {"edge", std::isfinite(axis.edge_radius) ? "the base's rim" : "the heap's farthest sphere"}}},
              {"diameter_m", diameter},
              {"bin_width_m", a.radial_profile.bin_width},
              {"heap_particles", a.radial_profile.heap_particles},
              {"heap_height_m", a.radial_profile.heap_height},
              {"heap", heap},
              {"result", result},
              {"silhouette", silhouette_json(a)}};
}

}  // namespace sandpile::cli
