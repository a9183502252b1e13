#pragma once
// The container-thickness law of Zhou et al. (2001): theta(w) = theta_0 (1 + alpha exp(-k w)),
// fitted by weighted nonlinear least squares (GSL multifit_nlinear, trust region) to rows of
// (w, theta, standard error of theta).
#include <string>
#include <vector>

namespace sandpile {

struct ThicknessPoint {
  double thickness;  // w, in the user's unit (typically d)
  double angle;      // theta, degrees
  double error;      // standard error of theta, degrees (> 0)
};

struct ThicknessFit {
  double theta_0 = 0, alpha = 0, k = 0;
  double theta_0_error = 0, alpha_error = 0, k_error = 0;  // from the covariance, given errors taken as absolute
  double chi_squared = 0;
  int degrees_of_freedom = 0;
  std::size_t iterations = 0;
  // (theta - theta_0) / theta_0 per point: the linearised form, exponential in w.
  std::vector<double> relative_excess;
};

// Throws std::invalid_argument for fewer than four points or non-positive errors, and
// std::runtime_error when the fit does not converge.
ThicknessFit fit_thickness_law(const std::vector<ThicknessPoint>& points);
// Reads "w,theta,error" rows (a header line is allowed); errors name the file and line.
std::vector<ThicknessPoint> read_thickness_csv(const std::string& path);

}  // namespace sandpile
