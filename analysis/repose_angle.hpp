#pragma once
// The angle of repose: a straight line fitted (GSL, with covariance) to each side's surface
// profile over a window that leaves out the foot at the plate edge and the rounded top; the
// angle is the mean of the two sides. The window can be chosen by height fraction (default)
// or by distance from the plate edge, and the angle is also reported over a range of windows
// so a user sees how firm it is.
#include <optional>
#include <string>
#include <vector>

#include "analysis/surface_profile.hpp"

namespace sandpile {

struct FitWindow {
  enum class Kind { height_fraction, distance_from_edge };
  Kind kind = Kind::height_fraction;
  // height_fraction: the part of the slope between lower and upper times the side's height.
  // distance_from_edge: bins whose centre lies between lower and upper metres from the edge.
  double lower = 0.2, upper = 0.8;
  std::string describe() const;
};

struct SideFit {
  bool ok = false;
  std::string problem;        // why not ok
  std::size_t points = 0;
  double slope = 0.0;         // dh/ds, s the distance from the edge
  double slope_error = 0.0;   // standard error from the fit's covariance
  double intercept = 0.0;     // m
  double r_squared = 0.0;
  double from = 0.0, to = 0.0;  // m from the edge: the first and last point fitted
  double angle_degrees = 0.0;
  double angle_error_degrees = 0.0;
};

struct AngleResult {
  SideFit left, right;
  bool ok = false;             // at least one side fitted
  int sides_used = 0;
  double angle_degrees = 0.0;  // mean of the fitted sides
  double angle_error_degrees = 0.0;
  std::string problem;         // what is missing when not both sides fitted
  FitWindow window;
};

// Fits one side; height fractions are of that side's highest profile point.
SideFit fit_side(const std::vector<ProfilePoint>& side, const FitWindow& window);
// Fits the given points of one side (those a window or a tail criterion kept).
SideFit fit_points(const std::vector<ProfilePoint>& points, bool side_empty);
// The mean of the fitted sides, saying what is missing.
AngleResult combine_sides(const SideFit& left, const SideFit& right, std::size_t heap_particles);
AngleResult repose_angle(const SurfaceProfile& profile, const FitWindow& window);

struct SensitivityEntry {
  FitWindow window;
  AngleResult result;
};
// The angle over height-fraction windows lower in {0.1, 0.2, 0.3} x upper in {0.7, 0.8, 0.9}.
std::vector<SensitivityEntry> window_sensitivity(const SurfaceProfile& profile);

}  // namespace sandpile
