#pragma once
// The lab's lifted-cylinder test (the most common calibration test of a material's angle of
// repose): a tube of inner diameter D stands on the base, is filled, and once the fill has
// settled it is lifted at a set speed; the material slumps into a heap round the tube's axis.
// Every size in units of d. The base is a floor without edge, or a disc of base_diameter with a
// sink below it for what falls off.
#include <optional>

#include "sim/scene/scene.hpp"

namespace sandpile {

struct LiftedCylinder {
  // Required by the scene (no default): the tube and its lift.
  double diameter = 0.0;        // d, the tube's inner diameter
  double height = 0.0;          // d, the tube's length (the fill region reaches its top)
  double lift_at = 0.0;         // s, when the lift starts (the fill has settled)
  double lift_speed = 0.0;      // m/s
  double lift_height = 0.0;     // d the tube rises before it is taken away
  // Optional.
  double lift_ramp = 0.02;      // s from rest to the lift speed
  double fill_clearance = 0.5;  // d above the base where the fill starts
  std::optional<double> base_diameter;  // d; empty: a floor without edge
};

// When the tube has finished rising and is taken away (s).
double lift_ends_at(const LiftedCylinder& test, double diameter);

// Adds the base, the tube and its motion, the fill region inside the tube and the heap's base to
// `scene`, for spheres of diameter d.
void build_lifted_cylinder(const LiftedCylinder& test, double diameter, Scene& scene);

}  // namespace sandpile
