// Discs, cylinders and walls that move by prescription: their closest points against geometry
// worked by hand, the motion's travel against its speed integrated numerically, and three
// mesh-free checks with known answers: a sphere on a plate that starts moving ends at 2/7 of the
// plate's speed, a sphere in a spinning drum rests at tan(theta) = mu_r / R, and a piston that
// starts far away still finds the sphere it reaches (nothing passes through a moving wall).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "scene_fixtures.hpp"
#include "sim/physics/wall.hpp"
#include "sim/simulation.hpp"

using namespace sandpile;
using namespace sandpile::testing;

namespace {

constexpr double kDiameter = 0.01, kRadius = 0.005, kGravity = 9.81;

// The midpoint rule over many small steps: an integral of speed_fraction worked apart from travel().
double travel_by_quadrature(const WallMotion& m, double time) {
  const int steps = 400000;
  const double h = time / steps;
  double sum = 0.0;
  for (int k = 0; k < steps; ++k) sum += m.speed_fraction((k + 0.5) * h) * h;
  return sum;
}

}  // namespace

TEST(WallMotion, TravelIsTheIntegralOfTheSpeedProfile) {
  WallMotion plain;
  plain.velocity = Vec3(0, 0, 1);
  plain.start = 0.2;
  WallMotion ramped = plain;
  ramped.ramp = 0.3;
  ramped.stop = 2.0;
  WallMotion short_run = ramped;  // shorter than two ramps: it turns before full speed
  short_run.stop = 0.6;
  for (const WallMotion& m : {plain, ramped, short_run}) {
    for (double t : {0.0, 0.1, 0.3, 0.5, 0.55, 0.8, 1.0, 1.9, 2.5}) {
      // The midpoint rule is off by up to half a step where the speed jumps (the plain start).
      EXPECT_NEAR(m.travel(t), travel_by_quadrature(m, t), 1e-5) << "t = " << t << ", stop = " << m.stop;
    }
  }
  // The ramped run: full speed between 0.5 and 1.7 s, so it travels (2.0 - 0.2) - 0.3 = 1.5 in all.
  EXPECT_NEAR(ramped.travel(3.0), 1.5, 1e-12);
  EXPECT_DOUBLE_EQ(ramped.speed_fraction(0.35), 0.5);
  EXPECT_DOUBLE_EQ(ramped.speed_fraction(1.0), 1.0);
  // The short run peaks at 0.4 s with (0.2 / 0.3) of full speed: a triangle of area 0.4 * (2/3) / 2.
  EXPECT_NEAR(short_run.travel(1.0), 0.4 * (2.0 / 3.0) / 2.0, 1e-12);
}

