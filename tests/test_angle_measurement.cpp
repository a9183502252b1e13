// The angle measurement pinned against calculations written here, independently of the code:
// profiles built by hand (a level foot and a straight slope, with and without noise), the window
// each tail criterion must keep worked out from its definition in docs/ANALYSIS.md, the line and
// its standard error from the closed-form least-squares formulas, the angle's error through
// d atan(g)/dg, the two sides combined, the window sensitivity's neighbours, and the coverage
// of the reported error over many noisy profiles against Student's t.
#include <gsl/gsl_cdf.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>

#include "analysis/heap_verdict.hpp"
#include "analysis/repose_angle.hpp"
#include "analysis/tail_criteria.hpp"

using namespace sandpile;

namespace {

constexpr double kD = 0.01;  // sphere diameter, m; profile bins of one d
constexpr double kDegrees = 180.0 / std::numbers::pi;

// Ordinary least squares h = intercept + slope s, in closed form:
// slope = S_sh / S_ss, intercept = mean(h) - slope mean(s), and the slope's standard error
// sqrt(RSS / (n - 2) / S_ss) (the residual variance estimated from the fit itself).
struct LineFit {
  double slope = 0, intercept = 0, slope_error = 0, residual = 0, r_squared = 0;
  double angle = 0, angle_error = 0;  // degrees; the error through d atan(g) / dg = 1 / (1 + g^2)
};

LineFit least_squares(const std::vector<ProfilePoint>& points, std::size_t first, std::size_t last) {
  const double n = double(last - first);
  double ms = 0, mh = 0;
  for (std::size_t k = first; k < last; ++k) ms += points[k].distance_from_edge, mh += points[k].height;
  ms /= n, mh /= n;
  double sss = 0, ssh = 0, shh = 0;
  for (std::size_t k = first; k < last; ++k) {
    const double ds = points[k].distance_from_edge - ms, dh = points[k].height - mh;
    sss += ds * ds, ssh += ds * dh, shh += dh * dh;
  }
  LineFit f;
  f.slope = ssh / sss;
  f.intercept = mh - f.slope * ms;
  for (std::size_t k = first; k < last; ++k) {
    const double e = points[k].height - f.intercept - f.slope * points[k].distance_from_edge;
    f.residual += e * e;
  }
  f.slope_error = std::sqrt(f.residual / (n - 2.0) / sss);
  f.r_squared = 1.0 - f.residual / shh;
  f.angle = std::atan(f.slope) * kDegrees;
  f.angle_error = f.slope_error / (1.0 + f.slope * f.slope) * kDegrees;
  return f;
}

LineFit least_squares(const std::vector<ProfilePoint>& points) { return least_squares(points, 0, points.size()); }

// One side in bins of 1 d (centres at (k + 1/2) d): a level foot `foot_bins` wide and 1.8 d high,
// then a straight slope whose corner lies half a bin past the foot's last centre, so the first
// slope point stands 0.5 g d above the foot and the least-squares break is unique at foot_bins.
// Gaussian noise of standard deviation noise_d d on every height.
std::vector<ProfilePoint> foot_and_slope(int foot_bins, double angle_degrees, int bins, double noise_d,
                                         std::mt19937& engine) {
  std::normal_distribution<double> noise(0.0, noise_d * kD);
  const double g = std::tan(angle_degrees / kDegrees), foot = 1.8 * kD;
  std::vector<ProfilePoint> side;
  for (int k = 0; k < bins; ++k) {
    const double s = (k + 0.5) * kD;
    const double h = k < foot_bins ? foot : foot + g * (s - foot_bins * kD);
    side.push_back({s, -s, h + (noise_d > 0 ? noise(engine) : 0.0)});
  }
  return side;
}

std::vector<ProfilePoint> foot_and_slope(int foot_bins, double angle_degrees, int bins) {
  std::mt19937 unused(0);
  return foot_and_slope(foot_bins, angle_degrees, bins, 0.0, unused);
}

// The foot layer's window from its definition, computed here: `last` ends the points up to the
// side's (first) highest point that lie at most b d below it; the break k in [0, last - 3]
// minimises the squared residual of a level fit over [0, k) plus a line fit over [k, last);
// the window starts at the first point at least a d beyond the break's point.
PointRange foot_layer_window(const std::vector<ProfilePoint>& side, double a, double b) {
  std::size_t apex = 0;
  for (std::size_t k = 1; k < side.size(); ++k) {
    if (side[k].height > side[apex].height) apex = k;
  }
  const double top = side[apex].height - b * kD;
  std::size_t last = 0;
  for (std::size_t k = 0; k <= apex; ++k) {
    if (side[k].height <= top) last = k + 1;
  }
  std::size_t best_break = 0;
  double best = INFINITY;
  for (std::size_t k = 0; k + 3 <= last; ++k) {
    double level = 0, mean = 0;
    for (std::size_t j = 0; j < k; ++j) mean += side[j].height / double(k);
    for (std::size_t j = 0; j < k; ++j) level += (side[j].height - mean) * (side[j].height - mean);
    const double total = level + least_squares(side, k, last).residual;
    if (total < best) best = total, best_break = k;
  }
  std::size_t first = 0;
  while (first < last && side[first].distance_from_edge < side[best_break].distance_from_edge + a * kD - 1e-12) {
    ++first;
  }
  return {first, last};
}

SurfaceProfile two_sides(std::vector<ProfilePoint> left, std::vector<ProfilePoint> right) {
  SurfaceProfile p;
  p.left = std::move(left);
  p.right = std::move(right);
  p.bin_width = kD;
  p.heap_particles = 500;
  return p;
}

void expect_side_matches(const SideFit& fit, const std::vector<ProfilePoint>& side, PointRange window,
                         const std::string& what) {
  const LineFit reference = least_squares(side, window.first, window.last);
  ASSERT_TRUE(fit.ok) << what << ": " << fit.problem;
  EXPECT_EQ(fit.points, window.size()) << what;
  EXPECT_DOUBLE_EQ(fit.from, side[window.first].distance_from_edge) << what;
  EXPECT_DOUBLE_EQ(fit.to, side[window.last - 1].distance_from_edge) << what;
  EXPECT_NEAR(fit.slope, reference.slope, 1e-9 * std::abs(reference.slope)) << what;
  EXPECT_NEAR(fit.intercept, reference.intercept, 1e-12) << what;
  EXPECT_NEAR(fit.slope_error, reference.slope_error, 1e-7 * reference.slope_error + 1e-15) << what;
  EXPECT_NEAR(fit.r_squared, reference.r_squared, 1e-9) << what;
  EXPECT_NEAR(fit.angle_degrees, reference.angle, 1e-9) << what;
  EXPECT_NEAR(fit.angle_error_degrees, reference.angle_error, 1e-7 * reference.angle_error + 1e-12) << what;
}

}  // namespace

