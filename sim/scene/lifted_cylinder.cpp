#include "sim/scene/lifted_cylinder.hpp"

#include <limits>

namespace sandpile {

double lift_ends_at(const LiftedCylinder& test, double diameter) {
  // A ramp up and one down travel half their time at speed each: lift_height d takes
  // lift_height d / v plus one ramp.
  return test.lift_at + test.lift_height * diameter / test.lift_speed + test.lift_ramp;
}

void build_lifted_cylinder(const LiftedCylinder& test, double d, Scene& scene) {
  const double radius = 0.5 * test.diameter * d, length = test.height * d;
  if (test.base_diameter) {
    scene.walls.push_back(Wall::disc("base", Vec3::Zero(), Vec3::UnitZ(), 0.5 * *test.base_diameter * d));
    // What rolls off the base falls away: taken out 5 d below it, where it cannot return.
    scene.sink_below_height = -5.0 * d;
  } else {
    scene.walls.push_back(Wall::plane("floor", Vec3::Zero(), Vec3::UnitZ()));
  }
  Wall tube = Wall::cylinder("tube", Vec3::Zero(), Vec3::UnitZ(), radius, length, CylinderSide::both);
  tube.motion.velocity = Vec3(0.0, 0.0, test.lift_speed);
  tube.motion.start = test.lift_at;
  tube.motion.ramp = test.lift_ramp;
  tube.motion.stop = lift_ends_at(test, d);
  tube.removed_at = tube.motion.stop;
  scene.walls.push_back(tube);

  RandomFill& fill = *scene.fill;
  const double r = 0.5 * d;
  fill.region_min = Vec3(-radius + r, -radius + r, test.fill_clearance * d + r);
  fill.region_max = Vec3(radius - r, radius - r, length - r);
  fill.within_cylinder = FillCylinder{Vec3::Zero(), Vec3::UnitZ(), radius - r};

  HeapBase base;
  base.radius = test.base_diameter ? 0.5 * *test.base_diameter * d : std::numeric_limits<double>::infinity();
  scene.heap_base = base;
  // The fill settles at rest inside the tube: the run must not stop before the heap has formed.
  scene.rest_check_not_before = tube.removed_at;
}

}  // namespace sandpile
