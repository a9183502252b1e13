#include "analysis/network/base_pressure.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <unordered_map>

#include "analysis/surface_profile.hpp"

namespace sandpile {
namespace {

// The mean and the standard error of the mean of `values` (0 for a single value).
std::pair<double, double> mean_and_error(const std::vector<double>& values) {
  double mean = 0.0;
  for (double v : values) mean += v / double(values.size());
  if (values.size() < 2) return {mean, 0.0};
  double squares = 0.0;
  for (double v : values) squares += (v - mean) * (v - mean);
  return {mean, std::sqrt(squares / double(values.size() - 1) / double(values.size()))};
}

}  // namespace

BasePressure base_pressure(const Frame& frame, const PlateGeometry& plate, const BasePressureOptions& o) {
  if (!(o.bin_width > 0.0)) throw std::invalid_argument("base pressure: the bin width must be positive");
  if (!(o.density > 0.0)) throw std::invalid_argument("base pressure: the density must be positive");
  if (!(o.gravity > 0.0)) throw std::invalid_argument("base pressure: gravity must be positive");
  const double depth = plate.y_max - plate.y_min;
  if (!(std::isfinite(depth) && depth > 0.0)) {
    throw std::invalid_argument("base pressure: the plate needs its depth (y_front and y_rear of --plate, or a scene)");
  }
  BasePressure out;
  // Bins from the centre line to the farther plate edge; the last may be partial (its area is the plate's part).
  const double reach = std::max(o.centre_x - plate.x_min, plate.x_max - o.centre_x);
  const std::size_t bins = std::size_t(std::ceil(reach / o.bin_width - 1e-9));
  for (std::size_t b = 0; b < bins; ++b) {
    PressureBin bin;
    bin.from = double(b) * o.bin_width;
    bin.to = std::min(double(b + 1) * o.bin_width, reach);
    out.profile.push_back(bin);
  }
  std::unordered_map<std::int64_t, std::size_t> row;
  for (std::size_t i = 0; i < frame.size(); ++i) {
    if (!on_plate(plate, frame.position[i])) continue;
    row.emplace(frame.id[i], i);
    const double r = frame.radius[i];
    out.heap_weight += o.density * 4.0 / 3.0 * std::numbers::pi * r * r * r * o.gravity;
  }
  for (const FrameContact& c : frame.contacts) {
    if (!c.with_wall) continue;
    const auto found = row.find(c.a);
    if (found == row.end()) continue;
    const double tolerance = 1e-6 * frame.radius[found->second];
    if (std::abs(c.point.z() - plate.top) > tolerance || c.point.x() < plate.x_min || c.point.x() > plate.x_max) continue;
    const double up = (c.normal_force + c.tangential_force).z();
    out.plate_normal_force += up;
    ++out.plate_contacts;
    const std::size_t b = std::min(std::size_t(std::abs(c.point.x() - o.centre_x) / o.bin_width), bins - 1);
    out.profile[b].force += up;
    ++out.profile[b].contacts;
  }
  for (PressureBin& bin : out.profile) {
    // The plate's area at distances [from, to) from the centre line, on both sides.
    const double left = std::clamp(o.centre_x - bin.from, plate.x_min, plate.x_max) -
                        std::clamp(o.centre_x - bin.to, plate.x_min, plate.x_max);
    const double right = std::clamp(o.centre_x + bin.to, plate.x_min, plate.x_max) -
                         std::clamp(o.centre_x + bin.from, plate.x_min, plate.x_max);
    const double area = (left + right) * depth;
    bin.pressure = area > 0.0 ? bin.force / area : 0.0;
    out.peak_pressure = std::max(out.peak_pressure, bin.pressure);
  }
  out.centre_to_peak_ratio = out.peak_pressure > 0.0 && !out.profile.empty() ? out.profile[0].pressure / out.peak_pressure : 0.0;
  return out;
}

PooledBasePressure pool_base_pressure(const std::vector<BasePressure>& frames) {
  PooledBasePressure pooled;
  pooled.frames = frames.size();
  if (frames.empty()) return pooled;
  const std::size_t bins = frames.front().profile.size();
  for (const BasePressure& f : frames) {
    if (f.profile.size() != bins) throw std::invalid_argument("base pressure: the frames' plates differ (their bins do not match)");
  }
  auto over_frames = [&](auto value) {
    std::vector<double> v;
    for (const BasePressure& f : frames) v.push_back(value(f));
    return mean_and_error(v);
  };
  std::tie(pooled.mean.heap_weight, pooled.heap_weight_error) = over_frames([](const BasePressure& f) { return f.heap_weight; });
  std::tie(pooled.mean.plate_normal_force, pooled.plate_normal_force_error) =
      over_frames([](const BasePressure& f) { return f.plate_normal_force; });
  std::tie(pooled.mean.centre_to_peak_ratio, pooled.centre_to_peak_ratio_error) =
      over_frames([](const BasePressure& f) { return f.centre_to_peak_ratio; });
  pooled.mean.plate_contacts = std::size_t(std::lround(over_frames([](const BasePressure& f) { return double(f.plate_contacts); }).first));
  pooled.mean.peak_pressure = over_frames([](const BasePressure& f) { return f.peak_pressure; }).first;
  pooled.mean.profile = frames.front().profile;
  for (std::size_t b = 0; b < bins; ++b) {
    PressureBin& bin = pooled.mean.profile[b];
    bin.force = over_frames([&](const BasePressure& f) { return f.profile[b].force; }).first;
    double error = 0.0;
    std::tie(bin.pressure, error) = over_frames([&](const BasePressure& f) { return f.profile[b].pressure; });
    bin.contacts = std::size_t(std::lround(over_frames([&](const BasePressure& f) { return double(f.profile[b].contacts); }).first));
    pooled.pressure_error.push_back(error);
  }
  return pooled;
}

}  // namespace sandpile
