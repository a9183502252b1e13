#pragma once
// Everything the contact law needs about one kind of pairing (particle-particle or
// particle-wall), computed once per scene so the inner loop only multiplies (docs/MODEL.md).
#include "sim/scene/material.hpp"

namespace sandpile {

struct ContactParameters {
  double effective_modulus = 0.0;        // E*
  double sliding_friction = 0.0;         // mu_s
  double rolling_friction_length = 0.0;  // mu_r (m)
  double damping = 0.0;                  // c_n = c_t
  double rolling_damping_ratio = 0.0;    // eta_r of the EPSD rolling model
  // d_tmax / d_n = mu_s (2 - nu) / (2 (1 - nu)): full sliding starts at d_t = ratio * overlap.
  double sliding_onset_ratio = 0.0;

  static ContactParameters from(const Material& material, const ContactCoefficients& coefficients) {
    ContactParameters p;
    const double nu = material.poisson_ratio;
    p.effective_modulus = material.effective_modulus();
    p.sliding_friction = coefficients.sliding_friction;
    p.rolling_friction_length = coefficients.rolling_friction;
    p.damping = coefficients.damping;
    p.rolling_damping_ratio = coefficients.rolling_damping_ratio;
    p.sliding_onset_ratio = coefficients.sliding_friction * (2.0 - nu) / (2.0 * (1.0 - nu));
    return p;
  }
};

}  // namespace sandpile