// Noise-free: the break is the foot's end by construction, and the top margin keeps the points
// with (n - 1 - k) g d >= b d, that is k <= n - 1 - b / g, so the window is known in closed form.
TEST(FootLayerWindow, StartsAtTheBreakAndStopsTheMarginBelowTheTop) {
  for (const int foot : {3, 6}) {
    for (const double angle : {25.0, 35.0}) {
      const int n = 24;
      const std::vector<ProfilePoint> side = foot_and_slope(foot, angle, n);
      const double g = std::tan(angle / kDegrees);
      for (const double b : {0.5, 1.5, 2.5}) {
        const std::size_t last = std::size_t(std::floor(n - 1 - b / g)) + 1;
        for (const int shift : {-1, 0, 1}) {
          const PointRange r = fit_range(side, AngleMethod::foot_layer, {double(shift), b}, kD);
          EXPECT_EQ(r.first, std::size_t(foot + shift)) << "foot " << foot << ", angle " << angle << ", a " << shift;
          EXPECT_EQ(r.last, last) << "foot " << foot << ", angle " << angle << ", b " << b;
        }
      }
      // The default window fits the slope points alone: the exact slope.
      const AngleResult result = measure_angle(two_sides(side, side), AngleMethod::foot_layer,
                                               default_parameters(AngleMethod::foot_layer), kD);
      ASSERT_TRUE(result.ok) << result.problem;
      EXPECT_NEAR(result.left.slope, g, 1e-9);
      EXPECT_NEAR(result.angle_degrees, angle, 1e-7);
      EXPECT_EQ(result.left.points, std::size_t(std::floor(n - 1 - 1.5 / g)) + 1 - std::size_t(foot));
    }
  }
}