TEST(WallShapes, CylinderClosestPointsFollowTheGeometry) {
  // Axis along z from the origin, radius 0.05, length 0.1.
  const Wall inner = Wall::cylinder("tube", Vec3::Zero(), Vec3::UnitZ(), 0.05, 0.1, CylinderSide::inner);
  auto t = closest_point(inner, Vec3(0.03, 0.0, 0.04));
  ASSERT_TRUE(t);
  EXPECT_NEAR(t->distance, 0.02, 1e-15);
  EXPECT_TRUE(t->normal.isApprox(Vec3::UnitX()));
  EXPECT_TRUE(t->point.isApprox(Vec3(0.05, 0.0, 0.04)));
  // Outside a leak-proof inner side: negative, pushed back in.
  t = closest_point(inner, Vec3(0.0, 0.06, 0.05));
  EXPECT_NEAR(t->distance, -0.01, 1e-15);
  EXPECT_TRUE(t->normal.isApprox(Vec3::UnitY()));
  // Below the base: the rim, by Pythagoras (0.02 radially in, 0.01 below).
  t = closest_point(inner, Vec3(0.03, 0.0, -0.01));
  EXPECT_NEAR(t->distance, std::hypot(0.02, 0.01), 1e-15);
  EXPECT_TRUE(t->point.isApprox(Vec3(0.05, 0.0, 0.0)));
  EXPECT_TRUE(t->normal.isApprox(Vec3(0.02, 0.0, 0.01).normalized()));  // from the centre to the rim
  // Above the far end.
  t = closest_point(inner, Vec3(0.0, -0.08, 0.14));
  EXPECT_NEAR(t->distance, std::hypot(0.03, 0.04), 1e-15);

  const Wall outer = Wall::cylinder("post", Vec3::Zero(), Vec3::UnitZ(), 0.05, 0.1, CylinderSide::outer);
  t = closest_point(outer, Vec3(0.07, 0.0, 0.05));
  EXPECT_NEAR(t->distance, 0.02, 1e-15);
  EXPECT_TRUE(t->normal.isApprox(-Vec3::UnitX()));
  t = closest_point(outer, Vec3(0.04, 0.0, 0.05));
  EXPECT_NEAR(t->distance, -0.01, 1e-15);
  EXPECT_TRUE(t->normal.isApprox(-Vec3::UnitX()));  // so the contact pushes the leaked sphere back out

  // A thin shell: touched from either side, the normal towards the shell.
  const Wall shell = Wall::cylinder("shell", Vec3::Zero(), Vec3::UnitZ(), 0.05, 0.1, CylinderSide::both);
  t = closest_point(shell, Vec3(0.053, 0.0, 0.05));
  EXPECT_NEAR(t->distance, 0.003, 1e-15);
  EXPECT_TRUE(t->normal.isApprox(-Vec3::UnitX()));
  t = closest_point(shell, Vec3(0.047, 0.0, 0.05));
  EXPECT_NEAR(t->distance, 0.003, 1e-15);
  EXPECT_TRUE(t->normal.isApprox(Vec3::UnitX()));

  // A tilted axis: the same geometry turned.
  const Vec3 axis = Vec3(1, 1, 0).normalized();
  const Wall tilted = Wall::cylinder("tilted", Vec3(1, 2, 3), axis, 0.05, 0.1, CylinderSide::inner);
  const Vec3 radial = Vec3(0, 0, 1);
  t = closest_point(tilted, Vec3(1, 2, 3) + 0.05 * axis + 0.01 * radial);
  EXPECT_NEAR(t->distance, 0.04, 1e-12);
  EXPECT_TRUE(t->normal.isApprox(radial, 1e-12));

  // A closed end hands what lies beyond it within the radius to its disc's face; the rim stays
  // the cylinder's and the disc leaves it alone, so each point near the end is one contact.
  Wall closed = shell;
  closed.closed_base = closed.closed_top = true;
  const std::vector<Wall> ends = cylinder_end_discs(closed);
  ASSERT_EQ(ends.size(), 2u);
  const auto contacts = [&](const Vec3& x, double r) {
    int n = 0;
    for (const Wall* w : std::initializer_list<const Wall*>{&closed, &ends[0], &ends[1]}) {
      const auto touch = closest_point(*w, x);
      n += touch && touch->distance < r;
    }
    return n;
  };
  EXPECT_FALSE(closest_point(closed, Vec3(0.03, 0.0, -0.01)));
  EXPECT_FALSE(closest_point(closed, Vec3(0.03, 0.0, 0.11)));
  EXPECT_TRUE(closest_point(closed, Vec3(0.03, 0.0, 0.01)));
  EXPECT_EQ(contacts(Vec3(0.03, 0.0, -0.004), 0.005), 1);    // under the bottom's face
  EXPECT_EQ(contacts(Vec3(0.0545, 0.0, 0.001), 0.005), 1);   // beside the side, near the bottom: the side
  EXPECT_EQ(contacts(Vec3(0.053, 0.0, -0.002), 0.005), 1);   // off the bottom's edge: the rim
  EXPECT_EQ(contacts(Vec3(0.047, 0.0, 0.003), 0.005), 2);    // inside the closed corner: side and bottom
  EXPECT_EQ(contacts(Vec3(0.053, 0.0, 0.102), 0.005), 1);    // off the top's edge: the rim
}

