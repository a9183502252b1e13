#include "cli/drum_angle_report.hpp"

#include <numbers>
#include <stdexcept>

namespace sandpile::cli {

using Json = nlohmann::ordered_json;

Json drum_angle_report(const std::vector<Frame>& frames, const DrumAxis& drum, double diameter, double bin, double from,
                       const std::string& input) {
  if (!(bin > 0.0)) throw std::invalid_argument("--bin: expected a positive width in diameters");
  const DrumDynamicAngle a = drum_dynamic_angle(frames, drum, bin * diameter, from);
  if (a.frames.empty()) {
    throw std::runtime_error(input + ": no frame at or after t = " + std::to_string(from) + " s (the last is at " +
                             (frames.empty() ? std::string("none") : std::to_string(frames.back().time)) +
                             " s); give --from an earlier time or run longer");
  }
  Json per_frame = Json::array();
  for (const DrumFrameAngle& f : a.frames) {
    Json j{{"time", f.time}, {"step", f.step}, {"ok", f.surface.ok}};
    if (f.surface.ok) {
      j["angle_degrees"] = f.surface.angle_degrees;
      j["points"] = f.surface.fitted.size();
      j["r_squared"] = f.surface.fit.r_squared;
    } else {
      j["problem"] = f.surface.problem;
    }
    per_frame.push_back(j);
  }
  Json result{{"frames", a.frames.size()}, {"frames_fitted", a.fitted}};
  if (a.fitted > 0) {
    result["ok"] = true;
    result["angle_degrees"] = a.mean_degrees;
    if (a.fitted > 1) {
      result["sd_degrees"] = a.sd_degrees;
      result["se_degrees"] = a.se_degrees;  // a lower bound: the frames of one run are correlated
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