TEST(FootLayerWindow, NoisyProfileGivesTheClosedFormFitOverTheDefinedWindow) {
  std::mt19937 engine(2024);
  for (int trial = 0; trial < 20; ++trial) {
    const std::vector<ProfilePoint> left = foot_and_slope(4, 30.0, 22, 0.02, engine);
    const std::vector<ProfilePoint> right = foot_and_slope(5, 33.0, 22, 0.02, engine);
    for (const auto& [side, foot] : {std::pair{&left, 4u}, std::pair{&right, 5u}}) {
      const PointRange expected = foot_layer_window(*side, 0.0, 1.5);
      // The noise (0.02 d) is far below the corner's step (0.29 d): the break is still the foot's end.
      ASSERT_EQ(foot_layer_window(*side, 0.0, 0.0).first, foot) << "trial " << trial;
      const PointRange r = fit_range(*side, AngleMethod::foot_layer, {0.0, 1.5}, kD);
      EXPECT_EQ(r.first, expected.first) << "trial " << trial;
      EXPECT_EQ(r.last, expected.last) << "trial " << trial;
    }
    const AngleResult result =
        measure_angle(two_sides(left, right), AngleMethod::foot_layer, default_parameters(AngleMethod::foot_layer), kD);
    expect_side_matches(result.left, left, foot_layer_window(left, 0.0, 1.5), "left, trial " + std::to_string(trial));
    expect_side_matches(result.right, right, foot_layer_window(right, 0.0, 1.5), "right, trial " + std::to_string(trial));
  }
}

// height_fraction keeps the points with 0.2 H <= h <= 0.8 H, H the side's highest point: on a
// 1.8 d foot under a 10 d heap that takes in the foot (the criterion's known bias).
TEST(HeightFractionWindow, KeepsThePointsBetweenTheFractionsOfTheHeight) {
  std::mt19937 engine(7);
  std::vector<ProfilePoint> side = foot_and_slope(3, 30.0, 20, 0.03, engine);
  double top = 0;
  for (const ProfilePoint& p : side) top = std::max(top, p.height);
  // A sphere sticking out mid-slope, to 0.83 H: inside the run of qualifying points, but above
  // 0.8 H itself, so the criterion must leave it out (it keeps points by height, not by run).
  side[10].height = 0.83 * top;
  std::vector<ProfilePoint> kept;
  PointRange span{side.size(), 0};  // from the first qualifying point to the last
  for (std::size_t k = 0; k < side.size(); ++k) {
    if (side[k].height >= 0.2 * top && side[k].height <= 0.8 * top) {
      kept.push_back(side[k]);
      span.first = std::min(span.first, k), span.last = k + 1;
    }
  }
  ASSERT_GE(kept.size(), 5u);
  const PointRange r_range = fit_range(side, AngleMethod::height_fraction, {0.2, 0.8}, kD);
  EXPECT_EQ(r_range.first, span.first);
  EXPECT_EQ(r_range.last, span.last);
  const AngleResult r = measure_angle(two_sides(side, side), AngleMethod::height_fraction, {0.2, 0.8}, kD);
  expect_side_matches(r.left, kept, {0, kept.size()}, "height fraction");
  // The fixed window over the same points (repose_angle's FitWindow) is the same fit.
  const AngleResult fixed = repose_angle(two_sides(side, side), FitWindow{FitWindow::Kind::height_fraction, 0.2, 0.8});
  expect_side_matches(fixed.left, kept, {0, kept.size()}, "FitWindow height fraction");
}

