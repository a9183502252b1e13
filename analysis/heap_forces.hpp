#pragma once
// The paper's averaged force measures for the n spheres above the plate (docs/MODEL.md):
//   F_t = (1/n) sum_i |sum_j (F_ct + F_dt)_ij| / (m_i g)         dimensionless
//   M   = (1/n) sum_i sum_j mu_r |F_cn,ij| / I_i                   1/s^2, as printed
// and M also as a torque normalised by m_i g d_i. Wall contacts count as contacts.
#include "analysis/frame.hpp"

namespace sandpile {

struct HeapForces {
  double time = 0.0;
  std::size_t particles = 0;             // n
  double tangential_force = 0.0;         // F_t
  double rolling_torque = 0.0;           // M in 1/s^2
  double rolling_torque_normalised = 0.0;  // (1/n) sum_i sum_j mu_r F_cn / (m_i g d_i)
  double kinetic_energy = 0.0;           // J, of the n spheres, translation and rotation
};

// Needs the frame's contacts; throws std::invalid_argument when density or gravity is not positive.
HeapForces heap_forces(const Frame& frame, const PlateGeometry& plate, double density, double gravity);

}  // namespace sandpile
