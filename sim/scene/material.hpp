#pragma once
// Material of the spheres (walls are of the same material, docs/MODEL.md) and the per-pairing
// contact coefficients as a scene states them.
#include <optional>

namespace sandpile {

struct Material {
  double density = 0.0;          // kg/m^3
  double youngs_modulus = 0.0;   // Pa
  double poisson_ratio = 0.0;    // dimensionless, in (-1, 0.5]

  double shear_modulus() const { return youngs_modulus / (2.0 * (1.0 + poisson_ratio)); }
  // E* = E / (2 (1 - nu^2)) for two bodies of the same material.
  double effective_modulus() const {
    return youngs_modulus / (2.0 * (1.0 - poisson_ratio * poisson_ratio));
  }
};

struct ContactCoefficients {
  double sliding_friction = 0.0;  // mu_s, dimensionless
  double rolling_friction = 0.0;  // mu_r, a length in metres
  double damping = 0.0;           // c = c_n = c_t, dimensionless
  std::optional<double> restitution;  // the e that damping was computed from, when the scene gave e
  // [contact] tangential_model = "linear": a linear spring with Mindlin's initial stiffness.
  bool linear_tangential = false;
};

}  // namespace sandpile