// apex_distance keeps a d <= s <= s_apex - b d: with centres at (k + 1/2) d and the apex the last
// point, k >= a - 1/2 and k <= n - 1 - b, so [2, n - 3) for the default a = 2, b = 3.
TEST(ApexDistanceWindow, KeepsThePointsBetweenTheEdgeMarginAndTheApexMargin) {
  const int n = 20;
  const std::vector<ProfilePoint> side = foot_and_slope(2, 28.0, n);
  const PointRange r = fit_range(side, AngleMethod::apex_distance, {2.0, 3.0}, kD);
  EXPECT_EQ(r.first, 2u);
  EXPECT_EQ(r.last, std::size_t(n - 3));
  const PointRange wider = fit_range(side, AngleMethod::apex_distance, {1.0, 2.0}, kD);
  EXPECT_EQ(wider.first, 1u);
  EXPECT_EQ(wider.last, std::size_t(n - 2));
  const AngleResult result = measure_angle(two_sides(side, side), AngleMethod::apex_distance, {2.0, 3.0}, kD);
  expect_side_matches(result.left, side, {2, std::size_t(n - 3)}, "apex distance");
}

// slope_run on a foot, a slope and a level plateau: a point whose local window (centres within
// b/2 of it) lies wholly on the slope has local slope g and must be in the run; one whose window
// lies wholly on the foot or the plateau has 0 and must not. The run is the longest contiguous
// stretch of points whose local slope is at least a times the slope fitted over the run itself,
// its neighbours outside fail that test: checked here with local slopes computed in the test.
TEST(SlopeRunWindow, IsTheLongestRunSteeperThanTheFractionOfItsOwnSlope) {
  const double g = std::tan(30.0 / kDegrees), a = 0.5, span = 4.0;
  std::vector<ProfilePoint> side;
  const int foot = 6, slope_bins = 12, plateau = 6;
  for (int k = 0; k < foot + slope_bins + plateau; ++k) {
    const double s = (k + 0.5) * kD;
    const double rise = std::clamp(s - foot * kD, 0.0, slope_bins * kD);
    side.push_back({s, -s, 1.8 * kD + g * rise});
  }
  const std::size_t n = side.size();
  std::vector<double> local(n);
  for (std::size_t k = 0; k < n; ++k) {
    std::size_t lo = k, hi = k + 1;
    while (lo > 0 && side[k].distance_from_edge - side[lo - 1].distance_from_edge <= 0.5 * span * kD + 1e-12) --lo;
    while (hi < n && side[hi].distance_from_edge - side[k].distance_from_edge <= 0.5 * span * kD + 1e-12) ++hi;
    local[k] = least_squares(side, lo, hi).slope;
  }
  const PointRange run = fit_range(side, AngleMethod::slope_run, {a, span}, kD);
  ASSERT_GT(run.size(), 0u);
  // Points 8 .. 15 see only the slope (corner at s = 6 d and 18 d, windows of +-2 d); 0 .. 3 and 20 ..
  // 23 only the level parts.
  for (std::size_t k = 8; k <= 15; ++k) {
    EXPECT_NEAR(local[k], g, 1e-9);
    EXPECT_TRUE(k >= run.first && k < run.last) << "pure slope point " << k << " left out";
  }
  EXPECT_GE(run.first, 4u);
  EXPECT_LE(run.last, 20u);
  const double reference = least_squares(side, run.first, run.last).slope;
  for (std::size_t k = run.first; k < run.last; ++k) EXPECT_GE(local[k], a * reference - 1e-12) << "point " << k;
  if (run.first > 0) EXPECT_LT(local[run.first - 1], a * reference) << "the run could start earlier";
  if (run.last < n) EXPECT_LT(local[run.last], a * reference) << "the run could end later";
  const AngleResult result = measure_angle(two_sides(side, side), AngleMethod::slope_run, {a, span}, kD);
  expect_side_matches(result.left, side, run, "slope run");
}

