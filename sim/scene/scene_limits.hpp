#pragma once
// Bounds on the scene's values beyond which double precision or the step counter breaks (a gravity
// of 1e300, a diameter of 1e-200, 1e30 steps): refused with the file and key, before anything runs.
#include <cstdint>

#include "sim/scene/scene.hpp"

namespace sandpile {

// The bounds, in SI units, and why. Generous for granular physics; what they exclude would give
// inf or NaN (or a silently frozen clock) within a few steps.
struct SceneLimits {
  static constexpr double max_gravity = 1e4;           // m/s^2, about 1000 g
  static constexpr double min_diameter = 1e-6;         // m: below it m and I (d^3, d^5) leave double range with E
  static constexpr double max_diameter = 1e2;          // m
  static constexpr double min_density = 1.0;           // kg/m^3
  static constexpr double max_density = 1e5;           // kg/m^3
  static constexpr double min_youngs_modulus = 1e2;    // Pa
  static constexpr double max_youngs_modulus = 1e13;   // Pa
  static constexpr double max_speed = 1e4;             // m/s, translation or spin times radius
  static constexpr double max_coordinate = 1e6;        // m, any position or wall point
  // 1e11 steps is about a day at 1e6 steps/s for one sphere; beyond it time += dt also starts
  // to lose the step in rounding (dt ~ 1e-11 t).
  static constexpr double max_steps = 1e11;
};

// Throws SceneError naming the file and the key of the first value out of its bound.
void check_scene_limits(const Scene& scene);

// The run's step count, end_time / time_step, and every sampling interval in steps must fit the
// step counter with margin; throws SceneError naming [run] end_time / time_step otherwise.
void check_step_count(const Scene& scene, double time_step);

}  // namespace sandpile