TEST(WallShapes, ClosedEndsOfALeakProofCylinderFaceInAndHoldWhatGotThrough) {
  Wall drum = Wall::cylinder("drum", Vec3::Zero(), Vec3::UnitY(), 0.1, 0.05, CylinderSide::inner);
  drum.closed_base = drum.closed_top = true;
  drum.motion.spin = 2.0;
  const std::vector<Wall> ends = cylinder_end_discs(drum);
  ASSERT_EQ(ends.size(), 2u);
  for (const Wall& end : ends) {
    EXPECT_TRUE(end.one_sided);
    EXPECT_TRUE((end.motion.spin * end.normal).isApprox(2.0 * Vec3::UnitY()));  // the drum's turn
  }
  // A centre 1 mm past the front end (y < 0) is pushed back in: a negative distance.
  const auto t = closest_point(ends[0], Vec3(0.02, -0.001, 0.0));
  ASSERT_TRUE(t);
  EXPECT_NEAR(t->distance, -0.001, 1e-15);
  EXPECT_TRUE(t->normal.isApprox(-Vec3::UnitY()));
  const auto rear = closest_point(ends[1], Vec3(0.02, 0.052, 0.0));
  EXPECT_NEAR(rear->distance, -0.002, 1e-15);
}

TEST(WallShapes, DiscClosestPointsAreItsFaceOrItsRim) {
  const Wall disc = Wall::disc("lid", Vec3(0, 0, 1), Vec3::UnitZ(), 0.1);
  auto t = closest_point(disc, Vec3(0.05, 0.02, 1.004));
  ASSERT_TRUE(t);
  EXPECT_NEAR(t->distance, 0.004, 1e-15);
  EXPECT_TRUE(t->normal.isApprox(-Vec3::UnitZ()));
  t = closest_point(disc, Vec3(0.05, 0.0, 0.997));  // under it: two-sided, as a plate
  EXPECT_NEAR(t->distance, 0.003, 1e-15);
  EXPECT_TRUE(t->normal.isApprox(Vec3::UnitZ()));
  t = closest_point(disc, Vec3(0.13, 0.0, 1.04));  // beyond the rim
  EXPECT_NEAR(t->distance, 0.05, 1e-15);
  EXPECT_TRUE(t->point.isApprox(Vec3(0.1, 0.0, 1.0)));
}

TEST(MovingWalls, PlacedWallsFollowTheirTravelAndCarryTheirSurfaceVelocity) {
  std::vector<Wall> walls{Wall::disc("turntable", Vec3(0, 0, 0.5), Vec3::UnitZ(), 0.2)};
  walls[0].motion.velocity = Vec3(0.1, 0, 0);
  walls[0].motion.spin = 3.0;
  walls[0].motion.start = 1.0;
  const std::vector<Wall> at = walls_at(walls, 3.0);
  EXPECT_TRUE(at[0].point.isApprox(Vec3(0.2, 0, 0.5)));
  // Spin about +z through the moved centre: 0.1 m from it along x the surface moves along +y at
  // 0.3 m/s, on top of the translation.
  EXPECT_TRUE(at[0].surface_velocity(Vec3(0.3, 0, 0.5)).isApprox(Vec3(0.1, 0.3, 0)));
  EXPECT_TRUE(walls_at(walls, 0.5)[0].surface_velocity(Vec3(0.1, 0, 0.5)).isZero(0.0));
}

