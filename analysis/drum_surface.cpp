#include "analysis/drum_surface.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include <gsl/gsl_statistics_double.h>

namespace sandpile {

DrumSurface drum_surface(const Frame& frame, const DrumAxis& drum, double bin_width) {
  if (!(bin_width > 0.0)) throw std::invalid_argument("profile bin width must be positive");
  if (!(drum.radius > 0.0)) throw std::invalid_argument("the drum's radius must be positive");
  DrumSurface out;
  const std::size_t bins = profile_bin_count(2.0 * drum.radius, bin_width, "across the drum");
  if (bins < 3) {
    out.problem = "fewer than 3 bins across the drum";
    return out;
  }
  std::vector<double> highest(bins, -std::numeric_limits<double>::infinity());
  for (std::size_t i = 0; i < frame.size(); ++i) {
    const Vec3& x = frame.position[i];
    if (std::hypot(x.x(), x.z()) > drum.radius) continue;  // not in the drum
    const double from_left = x.x() + drum.radius;
    const auto bin = std::size_t(from_left / bin_width);
    if (from_left < 0.0 || bin >= bins) continue;
    highest[bin] = std::max(highest[bin], x.z() + frame.radius[i]);
  }
  for (std::size_t b = 0; b < bins; ++b) {
    if (!std::isfinite(highest[b])) continue;
    const double x = -drum.radius + (double(b) + 0.5) * bin_width;
    out.surface.push_back({0.0, x, highest[b]});
  }
  if (out.surface.size() < 3) {
    out.problem = "fewer than 3 bins hold spheres: no surface";
    return out;
  }
  // The middle half of the chord the surface spans.
  const double left = out.surface.front().x, right = out.surface.back().x, quarter = 0.25 * (right - left);
  for (ProfilePoint p : out.surface) {
    if (p.x < left + quarter || p.x > right - quarter) continue;
    p.distance_from_edge = p.x;  // fit_points fits height against distance_from_edge
    out.fitted.push_back(p);
  }
  out.fit = fit_points(out.fitted, false);
  if (!out.fit.ok) {
    out.problem = out.fit.problem;
    return out;
  }
  // Spin about +y carries the bottom towards -x: the material rides up the -x side, so the surface
  // rises towards -x and its slope dz/dx is negative.
  const double rising = drum.spin >= 0.0 ? -out.fit.slope : out.fit.slope;
  out.angle_degrees = std::atan(rising) * 180.0 / std::numbers::pi;
  out.ok = true;
  return out;
}

DrumDynamicAngle drum_dynamic_angle(const std::vector<Frame>& frames, const DrumAxis& drum, double bin_width,
                                    double from) {
  DrumDynamicAngle out;
  std::vector<double> angles;
  for (const Frame& f : frames) {
    if (f.time < from) continue;
    out.frames.push_back({f.time, f.step, drum_surface(f, drum, bin_width)});
    if (out.frames.back().surface.ok) angles.push_back(out.frames.back().surface.angle_degrees);
  }
  out.fitted = angles.size();
  if (angles.empty()) return out;
  out.mean_degrees = gsl_stats_mean(angles.data(), 1, angles.size());
  if (angles.size() > 1) {
    out.sd_degrees = gsl_stats_sd_m(angles.data(), 1, angles.size(), out.mean_degrees);
    out.se_degrees = out.sd_degrees / std::sqrt(double(angles.size()));
  }
  return out;
}

}  // namespace sandpile
