#include "analysis/repose_angle.hpp"

#include <gsl/gsl_fit.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

namespace sandpile {
namespace {

constexpr double kDegrees = 180.0 / std::numbers::pi;
constexpr std::size_t kMinimumPoints = 3;  // a slope and its error need one point to spare

}  // namespace

std::string FitWindow::describe() const {
  std::ostringstream s;
  if (kind == Kind::height_fraction) {
    s << "profile points between " << lower * 100 << "% and " << upper * 100 << "% of each side's height";
  } else {
    s << "profile points " << lower << " m to " << upper << " m from the plate edge";
  }
  return s.str();
}

SideFit fit_side(const std::vector<ProfilePoint>& side, const FitWindow& window) {
  double side_height = 0.0;
  for (const ProfilePoint& p : side) side_height = std::max(side_height, p.height);
  std::vector<ProfilePoint> kept;
  for (const ProfilePoint& p : side) {
    const double coordinate = window.kind == FitWindow::Kind::height_fraction ? p.height / side_height : p.distance_from_edge;
    if (coordinate >= window.lower && coordinate <= window.upper) kept.push_back(p);
  }
  return fit_points(kept, side.empty());
}

SideFit fit_points(const std::vector<ProfilePoint>& points, bool side_empty) {
  SideFit fit;
  std::vector<double> s, h;
  for (const ProfilePoint& p : points) {
    s.push_back(p.distance_from_edge);
    h.push_back(p.height);
  }
  fit.points = s.size();
  if (side_empty) {
    fit.problem = "no spheres on this side of the plate";
    return fit;
  }
  if (fit.points < kMinimumPoints) {
    fit.problem = "only " + std::to_string(fit.points) + " profile points in the window (" +
                  std::to_string(kMinimumPoints) + " needed)";
    return fit;
  }
  double c0, c1, cov00, cov01, cov11, residual;
  gsl_fit_linear(s.data(), 1, h.data(), 1, s.size(), &c0, &c1, &cov00, &cov01, &cov11, &residual);
  double mean = 0.0, total = 0.0;
  for (double v : h) mean += v;
  mean /= double(h.size());
  for (double v : h) total += (v - mean) * (v - mean);
  fit.ok = true;
  fit.from = *std::min_element(s.begin(), s.end());
  fit.to = *std::max_element(s.begin(), s.end());
  fit.slope = c1;
  fit.intercept = c0;
  fit.slope_error = std::sqrt(cov11);
  fit.r_squared = total > 0.0 ? 1.0 - residual / total : 0.0;
  fit.angle_degrees = std::atan(c1) * kDegrees;
  fit.angle_error_degrees = fit.slope_error / (1.0 + c1 * c1) * kDegrees;  // d atan / d slope
  return fit;
}

AngleResult combine_sides(const SideFit& left, const SideFit& right, std::size_t heap_particles) {
  AngleResult r;
  r.left = left;
  r.right = right;
  r.sides_used = int(r.left.ok) + int(r.right.ok);
  r.ok = r.sides_used > 0;
  if (r.sides_used == 2) {
    r.angle_degrees = 0.5 * (r.left.angle_degrees + r.right.angle_degrees);
    r.angle_error_degrees = 0.5 * std::hypot(r.left.angle_error_degrees, r.right.angle_error_degrees);
  } else if (r.sides_used == 1) {
    const SideFit& good = r.left.ok ? r.left : r.right;
    r.angle_degrees = good.angle_degrees;
    r.angle_error_degrees = good.angle_error_degrees;
    r.problem = std::string("only the ") + (r.left.ok ? "left" : "right") + " side could be fitted: " +
                (r.left.ok ? r.right.problem : r.left.problem);
  } else {
    r.problem = heap_particles == 0 ? "no spheres on the plate: there is no heap"
                                    : "neither side could be fitted: " + r.left.problem;
  }
  return r;
}

AngleResult repose_angle(const SurfaceProfile& profile, const FitWindow& window) {
  AngleResult r = combine_sides(fit_side(profile.left, window), fit_side(profile.right, window), profile.heap_particles);
  r.window = window;
  return r;
}

std::vector<SensitivityEntry> window_sensitivity(const SurfaceProfile& profile) {
  std::vector<SensitivityEntry> out;
  for (double lower : {0.1, 0.2, 0.3}) {
    for (double upper : {0.7, 0.8, 0.9}) {
      FitWindow w{FitWindow::Kind::height_fraction, lower, upper};
      out.push_back({w, repose_angle(profile, w)});
    }
  }
  return out;
}

}  // namespace sandpile
