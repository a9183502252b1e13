#include "sim/scene/poured_cone.hpp"

namespace sandpile {

InsertionSpec poured_cone_stream(const PouredCone& test, double d, std::uint64_t count, const Scene& scene,
                                 const InsertionSpec& rate) {
  InsertionSpec spec;
  spec.region.shape = InsertionRegion::Shape::cylinder;
  spec.region.base_centre = Vec3(0.0, 0.0, test.drop_height * d);
  spec.region.axis = Vec3::UnitZ();
  spec.region.radius = 0.5 * test.outlet_diameter * d;
  spec.region.height = kOutletRegionLength * d;
  spec.velocity = Vec3(0.0, 0.0, -test.outlet_speed);
  spec.start = test.pour_from;
  spec.every = spec.region.height / test.outlet_speed;
  spec.number_rate = rate.number_rate;
  spec.mass_rate = rate.mass_rate;
  spec.count = count;
  spec.diameter = scene.fill->diameter;
  spec.size_distribution = scene.fill->size_distribution;
  return spec;
}

void build_poured_cone(const PouredCone& test, double d, Scene& scene) {
  const double radius = 0.5 * test.base_diameter * d;
  scene.walls.push_back(Wall::disc("base", Vec3::Zero(), Vec3::UnitZ(), radius));
  // What rolls off the base falls away: taken out 5 d below it, where it cannot return.
  scene.sink_below_height = -5.0 * d;
  HeapBase base;
  base.radius = radius;
  scene.heap_base = base;
}

}  // namespace sandpile
