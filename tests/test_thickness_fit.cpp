// The thickness law theta(w) = theta_0 (1 + alpha exp(-k w)) fitted to noisy synthetic data made
// here from known parameters: the fit recovers them within its own error bars.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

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
