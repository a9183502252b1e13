// Repose angle on synthetic heaps built here: spheres stacked under two straight slopes of known
// angle with random jitter. Both sides' fits recover the angle, their standard errors cover it,
// and heaps the fit cannot use give clear answers, not NaN.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

#include "analysis/alpha_surface.hpp"
#include "analysis/repose_angle.hpp"

using namespace sandpile;

namespace {

constexpr double kDiameter = 0.01;

PlateGeometry plate() {
  PlateGeometry p;
  p.x_min = -0.30;  // 60 d: each side's slope spans 30 d of profile
  p.x_max = 0.30;
  p.top = 0.2;
  p.y_min = 0.0;
  p.y_max = 0.04;
  return p;
}

// A close-packed-looking heap: columns of spheres every 0.5 d in x (staggered in y), each column
// filled up to the surface line h(s) = tan(angle) s + foot measured from its plate edge; the
// left side, the right side or both.
Frame synthetic_heap(double angle_degrees, bool left, bool right, unsigned seed) {
  std::mt19937 engine(seed);
  std::uniform_real_distribution<double> jitter(-0.1 * kDiameter, 0.1 * kDiameter);
  const PlateGeometry p = plate();
  const double slope = std::tan(angle_degrees * std::numbers::pi / 180.0), foot = 1.0 * kDiameter;
  Frame f;
  std::int64_t id = 0;
  for (double x = p.x_min + 0.5 * kDiameter; x < p.x_max - 0.25 * kDiameter; x += 0.5 * kDiameter) {
    const bool is_left = x < p.centre();
    if ((is_left && !left) || (!is_left && !right)) continue;
    const double s = is_left ? x - p.x_min : p.x_max - x;
    const double surface = foot + slope * s;
    for (double y = 0.5 * kDiameter; y < 0.04; y += kDiameter) {
      // Sphere tops land anywhere up to half a diameter below the surface: a rough heap face.
      for (double top = surface - 0.5 * kDiameter * std::uniform_real_distribution<double>(0.0, 1.0)(engine); top > 0.5 * kDiameter;
           top -= kDiameter) {
        f.id.push_back(id++);
        f.position.emplace_back(x + jitter(engine), y, p.top + top - 0.5 * kDiameter + jitter(engine));
        f.velocity.push_back(Vec3::Zero());
        f.angular_velocity.push_back(Vec3::Zero());
        f.radius.push_back(0.5 * kDiameter);
      }
    }
  }
  return f;
}

}  // namespace

class SyntheticHeap : public ::testing::TestWithParam<double> {};

TEST_P(SyntheticHeap, BothSidesRecoverTheSlopeAngle) {
  const double truth = GetParam();
  const SurfaceProfile profile = surface_profile(synthetic_heap(truth, true, true, 11), plate(), kDiameter);
  const AngleResult r = repose_angle(profile, FitWindow{});
  ASSERT_TRUE(r.ok) << r.problem;
  EXPECT_EQ(r.sides_used, 2);
  EXPECT_NEAR(r.left.angle_degrees, truth, 1.0);
  EXPECT_NEAR(r.right.angle_degrees, truth, 1.0);
  EXPECT_NEAR(r.angle_degrees, truth, 0.5);
  // The fit's own error bar (3 standard errors) covers the truth.
  EXPECT_LT(std::abs(r.angle_degrees - truth), 3.0 * r.angle_error_degrees + 1e-9);
  EXPECT_GT(r.left.r_squared, 0.95);
}

TEST_P(SyntheticHeap, AlphaShapeSurfaceRecoversTheSlopeAngle) {
  const double truth = GetParam();
  const SurfaceProfile profile = alpha_shape_profile(synthetic_heap(truth, true, true, 11), plate(), kDiameter);
  ASSERT_GT(profile.left.size(), 20u) << "too few exposed spheres found";
  const AngleResult r = repose_angle(profile, FitWindow{});
  ASSERT_TRUE(r.ok) << r.problem;
  EXPECT_NEAR(r.left.angle_degrees, truth, 1.0);
  EXPECT_NEAR(r.right.angle_degrees, truth, 1.0);
  EXPECT_NEAR(r.angle_degrees, truth, 0.5);
  EXPECT_LT(std::abs(r.angle_degrees - truth), 3.0 * r.angle_error_degrees + 1e-9);
}

INSTANTIATE_TEST_SUITE_P(KnownAngles, SyntheticHeap, ::testing::Values(20.0, 30.0, 38.0));

TEST(AlphaShape, EmptyAndTinyHeapsGiveEmptyProfiles) {
  EXPECT_TRUE(alpha_shape_profile(Frame{}, plate(), kDiameter).left.empty());
  EXPECT_FALSE(repose_angle(alpha_shape_profile(Frame{}, plate(), kDiameter), FitWindow{}).ok);
}

TEST(ReposeAngle, DistanceWindowGivesTheSameAngleOnAStraightHeap) {
  const SurfaceProfile profile = surface_profile(synthetic_heap(30.0, true, true, 5), plate(), kDiameter);
  const AngleResult r = repose_angle(profile, FitWindow{FitWindow::Kind::distance_from_edge, 2 * kDiameter, 12 * kDiameter});
  ASSERT_TRUE(r.ok);
  EXPECT_NEAR(r.angle_degrees, 30.0, 0.5);
  EXPECT_EQ(r.left.points, 10u);  // bin centres 2.5 d .. 11.5 d
}

