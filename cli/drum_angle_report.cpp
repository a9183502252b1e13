#include "cli/drum_angle_report.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace sandpile::cli {

using Json = nlohmann::ordered_json;

Json drum_angle_report(const std::vector<Frame>& frames, const DrumAxis& drum, double diameter, double bin, double from,
                       const std::string& input) {
  if (!(bin > 0.0)) throw std::invalid_argument("--bin: expected a positive width in diameters");
  Json per_frame = Json::array();
  std::vector<double> angles;
  for (const Frame& f : frames) {
    if (f.time < from) continue;
    const DrumSurface s = drum_surface(f, drum, bin * diameter);
    Json j{{"time", f.time}, {"step", f.step}, {"ok", s.ok}};
    if (s.ok) {
      j["angle_degrees"] = s.angle_degrees;
      j["points"] = s.fitted.size();
      j["r_squared"] = s.fit.r_squared;
      angles.push_back(s.angle_degrees);
    } else {
      j["problem"] = s.problem;
    }
    per_frame.push_back(j);
  }
  if (per_frame.empty()) {
    throw std::runtime_error(input + ": no frame at or after t = " + std::to_string(from) + " s (the last is at " +
                             (frames.empty() ? std::string("none") : std::to_string(frames.back().time)) +
                             " s); give --from an earlier time or run longer");
  }
  Json result{{"frames", per_frame.size()}, {"frames_fitted", angles.size()}};
  if (!angles.empty()) {
    double mean = 0.0;
    for (double a : angles) mean += a / double(angles.size());
    result["ok"] = true;
    result["angle_degrees"] = mean;
    if (angles.size() > 1) {
      double squares = 0.0;
      for (double a : angles) squares += (a - mean) * (a - mean);
      const double sd = std::sqrt(squares / double(angles.size() - 1));
      result["sd_degrees"] = sd;
      // Frames of one run are correlated: se is a lower bound of the mean's error.
      result["se_degrees"] = sd / std::sqrt(double(angles.size()));
    }
  } else {
    result["ok"] = false;
    result["angle_degrees"] = nullptr;
    result["problem"] = "no frame's surface could be fitted";
  }
  return Json{{"input", input},
              {"geometry", "rotating drum"},
              {"drum", {{"radius_m", drum.radius}, {"spin_rad_per_s", drum.spin},
                        {"rpm", drum.spin * 60.0 / (2.0 * std::numbers::pi)}}},
              {"from_s", from},
              {"diameter_m", diameter},
              {"bin_width_m", bin * diameter},
              {"surface", "highest sphere top per bin across the drum, seen along its axis; "
                          "the middle half of the surface's chord fitted"},
              {"result", result},
              {"per_frame", per_frame}};
}

}  // namespace sandpile::cli