// A sphere at rest on a plate that starts moving at v slides, accelerated at mu g, until it rolls
// without slipping: its speed is then 2 v / 7 (the friction impulse J gives the centre J / m and
// the rim J R^2 / I = 5 J / (2 m); no slip when J / m + 5 J / (2 m) = v).
TEST(MovingWalls, SphereOnAPlateThatStartsMovingRollsAtTwoSeventhsOfItsSpeed) {
  Scene s = bare_scene();
  s.gravity = Vec3(0, 0, -kGravity);
  const double mu = 0.3, v = 0.2, starts = 0.02;
  s.particle_wall = ContactCoefficients{mu, 0.0, 0.4};
  Wall belt = Wall::plane("belt", Vec3::Zero(), Vec3::UnitZ());
  belt.motion.velocity = Vec3(v, 0, 0);
  belt.motion.start = starts;
  s.walls.push_back(belt);
  const double m = sphere_mass(s, kDiameter);
  const double rest = kRadius - hertz_static_overlap(m * kGravity, s.material.effective_modulus(), kRadius);
  const double dt = 2e-5;
  Simulation sim(s, {sphere(Vec3(0, 0, rest), kDiameter)}, dt);
  const double sliding = 2.0 * v / (7.0 * mu * kGravity);  // 0.0194 s
  run_until(sim, 100000, [&](const Simulation& x) { return x.time() >= starts + 0.5 * sliding; });
  EXPECT_NEAR(sim.particles().velocity[0].x(), mu * kGravity * 0.5 * sliding, 0.02 * mu * kGravity * sliding);
  run_until(sim, 100000, [&](const Simulation& x) { return x.time() >= starts + 5.0 * sliding; });
  EXPECT_NEAR(sim.particles().velocity[0].x(), 2.0 * v / 7.0, 0.01 * v);
  // Rolling on the plate: the contact point moves with the belt.
  const Vec3 rim = sim.particles().velocity[0] + sim.particles().angular_velocity[0].cross(Vec3(0, 0, -kRadius));
  EXPECT_NEAR(rim.x(), v, 0.01 * v);
}

// A sphere moving with a plate that moves at the same velocity feels no friction: the wall's
// velocity enters the relative velocity and the tangential history stays empty.
TEST(MovingWalls, SphereCarriedByAPlateAtItsSpeedFeelsNoFriction) {
 for (const bool linear : {false, true}) {  // the batched law and the linear spring's one-contact path
  Scene s = bare_scene();
  s.gravity = Vec3(0, 0, -kGravity);
  s.particle_wall = ContactCoefficients{0.5, 0.0, 0.4};
  s.particle_wall.linear_tangential = linear;
  const Vec3 v(0.3, -0.1, 0.0);
  Wall belt = Wall::plane("belt", Vec3::Zero(), Vec3::UnitZ());
  belt.motion.velocity = v;
  s.walls.push_back(belt);
  const double m = sphere_mass(s, kDiameter);
  const double rest = kRadius - hertz_static_overlap(m * kGravity, s.material.effective_modulus(), kRadius);
  Simulation sim(s, {sphere(Vec3(0, 0, rest), kDiameter, v)}, 2e-5);
  run_until(sim, 5000, [](const Simulation&) { return false; });
  EXPECT_LT((sim.particles().velocity[0] - v).norm(), 1e-6);
  ASSERT_EQ(sim.wall_contacts().size(), 1u);
  EXPECT_LT(sim.wall_contacts().tangential_force[0].norm(), 1e-9 * m * kGravity) << "linear " << linear;
 }
}