TEST(ReposeAngle, OneSidedHeapReportsTheSideItHas) {
  const SurfaceProfile profile = surface_profile(synthetic_heap(30.0, true, false, 3), plate(), kDiameter);
  const AngleResult r = repose_angle(profile, FitWindow{});
  ASSERT_TRUE(r.ok);
  EXPECT_EQ(r.sides_used, 1);
  EXPECT_TRUE(r.left.ok);
  EXPECT_FALSE(r.right.ok);
  EXPECT_NEAR(r.angle_degrees, 30.0, 0.5);
  EXPECT_NE(r.problem.find("only the left side"), std::string::npos) << r.problem;
  EXPECT_TRUE(std::isfinite(r.angle_error_degrees));
}

TEST(ReposeAngle, EmptyPlateSaysThereIsNoHeap) {
  Frame empty;
  const SurfaceProfile profile = surface_profile(empty, plate(), kDiameter);
  const AngleResult r = repose_angle(profile, FitWindow{});
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.sides_used, 0);
  EXPECT_NE(r.problem.find("no spheres on the plate"), std::string::npos) << r.problem;
  EXPECT_EQ(r.angle_degrees, 0.0);
}

TEST(ReposeAngle, SingleLayerIsRefusedForTooFewPoints) {
  // Three spheres on the plate: no slope can be fitted with an error.
  Frame f;
  for (int k = 0; k < 3; ++k) {
    f.id.push_back(k);
    f.position.emplace_back(-0.29 + 0.1 * k, 0.02, 0.205);
    f.velocity.push_back(Vec3::Zero());
    f.angular_velocity.push_back(Vec3::Zero());
    f.radius.push_back(0.005);
  }
  const AngleResult r = repose_angle(surface_profile(f, plate(), kDiameter), FitWindow{});
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.problem.find("profile points in the window"), std::string::npos) << r.problem;
}

TEST(SurfaceProfile, HighestSphereTopPerBinFromEachEdge) {
  Frame f;
  auto add = [&](double x, double z) {
    f.id.push_back(std::int64_t(f.id.size()));
    f.position.emplace_back(x, 0.02, z);
    f.velocity.push_back(Vec3::Zero());
    f.angular_velocity.push_back(Vec3::Zero());
    f.radius.push_back(0.005);
  };
  add(-0.298, 0.205);  // left bin 0
  add(-0.296, 0.215);  // left bin 0, higher
  add(0.293, 0.205);   // right bin 0
  add(-0.31, 0.3);     // beyond the plate: not part of the heap
  add(0.0, 0.19);      // below the plate top
  const SurfaceProfile p = surface_profile(f, plate(), kDiameter);
  ASSERT_EQ(p.left.size(), 1u);
  EXPECT_NEAR(p.left[0].height, 0.02, 1e-12);  // 0.215 + 0.005 - 0.2
  EXPECT_NEAR(p.left[0].distance_from_edge, 0.005, 1e-12);
  ASSERT_EQ(p.right.size(), 1u);
  EXPECT_NEAR(p.right[0].height, 0.01, 1e-12);
  EXPECT_EQ(p.heap_particles, 3u);
}

// A staircase heap on a simple cubic lattice (spacing d, 4 rows between the front and rear
// walls): the column centred (j + 1/2) d from each edge holds j + 1 spheres, so the free surface
// is a 45 degree slope and the exposed spheres are exactly the top sphere of every column in every
// row, its top at (j + 1) d. The sphere beside a column's top, under the next column's top, fills
// the step's corner (the corner's tetrahedra have circumradius sqrt(3)/2 d < the 1 d probe) and is
// not surface; the risers face sideways (beyond 60 degrees of vertical) and add none.
TEST(AlphaShape, LatticeStaircaseExposesExactlyEachColumnsTopSphere) {
  PlateGeometry p = plate();
  p.x_min = -0.15, p.x_max = 0.15;  // 15 columns a side
  Frame f;
  std::vector<std::pair<double, double>> expected;  // (distance from the edge, height), the left side
  for (int j = 0; j < 15; ++j) {
    for (int side = 0; side < 2; ++side) {
      const double x = side == 0 ? p.x_min + (j + 0.5) * kDiameter : p.x_max - (j + 0.5) * kDiameter;
      for (int row = 0; row < 4; ++row) {
        for (int m = 0; m <= j; ++m) {
          f.id.push_back(std::int64_t(f.id.size()));
          f.position.emplace_back(x, (row + 0.5) * kDiameter, p.top + (m + 0.5) * kDiameter);
          f.velocity.push_back(Vec3::Zero());
          f.angular_velocity.push_back(Vec3::Zero());
          f.radius.push_back(0.5 * kDiameter);
        }
        if (side == 0) expected.emplace_back((j + 0.5) * kDiameter, (j + 1) * kDiameter);
      }
    }
  }
  const SurfaceProfile profile = alpha_shape_profile(f, p, kDiameter);
  for (const std::vector<ProfilePoint>* found : {&profile.left, &profile.right}) {
    std::vector<std::pair<double, double>> points;
    for (const ProfilePoint& q : *found) points.emplace_back(q.distance_from_edge, q.height);
    std::sort(points.begin(), points.end());
    ASSERT_EQ(points.size(), expected.size());
    for (std::size_t k = 0; k < points.size(); ++k) {
      EXPECT_NEAR(points[k].first, expected[k].first, 1e-12) << k;
      EXPECT_NEAR(points[k].second, expected[k].second, 1e-12) << k;
    }
  }
  // Every exposed top lies on h = s + d/2: the fit is exactly 45 degrees with no error.
  const AngleResult r = repose_angle(profile, FitWindow{});
  ASSERT_TRUE(r.ok) << r.problem;
  EXPECT_NEAR(r.angle_degrees, 45.0, 1e-9);
  EXPECT_NEAR(r.angle_error_degrees, 0.0, 1e-6);
  EXPECT_EQ(profile.heap_particles, f.size());
}