// Both sides: the mean of the two angles, and its standard error 0.5 sqrt(e_l^2 + e_r^2) (the
// sides' fits are independent); one side alone is that side's angle and error.
TEST(SidesCombined, MeanAndItsErrorFromTheTwoIndependentFits) {
  std::mt19937 engine(99);
  const std::vector<ProfilePoint> left = foot_and_slope(4, 27.0, 22, 0.05, engine);
  const std::vector<ProfilePoint> right = foot_and_slope(4, 34.0, 22, 0.08, engine);
  const LineFit l = least_squares(left, foot_layer_window(left, 0, 1.5).first, foot_layer_window(left, 0, 1.5).last);
  const LineFit r = least_squares(right, foot_layer_window(right, 0, 1.5).first, foot_layer_window(right, 0, 1.5).last);
  const AngleResult both =
      measure_angle(two_sides(left, right), AngleMethod::foot_layer, default_parameters(AngleMethod::foot_layer), kD);
  ASSERT_EQ(both.sides_used, 2);
  EXPECT_NEAR(both.angle_degrees, 0.5 * (l.angle + r.angle), 1e-9);
  EXPECT_NEAR(both.angle_error_degrees, 0.5 * std::sqrt(l.angle_error * l.angle_error + r.angle_error * r.angle_error),
              1e-7 * both.angle_error_degrees);
  const AngleResult one = measure_angle(two_sides({}, right), AngleMethod::foot_layer,
                                        default_parameters(AngleMethod::foot_layer), kD);
  ASSERT_EQ(one.sides_used, 1);
  EXPECT_NEAR(one.angle_degrees, r.angle, 1e-9);
  EXPECT_NEAR(one.angle_error_degrees, r.angle_error, 1e-7 * r.angle_error);
  // combine_sides is what every criterion and the fixed windows use.
  const AngleResult combined = combine_sides(both.left, both.right, 500);
  EXPECT_DOUBLE_EQ(combined.angle_degrees, both.angle_degrees);
  EXPECT_DOUBLE_EQ(combined.angle_error_degrees, both.angle_error_degrees);
}

// The neighbours are the documented steps around each default: 0.1 of the height for the
// fraction, 1 d for both margins of apex_distance and of foot_layer, 0.15 and 2 d for slope_run.
TEST(WindowSensitivity, NeighboursAreTheDocumentedStepsAroundTheDefault) {
  struct Expected {
    AngleMethod method;
    double a, b, step_a, step_b;
  };
  for (const Expected& e : {Expected{AngleMethod::height_fraction, 0.2, 0.8, 0.1, 0.1},
                            Expected{AngleMethod::apex_distance, 2.0, 3.0, 1.0, 1.0},
                            Expected{AngleMethod::foot_layer, 0.0, 1.5, 1.0, 1.0},
                            Expected{AngleMethod::slope_run, 0.5, 4.0, 0.15, 2.0}}) {
    EXPECT_DOUBLE_EQ(default_parameters(e.method).a, e.a) << method_name(e.method);
    EXPECT_DOUBLE_EQ(default_parameters(e.method).b, e.b) << method_name(e.method);
    const std::vector<MethodParameters> around = sensitivity_parameters(e.method);
    ASSERT_EQ(around.size(), 9u);
    std::size_t k = 0;
    for (int i = -1; i <= 1; ++i) {
      for (int j = -1; j <= 1; ++j, ++k) {
        EXPECT_NEAR(around[k].a, e.a + i * e.step_a, 1e-12) << method_name(e.method) << " " << k;
        EXPECT_NEAR(around[k].b, e.b + j * e.step_b, 1e-12) << method_name(e.method) << " " << k;
      }
    }
  }
}

