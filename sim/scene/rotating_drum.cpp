#include "sim/scene/rotating_drum.hpp"

#include <numbers>

namespace sandpile {

void build_rotating_drum(const RotatingDrum& drum, double d, Scene& scene) {
  const double radius = 0.5 * drum.diameter * d, length = drum.length * d;
  Wall shell = Wall::cylinder("drum", Vec3::Zero(), Vec3::UnitY(), radius, length, CylinderSide::inner);
  shell.motion.spin = drum.rpm * 2.0 * std::numbers::pi / 60.0;
  shell.motion.start = drum.spin_from;
  shell.motion.ramp = drum.spin_ramp;
  shell.closed_base = shell.closed_top = true;
  scene.walls.push_back(shell);
  // The end walls turn with the drum: discs spinning about +y through their centres.
  // The end walls turn with the drum, facing in: leak-proof, as the drum is.
  for (const Wall& end : cylinder_end_discs(shell)) scene.walls.push_back(end);
  RandomFill& fill = *scene.fill;
  const double r = 0.5 * d;
  fill.region_min = Vec3(-radius + r, r, -radius + r);
  fill.region_max = Vec3(radius - r, length - r, radius - r);
  fill.within_cylinder = FillCylinder{Vec3::Zero(), Vec3::UnitY(), radius - r};
  DrumGeometry geometry;
  geometry.radius = radius;
  geometry.length = length;
  geometry.spin = shell.motion.spin;
  geometry.steady_from = drum.spin_from + drum.spin_ramp;
  scene.drum = geometry;
}

}  // namespace sandpile
