// The thickness law theta(w) = theta_0 (1 + alpha exp(-k w)) fitted to noisy synthetic data made
// here from known parameters: the fit recovers them within its own error bars, and those errors
// are the linearised covariance of absolute sigmas (computed here) and the scatter of many refits.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include <Eigen/Dense>

#include "analysis/thickness_fit.hpp"

using namespace sandpile;

TEST(ThicknessFit, RecoversKnownParametersFromNoisyData) {
  const double theta_0 = 25.0, alpha = 0.6, k = 0.25, sigma = 0.2;
  std::mt19937 engine(42);
  std::normal_distribution<double> noise(0.0, sigma);
  std::vector<ThicknessPoint> points;
  for (double w = 2; w <= 24; w += 2) points.push_back({w, theta_0 * (1 + alpha * std::exp(-k * w)) + noise(engine), sigma});
  const ThicknessFit fit = fit_thickness_law(points);
  EXPECT_NEAR(fit.theta_0, theta_0, 3 * fit.theta_0_error);
  EXPECT_NEAR(fit.alpha, alpha, 3 * fit.alpha_error);
  EXPECT_NEAR(fit.k, k, 3 * fit.k_error);
  EXPECT_LT(fit.theta_0_error, 0.5);  // the data do pin it down
  EXPECT_EQ(fit.degrees_of_freedom, 9);
  // chi^2 of a right model with right errors is about its degrees of freedom.
  EXPECT_LT(fit.chi_squared, 3.0 * fit.degrees_of_freedom);
  ASSERT_EQ(fit.relative_excess.size(), points.size());
  EXPECT_NEAR(fit.relative_excess.back(), alpha * std::exp(-k * 24), 0.02);
}

TEST(ThicknessFit, TooFewPointsOrBadErrorsAreRefused) {
  EXPECT_THROW(fit_thickness_law({{4, 30, 1}, {8, 28, 1}, {12, 27, 1}}), std::invalid_argument);
  EXPECT_THROW(fit_thickness_law({{4, 30, 1}, {8, 28, 0}, {12, 27, 1}, {16, 26, 1}}), std::invalid_argument);
}

namespace {

double law(double theta_0, double alpha, double k, double w) { return theta_0 * (1.0 + alpha * std::exp(-k * w)); }

std::vector<ThicknessPoint> noisy_law(double theta_0, double alpha, double k, double sigma, std::mt19937& engine) {
  std::normal_distribution<double> noise(0.0, sigma);
  std::vector<ThicknessPoint> points;
  for (double w = 2; w <= 24; w += 2) points.push_back({w, law(theta_0, alpha, k, w) + noise(engine), sigma});
  return points;
}

// The linearised covariance (J^T J)^-1, J_ij = (d model(w_i) / d p_j) / sigma_i, with the
// derivatives taken here by central differences of the law (not the fit's analytic Jacobian).
Eigen::Matrix3d linearised_covariance(const std::vector<ThicknessPoint>& points, const Eigen::Vector3d& p) {
  Eigen::MatrixXd J(points.size(), 3);
  for (std::size_t i = 0; i < points.size(); ++i) {
    for (int j = 0; j < 3; ++j) {
      const double h = 1e-6 * std::max(std::abs(p[j]), 1e-3);
      Eigen::Vector3d up = p, down = p;
      up[j] += h, down[j] -= h;
      J(i, j) = (law(up[0], up[1], up[2], points[i].thickness) - law(down[0], down[1], down[2], points[i].thickness)) /
                (2 * h) / points[i].error;
    }
  }
  return (J.transpose() * J).inverse();
}

}  // namespace