// The drum: a sphere rolling in place in a drum spinning about a horizontal axis rests where its
// rolling resistance balances: friction f = m g sin(theta) holds it and its torque f R equals the
// rolling torque mu_r N = mu_r m g cos(theta), so tan(theta) = mu_r / R, whatever the spin.
// Started there (spinning so its rim moves with the drum), it stays; started at the bottom it
// would swing about that angle without end, as a frictionless rolling pendulum does.
TEST(MovingWalls, SphereInASpinningDrumRestsWhereRollingFrictionBalancesGravity) {
  for (const double spin : {2.0, 5.0}) {
    Scene s = bare_scene();
    s.gravity = Vec3(0, 0, -kGravity);
    const double mu_r = 1e-3, drum_radius = 0.05;
    s.particle_wall = ContactCoefficients{0.5, mu_r, 0.4};
    Wall drum = Wall::cylinder("drum", Vec3(0, -0.02, 0), Vec3::UnitY(), drum_radius, 0.04, CylinderSide::inner);
    drum.motion.spin = spin;
    s.walls.push_back(drum);
    const double theta = std::atan(mu_r / kRadius);
    const double load = sphere_mass(s, kDiameter) * kGravity * std::cos(theta);
    const double from_axis =
        drum_radius - kRadius + hertz_static_overlap(load, s.material.effective_modulus(), kRadius);
    // Spin about +y carries the bottom of the drum towards -x.
    const Vec3 start(-from_axis * std::sin(theta), 0.0, -from_axis * std::cos(theta));
    const Vec3 rolling_in_place(0.0, spin * drum_radius / kRadius, 0.0);
    Simulation sim(s, {sphere(start, kDiameter, Vec3::Zero(), rolling_in_place)}, 2e-5);
    double lowest = theta, highest = theta;
    run_until(sim, 200000, [&](const Simulation& x) {
      const Vec3& c = x.particles().position[0];
      const double at = std::atan2(-c.x(), -c.z());
      lowest = std::min(lowest, at);
      highest = std::max(highest, at);
      return x.time() >= 2.0;
    });
    EXPECT_NEAR(lowest, theta, 1e-3 * theta) << "spin " << spin;
    EXPECT_NEAR(highest, theta, 1e-3 * theta) << "spin " << spin;
    EXPECT_LT(sim.particles().velocity[0].norm(), 1e-4);
    EXPECT_NEAR(sim.particles().angular_velocity[0].y() * kRadius, spin * drum_radius, 1e-3 * spin * drum_radius);
  }
}

// A piston that starts far beyond the neighbour skin reaches a free sphere: the lists are rebuilt
// as the wall travels, so the sphere is struck (elastically: it leaves at twice the piston's
// speed) and never ends behind the piston.
TEST(MovingWalls, PistonFromBeyondTheSkinStrikesTheSphereItReaches) {
  Scene s = bare_scene();
  s.particle_wall = ContactCoefficients{0.0, 0.0, 0.0};
  const double speed = 0.5;
  Wall piston = Wall::plane("piston", Vec3(0, 0, 0.1), -Vec3::UnitZ());
  piston.motion.velocity = Vec3(0, 0, -speed);
  s.walls.push_back(piston);
  Simulation sim(s, {sphere(Vec3::Zero(), kDiameter)}, 2e-5);
  bool behind = false;
  run_until(sim, 100000, [&](const Simulation& x) {
    const double wall_z = 0.1 - speed * x.time();
    behind = behind || x.particles().position[0].z() > wall_z;
    return x.time() >= 0.3;
  });
  EXPECT_FALSE(behind);
  EXPECT_NEAR(sim.particles().velocity[0].z(), -2.0 * speed, 1e-3 * speed);
  EXPECT_GT(sim.rebuilds(), 10u);
}

// EPSD rolling and twisting resist the spin relative to the wall: a sphere at the centre of a
// turntable, turning with it, feels no twisting torque and keeps the turntable's spin.
TEST(MovingWalls, EpsdRollingTakesTheSpinRelativeToASpinningWall) {
  Scene s = bare_scene();
  s.gravity = Vec3(0, 0, -kGravity);
  s.particle_wall = ContactCoefficients{0.5, 1e-3, 0.4};
  s.particle_wall.epsd_rolling = s.particle_wall.rolling_torsion = true;
  s.particle_wall.rolling_damping_ratio = 0.3;
  const double spin = 3.0;
  Wall table = Wall::disc("turntable", Vec3::Zero(), Vec3::UnitZ(), 0.1);
  table.motion.spin = spin;
  s.walls.push_back(table);
  const double m = sphere_mass(s, kDiameter);
  const double rest = kRadius - hertz_static_overlap(m * kGravity, s.material.effective_modulus(), kRadius);
  Simulation sim(s, {sphere(Vec3(0, 0, rest), kDiameter, Vec3::Zero(), Vec3(0, 0, spin))}, 2e-5);
  run_until(sim, 10000, [](const Simulation&) { return false; });
  EXPECT_NEAR(sim.particles().angular_velocity[0].z(), spin, 1e-6 * spin);
}
