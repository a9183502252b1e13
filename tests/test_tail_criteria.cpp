// Tail criteria on synthetic profiles built here: a level foot layer, a straight slope of known
// angle and a rounded top. The criteria that find the foot from the profile recover the slope;
// profiles without a slope give clear answers, never NaN.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "analysis/tail_criteria.hpp"

using namespace sandpile;

namespace {

constexpr double kD = 0.01;
constexpr double kDegrees = 180.0 / std::numbers::pi;

// One side, bins of 1 d: a foot 1.8 d high for `foot_length` d, then the slope from the foot's
// height, then a top that rounds over the last 3 d (a parabola meeting the slope tangentially).
std::vector<ProfilePoint> side(double angle_degrees, double foot_length, unsigned seed, double noise) {
  std::mt19937 engine(seed);
  std::normal_distribution<double> jitter(0.0, noise * kD);
  const double g = std::tan(angle_degrees / kDegrees), foot = 1.8 * kD, length = 15 * kD, round = 3 * kD;
  std::vector<ProfilePoint> out;
  for (int b = 0; b < 15; ++b) {
    const double s = (b + 0.5) * kD;
    double h = s < foot_length * kD ? foot : foot + g * (s - foot_length * kD);
    const double top_start = length - round;
    if (s > top_start) {
      const double u = s - top_start;  // slope g at u = 0, level at u = round
      h = foot + g * (top_start - foot_length * kD) + g * (u - 0.5 * u * u / round);
    }
    out.push_back({s, -s, h + jitter(engine)});
  }
  return out;
}

SurfaceProfile heap(double angle, double foot_length, unsigned seed, double noise) {
  SurfaceProfile p;
  p.left = side(angle, foot_length, seed, noise);
  p.right = side(angle, foot_length, seed + 1, noise);
  p.bin_width = kD;
  p.heap_particles = 400;
  for (const ProfilePoint& q : p.left) p.heap_height = std::max(p.heap_height, q.height);
  return p;
}

}  // namespace

TEST(TailCriteria, FootLayerBreakRecoversTheSlopeWhateverTheFootLength) {
  for (double foot : {0.0, 3.0, 5.0}) {
    const AngleResult r = measure_angle(heap(30.0, foot, 3, 0.0), AngleMethod::foot_layer,
                                        default_parameters(AngleMethod::foot_layer), kD);
    ASSERT_TRUE(r.ok) << r.problem;
    EXPECT_NEAR(r.angle_degrees, 30.0, 0.5) << "foot " << foot << " d";
  }
}

// The local slope over 4 d is still above half the slope one bin into the foot's corner and the
// rounded top, so the run keeps a transition point at each end: a bias of a degree or two,
// smaller than the fixed fraction's on the same heap.
TEST(TailCriteria, SlopeRunRecoversTheSlopeUpToItsTransitionPoints) {
  const AngleResult r = measure_angle(heap(28.0, 4.0, 3, 0.0), AngleMethod::slope_run,
                                      default_parameters(AngleMethod::slope_run), kD);
  ASSERT_TRUE(r.ok) << r.problem;
  EXPECT_NEAR(r.angle_degrees, 28.0, 2.5);
  const AngleResult fixed = measure_angle(heap(28.0, 4.0, 3, 0.0), AngleMethod::height_fraction,
                                          default_parameters(AngleMethod::height_fraction), kD);
  EXPECT_LT(std::abs(r.angle_degrees - 28.0), std::abs(fixed.angle_degrees - 28.0));
}

TEST(TailCriteria, AFixedHeightFractionIsBiasedByALongFoot) {
  // The reason for the criteria: 20% of the height lies inside a 1.8 d foot on a 7 d heap, so
  // the fixed window takes in the foot's corner and flattens the line.
  const AngleResult r = measure_angle(heap(30.0, 5.0, 3, 0.0), AngleMethod::height_fraction,
                                      default_parameters(AngleMethod::height_fraction), kD);
  ASSERT_TRUE(r.ok);
  EXPECT_LT(r.angle_degrees, 29.0);
}

TEST(TailCriteria, EveryMethodCarriesItsSensitivityAndStaysFiniteOnNoise) {
  for (AngleMethod m : all_angle_methods()) {
    const MeasuredAngle a = measure_with_sensitivity(heap(25.0, 3.0, 5, 0.2), m, kD);
    EXPECT_EQ(a.variants.size(), 9u) << method_name(m);
    ASSERT_TRUE(a.result.ok) << method_name(m) << ": " << a.result.problem;
    EXPECT_TRUE(std::isfinite(a.result.angle_degrees));
    EXPECT_GE(a.sensitivity_range_degrees, 0.0);
    EXPECT_EQ(method_from_name(method_name(m)), m);
  }
  EXPECT_THROW(method_from_name("nearest_to_paper"), std::invalid_argument);
}

TEST(TailCriteria, NoSlopeIsSaidNotGuessed) {
  SurfaceProfile flat;
  for (int b = 0; b < 10; ++b) flat.left.push_back({(b + 0.5) * kD, 0.0, 1.0 * kD});
  flat.heap_particles = 10;
  for (AngleMethod m : all_angle_methods()) {
    const AngleResult r = measure_angle(flat, m, default_parameters(m), kD);
    EXPECT_FALSE(r.left.ok && std::abs(r.left.angle_degrees) > 1e-9) << method_name(m);
    EXPECT_FALSE(r.right.ok) << method_name(m);
    EXPECT_FALSE(r.problem.empty());
  }
  const AngleResult none = measure_angle(SurfaceProfile{}, AngleMethod::foot_layer, {}, kD);
  EXPECT_FALSE(none.ok);
}