// The reported errors are sqrt(diag((J^T J)^-1)) at the fitted parameters, with the given
// sigmas taken as absolute: NOT scaled by chi^2 / dof (docs/ANALYSIS.md says so). So doubling
// every sigma leaves the parameters and doubles their errors, and chi^2 drops fourfold.
TEST(ThicknessFit, ErrorsAreTheLinearisedCovarianceOfAbsoluteSigmas) {
  std::mt19937 engine(3);
  const std::vector<ThicknessPoint> points = noisy_law(25.0, 0.6, 0.25, 0.3, engine);
  const ThicknessFit fit = fit_thickness_law(points);
  const Eigen::Matrix3d c = linearised_covariance(points, {fit.theta_0, fit.alpha, fit.k});
  EXPECT_NEAR(fit.theta_0_error, std::sqrt(c(0, 0)), 1e-5 * fit.theta_0_error);
  EXPECT_NEAR(fit.alpha_error, std::sqrt(c(1, 1)), 1e-5 * fit.alpha_error);
  EXPECT_NEAR(fit.k_error, std::sqrt(c(2, 2)), 1e-5 * fit.k_error);
  double chi = 0;
  for (const ThicknessPoint& q : points) {
    const double r = (law(fit.theta_0, fit.alpha, fit.k, q.thickness) - q.angle) / q.error;
    chi += r * r;
  }
  EXPECT_NEAR(fit.chi_squared, chi, 1e-9 * chi);

  std::vector<ThicknessPoint> doubled = points;
  for (ThicknessPoint& q : doubled) q.error *= 2.0;
  const ThicknessFit wide = fit_thickness_law(doubled);
  EXPECT_NEAR(wide.theta_0, fit.theta_0, 1e-6 * fit.theta_0);
  EXPECT_NEAR(wide.k, fit.k, 1e-6 * fit.k);
  EXPECT_NEAR(wide.theta_0_error, 2.0 * fit.theta_0_error, 1e-5 * fit.theta_0_error);
  EXPECT_NEAR(wide.alpha_error, 2.0 * fit.alpha_error, 1e-5 * fit.alpha_error);
  EXPECT_NEAR(wide.k_error, 2.0 * fit.k_error, 1e-5 * fit.k_error);
  EXPECT_NEAR(wide.chi_squared, 0.25 * fit.chi_squared, 1e-6 * fit.chi_squared);
}

// The errors mean what they say: over many data sets drawn with the stated sigma, the fitted
// parameters scatter by the linearised error at the true parameters (within 15%: 400 fits fix a
// standard deviation to about 4%, and the law is only nearly linear at this noise), and one
// reported error covers the true k in about 68% of the fits (4 binomial standard deviations).
TEST(ThicknessFit, ParametersScatterByTheirReportedErrors) {
  const double theta_0 = 25.0, alpha = 0.6, k = 0.25, sigma = 0.3;
  std::mt19937 engine(17);
  const int fits = 400;
  Eigen::Vector3d sum = Eigen::Vector3d::Zero(), sum2 = Eigen::Vector3d::Zero();
  int k_covered = 0;
  for (int t = 0; t < fits; ++t) {
    const ThicknessFit fit = fit_thickness_law(noisy_law(theta_0, alpha, k, sigma, engine));
    const Eigen::Vector3d p(fit.theta_0, fit.alpha, fit.k);
    sum += p;
    sum2 += p.cwiseProduct(p);
    k_covered += std::abs(fit.k - k) <= fit.k_error;
  }
  std::mt19937 unused(0);
  const Eigen::Matrix3d c = linearised_covariance(noisy_law(theta_0, alpha, k, sigma, unused), {theta_0, alpha, k});
  for (int j = 0; j < 3; ++j) {
    const double mean = sum[j] / fits, spread = std::sqrt((sum2[j] - fits * mean * mean) / (fits - 1));
    EXPECT_NEAR(spread, std::sqrt(c(j, j)), 0.15 * std::sqrt(c(j, j))) << "parameter " << j;
  }
  const double p = 0.6827;
  EXPECT_NEAR(double(k_covered) / fits, p, 4.0 * std::sqrt(p * (1 - p) / fits));
}
