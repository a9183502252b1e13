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

// eta_r of the EPSD rolling model when a scene does not give [contact] rolling_damping: well below
// critical, it still shrinks the elastic rolling oscillation about 7-fold per period
// (log decrement 2 pi eta / sqrt(1 - eta^2) = 1.98).
inline constexpr double kDefaultRollingDampingRatio = 0.3;

struct ContactCoefficients {
  double sliding_friction = 0.0;  // mu_s, dimensionless
  double rolling_friction = 0.0;  // mu_r, a length in metres
  double damping = 0.0;           // c = c_n = c_t, dimensionless
  std::optional<double> restitution;  // the e that damping was computed from, when the scene gave e
  // [contact] tangential_model = "linear": a linear spring with Mindlin's initial stiffness.
  bool linear_tangential = false;
  // [contact] rolling_model = "epsd": Ai et al.'s elastic-plastic spring-dashpot rolling torque
  // (epsd_rolling.hpp) instead of the constant torque, with this damping ratio eta_r.
  bool epsd_rolling = false;
  bool rolling_torsion = false;  // "epsd_torsion": its spring resists the twist about the normal too
  double rolling_damping_ratio = 0.0;
};

}  // namespace sandpile