// A slope that steepens by a known amount: the top margin b (0.5, 1.5, 2.5 d) takes in more or
// fewer of the steep points and the start shift a (-1, 0, 1 d) one foot point more or one slope
// point fewer. Each neighbour's angle comes from the closed-form fit over its window, worked
// out here, and the reported range is their largest minus their smallest mean.
TEST(WindowSensitivity, RangeIsTheSpreadOfTheNeighboursClosedFormAngles) {
  const double g1 = std::tan(26.0 / kDegrees), g2 = std::tan(38.0 / kDegrees);
  std::vector<ProfilePoint> side;
  const int foot = 4, bins = 22, steepens = 14;
  for (int k = 0; k < bins; ++k) {
    const double s = (k + 0.5) * kD;
    double h = 1.8 * kD;
    if (k >= foot) h += g1 * (std::min(s, steepens * kD) - foot * kD) + g2 * std::max(0.0, s - steepens * kD);
    side.push_back({s, -s, h});
  }
  const MeasuredAngle m = measure_with_sensitivity(two_sides(side, side), AngleMethod::foot_layer, kD);
  ASSERT_EQ(m.variants.size(), 9u);
  double lo = INFINITY, hi = -INFINITY;
  for (const auto& [p, result] : m.variants) {
    const PointRange window = foot_layer_window(side, p.a, p.b);
    const LineFit f = least_squares(side, window.first, window.last);
    ASSERT_TRUE(result.ok);
    EXPECT_NEAR(result.angle_degrees, f.angle, 1e-9) << "a " << p.a << ", b " << p.b;
    lo = std::min(lo, f.angle), hi = std::max(hi, f.angle);
  }
  EXPECT_GT(hi - lo, 1.0);  // the profile was built to make the window matter
  EXPECT_NEAR(m.sensitivity_range_degrees, hi - lo, 1e-9);
  EXPECT_NEAR(m.sensitivity_range_left, hi - lo, 1e-9);
  EXPECT_NEAR(m.sensitivity_range_right, hi - lo, 1e-9);
  const PointRange central = foot_layer_window(side, 0.0, 1.5);
  EXPECT_NEAR(m.result.angle_degrees, least_squares(side, central.first, central.last).angle, 1e-9);
}

// The fixed height-fraction windows of `sandpile angle --window-fraction`: lower in {0.1, 0.2,
// 0.3} x upper in {0.7, 0.8, 0.9}, each the closed-form fit over the points it keeps.
TEST(WindowSensitivity, FixedFractionWindowsAreTheNineDocumentedOnes) {
  std::mt19937 engine(5);
  const std::vector<ProfilePoint> side = foot_and_slope(3, 31.0, 22, 0.04, engine);
  double top = 0;
  for (const ProfilePoint& p : side) top = std::max(top, p.height);
  const std::vector<SensitivityEntry> entries = window_sensitivity(two_sides(side, side));
  ASSERT_EQ(entries.size(), 9u);
  std::size_t k = 0;
  for (double lower : {0.1, 0.2, 0.3}) {
    for (double upper : {0.7, 0.8, 0.9}) {
      const SensitivityEntry& e = entries[k++];
      EXPECT_DOUBLE_EQ(e.window.lower, lower);
      EXPECT_DOUBLE_EQ(e.window.upper, upper);
      std::vector<ProfilePoint> kept;
      for (const ProfilePoint& p : side) {
        if (p.height >= lower * top && p.height <= upper * top) kept.push_back(p);
      }
      EXPECT_NEAR(e.result.angle_degrees, least_squares(kept).angle, 1e-9) << lower << " " << upper;
    }
  }
}

// The coverage of the reported error. With independent Gaussian noise on n points the fitted
// slope's deviation over its standard error is Student's t with n - 2 degrees of freedom, so it
// lies within one standard error with probability P(|t| <= 1) (GSL's t distribution, not the
// code under test). Over many profiles the rate must lie within 4 binomial standard deviations
// of that probability, for the slope and for the angle (whose error is propagated linearly).
TEST(ErrorCoverage, OneReportedErrorCoversTheTrueSlopeAtStudentsRate) {
  std::mt19937 engine(31);
  const double truth = 30.0, g = std::tan(truth / kDegrees);
  const int profiles = 3000;
  int slope_covered = 0, angle_covered = 0;
  double expected = 0;
  for (int t = 0; t < profiles; ++t) {
    const std::vector<ProfilePoint> side = foot_and_slope(0, truth, 12, 0.1, engine);
    const SideFit fit = fit_points(side, false);
    ASSERT_TRUE(fit.ok);
    slope_covered += std::abs(fit.slope - g) <= fit.slope_error;
    angle_covered += std::abs(fit.angle_degrees - truth) <= fit.angle_error_degrees;
    expected += (1.0 - 2.0 * gsl_cdf_tdist_Q(1.0, double(side.size()) - 2.0)) / profiles;
  }
  const double bound = 4.0 * std::sqrt(expected * (1.0 - expected) / profiles);
  std::printf("plain fit, %d profiles of 12 points: one error covers the slope in %.4f, the angle in %.4f "
              "(Student's t: %.4f +- %.4f)\n", profiles, double(slope_covered) / profiles,
              double(angle_covered) / profiles, expected, bound);
  EXPECT_NEAR(double(slope_covered) / profiles, expected, bound);
  EXPECT_NEAR(double(angle_covered) / profiles, expected, bound);
}

