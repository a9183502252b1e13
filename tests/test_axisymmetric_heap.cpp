// The angle of a heap round a vertical axis, on cones built here: the radial profile and every
// silhouette of a cone of half-angle 90 - theta give theta; a heap steeper on one side shows each
// side to the views that see it, and the silhouettes' mean and spread are those of the sides.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <numbers>

#include "analysis/axisymmetric_heap.hpp"

using namespace sandpile;

namespace {

constexpr double kD = 0.01;
constexpr double kDegree = std::numbers::pi / 180.0;

// Columns of spheres on a square lattice of spacing d round the axis (a half-spacing off it), each as tall as the
// surface height(x, y) above the base at that column (its top sphere's top exactly on it), and a
// one-sphere layer out to foot_radius: the level foot a heap's edge has.
Frame heap_of(const HeapAxis& axis, double foot_radius, const std::function<double(double, double)>& height) {
  Frame f;
  const int reach = int(std::ceil(foot_radius / kD)) + 1;
  for (int i = -reach; i <= reach; ++i) {
    for (int j = -reach; j <= reach; ++j) {
      // Columns in the bins' middles: on their boundaries, rounding would put two in one bin.
      const double dx = (i + 0.5) * kD, dy = (j + 0.5) * kD;
      if (std::hypot(dx, dy) > foot_radius - 0.5 * kD) continue;
      const double top = std::max(kD, height(dx, dy));
      for (double z = top - 0.5 * kD; z > 0.0; z -= kD) {
        f.id.push_back(std::int64_t(f.id.size()));
        f.position.push_back(Vec3(axis.x + dx, axis.y + dy, axis.base + z));
        f.radius.push_back(0.5 * kD);
      }
    }
  }
  return f;
}

double cone(double slope_degrees, double radius, double dx, double dy) {
  return (radius - std::hypot(dx, dy)) * std::tan(slope_degrees * kDegree);
}

}  // namespace

TEST(AxisymmetricHeap, ConeGivesItsAngleRadiallyAndFromEverySilhouette) {
  const HeapAxis axis{0.13, -0.07, 0.02};  // off the origin, on a raised base
  const double theta = 30.0, radius = 20 * kD;
  const Frame f = heap_of(axis, radius + 4 * kD, [&](double x, double y) { return cone(theta, radius, x, y); });
  const AxisymmetricAngle a = measure_axisymmetric_heap(f, axis, kD, 4);
  ASSERT_TRUE(a.radial.result.left.ok) << a.radial.result.left.problem;
  EXPECT_FALSE(a.radial.result.right.ok);  // one side, all the way round
  // The edge: the farthest top on the base, rounded up to a whole bin.
  EXPECT_NEAR(a.edge_radius, std::ceil((radius + 4 * kD) / kD - 1e-9) * kD, 1e-12);
  EXPECT_NEAR(a.radial.result.left.angle_degrees, theta, 1.0);
  ASSERT_EQ(a.silhouettes.size(), 4u);
  EXPECT_EQ(a.silhouette_sides, 8);
  for (const MeasuredAngle& view : a.silhouettes) {
    EXPECT_NEAR(view.result.left.angle_degrees, theta, 1.0);
    EXPECT_NEAR(view.result.right.angle_degrees, theta, 1.0);
  }
  EXPECT_NEAR(a.silhouette_mean_degrees, theta, 1.0);
  EXPECT_LT(a.silhouette_sd_degrees, 1.0);
  EXPECT_EQ(a.azimuths_degrees, (std::vector<double>{0.0, 45.0, 90.0, 135.0}));
}

// Steeper where x > 0: the view along y (azimuth 0) sees 20 degrees on its left and 30 on its
// right; the view along x (azimuth 90) sees the taller half's outline, 30 on both sides. The
// mean of 20, 30, 30, 30 is 27.5 with sd 5. The radial profile averages the two halves' heights
// round each ring: atan((tan 20 + tan 30) / 2) = 25.2 degrees.
TEST(AxisymmetricHeap, LopsidedHeapShowsEachSideToTheViewsThatSeeIt) {
  const HeapAxis axis{0.0, 0.0, 0.0};
  const double radius = 20 * kD;
  const Frame f = heap_of(axis, radius + 4 * kD, [&](double x, double y) {
    return x > 0.0 ? cone(30.0, radius, x, y) : cone(20.0, radius, x, y);
  });
  const AxisymmetricAngle a = measure_axisymmetric_heap(f, axis, kD, 2);
  ASSERT_EQ(a.silhouette_sides, 4);
  EXPECT_NEAR(a.silhouettes[0].result.left.angle_degrees, 20.0, 1.0);
  EXPECT_NEAR(a.silhouettes[0].result.right.angle_degrees, 30.0, 1.0);
  EXPECT_NEAR(a.silhouettes[1].result.left.angle_degrees, 30.0, 1.0);
  EXPECT_NEAR(a.silhouettes[1].result.right.angle_degrees, 30.0, 1.0);
  EXPECT_NEAR(a.silhouette_mean_degrees, 27.5, 0.5);
  EXPECT_NEAR(a.silhouette_sd_degrees, 5.0, 1.0);
  EXPECT_NEAR(a.silhouette_se_degrees, a.silhouette_sd_degrees / 2.0, 1e-12);
  const double averaged = std::atan(0.5 * (std::tan(20.0 * kDegree) + std::tan(30.0 * kDegree))) / kDegree;
  EXPECT_NEAR(a.radial.result.left.angle_degrees, averaged, 1.0);
}

TEST(AxisymmetricHeap, BaseRadiusBoundsTheHeapAndNothingOnTheBaseIsNoHeap) {
  HeapAxis axis{0.0, 0.0, 0.0, 15 * kD};
  const Frame f = heap_of(axis, 25 * kD, [&](double x, double y) { return cone(25.0, 20 * kD, x, y); });
  const AxisymmetricAngle a = measure_axisymmetric_heap(f, axis, kD, 4);
  EXPECT_DOUBLE_EQ(a.edge_radius, 15 * kD);
  for (const ProfilePoint& p : a.radial_profile.left) EXPECT_LE(p.x, 15 * kD);
  // The same spheres all below a base raised over them: nothing stands on it.
  axis.base = 1.0;
  const AxisymmetricAngle none = measure_axisymmetric_heap(f, axis, kD, 4);
  EXPECT_EQ(none.radial_profile.heap_particles, 0u);
  EXPECT_FALSE(none.radial.result.ok);
  EXPECT_EQ(none.silhouette_sides, 0);
  EXPECT_THROW(radial_profile(f, axis, 0.0), std::invalid_argument);
  EXPECT_THROW(measure_axisymmetric_heap(f, axis, kD, 0), std::invalid_argument);
}
