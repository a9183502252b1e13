#include "sim/scene/scene_limits.hpp"

#include <cmath>
#include <sstream>

#include "sim/scene/scene_error.hpp"

namespace sandpile {
namespace {

[[noreturn]] void refuse(const Scene& scene, const std::string& where, double value,
                         const std::string& expected) {
  std::ostringstream s;
  s.precision(6);
  s << scene.source_path << ": " << where << " = " << value << ": expected " << expected;
  throw SceneError(s.str());
}

void check_range(const Scene& scene, const std::string& where, double value, double lo, double hi,
                 const std::string& unit) {
  if (value >= lo && value <= hi) return;
  std::ostringstream expected;
  expected << "a value in [" << lo << ", " << hi << "] " << unit;
  refuse(scene, where, value, expected.str());
}

void check_position(const Scene& scene, const std::string& where, const Vec3& x) {
  const double largest = x.cwiseAbs().maxCoeff();
  if (largest <= SceneLimits::max_coordinate) return;
  std::ostringstream expected;
  expected << "every coordinate within +-" << SceneLimits::max_coordinate << " m";
  refuse(scene, where + " (largest coordinate)", largest, expected.str());
}

}  // namespace

void check_scene_limits(const Scene& scene) {
  std::ostringstream g;
  g << "a magnitude of at most " << SceneLimits::max_gravity << " m/s^2";
  // stableNorm: |(0, 0, -1e300)| is 1e300, not the inf of squaring it.
  if (!(scene.gravity.stableNorm() <= SceneLimits::max_gravity)) {
    refuse(scene, "[gravity] acceleration (magnitude)", scene.gravity.stableNorm(), g.str());
  }
  check_range(scene, "[material] density", scene.material.density, SceneLimits::min_density,
              SceneLimits::max_density, "kg/m^3");
  check_range(scene, "[material] youngs_modulus", scene.material.youngs_modulus,
              SceneLimits::min_youngs_modulus, SceneLimits::max_youngs_modulus, "Pa");
  // The fill's sizes are the stream's too.
  if (scene.fill && (scene.fill->count > 0 || scene.insertion)) {
    if (const auto& sizes = scene.fill->size_distribution) {
      // Every drawn diameter lies within the truncation; the stated d sizes the container.
      const SizeRange range = truncation(*sizes);
      const std::string table = "[particles.size_distribution] ";
      check_range(scene, table + "smallest diameter (min, or the truncation)", range.min, SceneLimits::min_diameter,
                  SceneLimits::max_diameter, "m");
      check_range(scene, table + "largest diameter (max, or the truncation)", range.max, SceneLimits::min_diameter,
                  SceneLimits::max_diameter, "m");
      check_range(scene, table + "d50", scene.fill->diameter, SceneLimits::min_diameter, SceneLimits::max_diameter, "m");
    } else {
      check_range(scene, "[particles] diameter", scene.fill->diameter, SceneLimits::min_diameter,
                  SceneLimits::max_diameter, "m");
    }
  }
  if (scene.fill && scene.fill->count > 0) {
    check_position(scene, "[particles] region_min", scene.fill->region_min);
    check_position(scene, "[particles] region_max", scene.fill->region_max);
  }
  if (scene.insertion) {
    const InsertionSpec& spec = scene.insertion->spec;
    check_position(scene, "[insertion] region (lower corner)", spec.region.lower_corner());
    check_position(scene, "[insertion] region (upper corner)", spec.region.upper_corner());
    check_range(scene, "[insertion] velocity (speed)", spec.velocity.stableNorm(), 0.0, SceneLimits::max_speed, "m/s");
  }
  for (std::size_t k = 0; k < scene.particles.size(); ++k) {
    const ParticleSpec& p = scene.particles[k];
    const std::string table = "[particles.list." + std::to_string(k) + "] ";
    check_range(scene, table + "diameter", p.diameter, SceneLimits::min_diameter,
                SceneLimits::max_diameter, "m");
    check_position(scene, table + "position", p.position);
    check_range(scene, table + "velocity (speed)", p.velocity.stableNorm(), 0.0, SceneLimits::max_speed, "m/s");
    check_range(scene, table + "angular_velocity (times the radius)",
                p.angular_velocity.stableNorm() * 0.5 * p.diameter, 0.0, SceneLimits::max_speed, "m/s");
  }
  for (std::size_t k = 0; k < scene.walls.size(); ++k) {
    const Wall& w = scene.walls[k];
    const std::string table = "[walls." + std::to_string(k) + "] (" + w.name + ") ";
    switch (w.shape) {
      case WallShape::plane: check_position(scene, table + "point", w.point); break;
      case WallShape::rectangle:
        check_position(scene, table + "corner", w.point);
        check_position(scene, table + "corner + edge_a + edge_b", w.point + w.edge_a + w.edge_b);
        break;
      case WallShape::disc:
        check_position(scene, table + "centre", w.point);
        check_range(scene, table + "radius", w.radius, 0.0, SceneLimits::max_coordinate, "m");
        break;
      case WallShape::cylinder:
        check_position(scene, table + "base_centre", w.point);
        check_position(scene, table + "base_centre + length * axis", w.point + w.length * w.normal);
        check_range(scene, table + "radius", w.radius, 0.0, SceneLimits::max_coordinate, "m");
        break;
    }
    check_range(scene, table + "velocity (speed)", w.motion.velocity.stableNorm(), 0.0, SceneLimits::max_speed, "m/s");
    check_range(scene, table + "spin (times the radius)", std::abs(w.motion.spin) * w.radius, 0.0,
                SceneLimits::max_speed, "m/s");
  }
  if (scene.max_impact_speed) {
    check_range(scene, "[run] max_impact_speed", *scene.max_impact_speed, 0.0,
                2.0 * SceneLimits::max_speed, "m/s");
  }
}

void check_step_count(const Scene& scene, double time_step) {
  std::ostringstream bound;
  bound << "at most " << SceneLimits::max_steps << " steps of dt = " << time_step << " s";
  const double steps = scene.end_time / time_step;
  if (!(steps <= SceneLimits::max_steps)) {
    std::ostringstream s;
    s << scene.source_path << ": [run] end_time = " << scene.end_time << " s with time_step = "
      << time_step << " s would need " << steps << " steps: expected " << bound.str()
      << " (raise time_step or lower end_time)";
    throw SceneError(s.str());
  }
  // Insertion events closer than a step would merge, and a batch would hold what several fell due.
  if (scene.insertion && scene.insertion->spec.every < time_step) {
    std::ostringstream expected;
    expected << "at least the time step, " << time_step << " s (events closer than a step would merge)";
    refuse(scene, "[insertion] every (or a poured_cone's 2 d of stream at outlet_speed)", scene.insertion->spec.every,
           expected.str());
  }
  // The run counts sampling intervals in steps too.
  const struct {
    const char* key;
    double seconds;
  } intervals[] = {{"[output] interval", scene.output_interval},
                   {"[output] observables_interval", scene.observables_interval}};
  for (const auto& interval : intervals) {
    if (!(interval.seconds / time_step <= SceneLimits::max_steps)) {
      refuse(scene, interval.key, interval.seconds, bound.str());
    }
  }
}

}  // namespace sandpile