// The same through the whole default criterion: the foot is found from the noisy profile and the
// top margin from its noisy highest point, so the window depends on the data; the rate is still
// Student's within the binomial bounds (each profile with the degrees of freedom of its window).
TEST(ErrorCoverage, TheDefaultCriterionsErrorCoversTheTrueAngleAtStudentsRate) {
  std::mt19937 engine(77);
  const double truth = 30.0;
  const int profiles = 1500;
  int covered = 0, sides = 0;
  double expected = 0;
  for (int t = 0; t < profiles; ++t) {
    const std::vector<ProfilePoint> left = foot_and_slope(4, truth, 22, 0.05, engine);
    const std::vector<ProfilePoint> right = foot_and_slope(4, truth, 22, 0.05, engine);
    const AngleResult r =
        measure_angle(two_sides(left, right), AngleMethod::foot_layer, default_parameters(AngleMethod::foot_layer), kD);
    for (const SideFit* side : {&r.left, &r.right}) {
      ASSERT_TRUE(side->ok);
      covered += std::abs(side->angle_degrees - truth) <= side->angle_error_degrees;
      expected += 1.0 - 2.0 * gsl_cdf_tdist_Q(1.0, double(side->points) - 2.0);
      ++sides;
    }
  }
  expected /= sides;
  const double bound = 4.0 * std::sqrt(expected * (1.0 - expected) / sides);
  std::printf("foot_layer, %d sides: one error covers the angle in %.4f (Student's t: %.4f +- %.4f)\n", sides,
              double(covered) / sides, expected, bound);
  EXPECT_NEAR(double(covered) / sides, expected, bound);
}

// No heap: a layer under 2 d, or a surface whose fitted angle is within two standard errors of
// level, is reported as no heap with its reason; a slope that rises is a heap.
TEST(HeapVerdict, ALayerOrALevelSurfaceIsNoHeap) {
  std::mt19937 engine(3);
  SurfaceProfile heap = two_sides(foot_and_slope(4, 30.0, 22, 0.02, engine), foot_and_slope(4, 30.0, 22, 0.02, engine));
  heap.heap_height = 12 * kD;
  const AngleResult fit = measure_angle(heap, AngleMethod::foot_layer, default_parameters(AngleMethod::foot_layer), kD);
  EXPECT_TRUE(heap_verdict(heap, fit, kD).formed);

  SurfaceProfile layer = heap;
  layer.heap_height = 1.9 * kD;  // the same fit, but the spheres stand under 2 d
  const HeapVerdict flat = heap_verdict(layer, fit, kD);
  EXPECT_FALSE(flat.formed);
  EXPECT_NE(flat.reason.find("a layer, not a heap"), std::string::npos) << flat.reason;
  EXPECT_FALSE(heap_verdict(SurfaceProfile{}, AngleResult{}, kD).formed);

  // 3 d high but level, with bumps: its fit is a few degrees either way, within its error.
  SurfaceProfile level;
  std::normal_distribution<double> bumps(0.0, 0.3 * kD);
  for (int k = 0; k < 14; ++k) {
    level.left.push_back({(k + 0.5) * kD, 0.0, 2.5 * kD + bumps(engine)});
    level.right.push_back({(k + 0.5) * kD, 0.0, 2.5 * kD + bumps(engine)});
  }
  level.heap_particles = 300;
  level.heap_height = 3.0 * kD;
  const AngleResult level_fit = measure_angle(level, AngleMethod::height_fraction, {0.0, 1.0}, kD);
  ASSERT_TRUE(level_fit.ok);
  ASSERT_LT(std::abs(level_fit.angle_degrees), 2.0 * level_fit.angle_error_degrees);
  const HeapVerdict none = heap_verdict(level, level_fit, kD);
  EXPECT_FALSE(none.formed);
  EXPECT_NE(none.reason.find("does not rise"), std::string::npos) << none.reason;
}

TEST(HeapVerdict, TheSlopeMustRiseTwoStandardErrorsAboveLevel) {
  SurfaceProfile p;
  p.heap_particles = 300;
  p.heap_height = 5.0 * kD;
  AngleResult r;
  r.ok = true;
  r.angle_error_degrees = 4.0;
  r.angle_degrees = 8.0;  // exactly two errors: not significant
  EXPECT_FALSE(heap_verdict(p, r, kD).formed);
  r.angle_degrees = 8.01;
  EXPECT_TRUE(heap_verdict(p, r, kD).formed);
  r.angle_degrees = -20.0;  // a steep fall is no heap either
  EXPECT_FALSE(heap_verdict(p, r, kD).formed);
}

// On 15 bins the apex margin's tie, 11.5 d <= 14.5 d - 3 d, falls the wrong way by rounding: the
// point on the boundary must still be kept (the criterion's 1e-9 d of slack).
TEST(ApexDistanceWindow, APointOnTheApexMarginIsKeptWhateverTheRounding) {
  const std::vector<ProfilePoint> side = foot_and_slope(2, 28.0, 15);
  ASSERT_FALSE(side[11].distance_from_edge <= side[14].distance_from_edge - 3.0 * kD);  // the rounding, as it falls
  const PointRange r = fit_range(side, AngleMethod::apex_distance, {2.0, 3.0}, kD);
  EXPECT_EQ(r.first, 2u);
  EXPECT_EQ(r.last, 12u);
}

// A slope and its standard error need a point to spare: two points are refused, three fitted.
TEST(FitPoints, TwoPointsAreTooFewForASlopeWithAnError) {
  const std::vector<ProfilePoint> side = foot_and_slope(0, 30.0, 3);
  const SideFit two = fit_points({side[0], side[1]}, false);
  EXPECT_FALSE(two.ok);
  EXPECT_NE(two.problem.find("3 needed"), std::string::npos) << two.problem;
  EXPECT_TRUE(fit_points(side, false).ok);
}

// The fixed windows keep the points on their bounds: a distance window [2.5 d, 6.5 d] over bin
// centres (k + 1/2) d holds k = 2 .. 6, and from/to are the first and last of them.
TEST(FixedWindow, KeepsThePointsOnItsBounds) {
  const std::vector<ProfilePoint> side = foot_and_slope(0, 30.0, 12);
  const SideFit fit = fit_side(side, FitWindow{FitWindow::Kind::distance_from_edge, 2.5 * kD, 6.5 * kD});
  ASSERT_TRUE(fit.ok);
  EXPECT_EQ(fit.points, 5u);
  EXPECT_DOUBLE_EQ(fit.from, side[2].distance_from_edge);
  EXPECT_DOUBLE_EQ(fit.to, side[6].distance_from_edge);
}

// The verdict's edges: exactly 2 d high is a heap's height; no spheres, and a tall heap whose
// fit failed, are no heap with their own reasons.
TEST(HeapVerdict, ItsEdgesAndItsOtherReasons) {
  SurfaceProfile p;
  p.heap_particles = 300;
  p.heap_height = 2.0 * kD;
  AngleResult rising;
  rising.ok = true;
  rising.angle_degrees = 25.0;
  rising.angle_error_degrees = 1.0;
  EXPECT_TRUE(heap_verdict(p, rising, kD).formed);
  SurfaceProfile none = p;
  none.heap_particles = 0;
  const HeapVerdict empty = heap_verdict(none, rising, kD);
  EXPECT_FALSE(empty.formed);
  EXPECT_EQ(empty.reason, "no spheres on the plate");
  AngleResult failed;
  failed.problem = "only 2 profile points in the window (3 needed)";
  p.heap_height = 6.0 * kD;
  const HeapVerdict unfitted = heap_verdict(p, failed, kD);
  EXPECT_FALSE(unfitted.formed);
  EXPECT_NE(unfitted.reason.find("no slope could be fitted: only 2 profile points"), std::string::npos) << unfitted.reason;
}
