#pragma once
// Elastic-plastic spring-dashpot rolling resistance (EPSD, Ai, Chen, Rotter & Ooi, Powder Technol.
// 206 (2011) 269, model type C), the scene's alternative to the constant torque of
// rolling_friction.hpp ([contact] rolling_model = "epsd"). Per contact it keeps its own spring
// torque M_k (the rolling history), in the tangent plane:
//   M_k += -k_r dtheta_r,  dtheta_r = (w_i - w_j)_t dt,  k_r = 2.25 k_n mu_r^2,
//   |M_k| <= M_m = mu_r F_cn (full mobilisation: the constant-torque model's magnitude),
//   M_d = -eta_r 2 sqrt(I_r k_r) (w_i - w_j)_t while |M_k| < M_m, zero once fully mobilised,
// with mu_r the rolling-friction length (Ai's mu_r R_r), k_n = F_cn / d_n the secant Hertz
// stiffness (4/3) E* a, and I_r = 1 / (1/(I_i + m_i R_i^2) + 1/(I_j + m_j R_j^2)). The torque is on i; j gets -M.
// Ai's model resists rolling only: a sphere spinning about its contact normal feels nothing. Given
// a twist (rolling_model = "epsd_torsion", LIGGGHTS's torsionTorque on), the twisting rate loads
// a second spring, M_tw n, a signed size along n with the same k_r and dashpot; the cap M_m then
// holds for the whole torque, |M_k + M_tw n| <= M_m.
#include <cmath>

#include "sim/physics/contact/mindlin_tangential.hpp"
#include "sim/physics/vector.hpp"

namespace sandpile::epsd_rolling {

struct Parameters {
  double rolling_friction_length = 0.0;  // mu_r (m)
  double damping_ratio = 0.0;            // eta_r, of the critical 2 sqrt(I_r k_r)
};

struct ContactState {
  Vec3 normal;                  // unit, from i towards j
  Vec3 relative_spin;           // w_i - w_j (w_i for a wall)
  double normal_elastic_force;  // F_cn
  double normal_stiffness;      // k_n, N/m
  double rolling_inertia;       // I_r, kg m^2
};

// k_r = 2.25 k_n mu_r^2 (N m / rad).
inline double stiffness(const Parameters& p, double normal_stiffness) {
  return 2.25 * normal_stiffness * p.rolling_friction_length * p.rolling_friction_length;
}

// I_r of a pair; for a wall pass the wall's term as infinite mass (i.e. call with one body only).
inline double rolling_inertia(double inertia_i, double mass_i, double radius_i, double inertia_j, double mass_j,
                              double radius_j) {
  const double a = inertia_i + mass_i * radius_i * radius_i, b = inertia_j + mass_j * radius_j * radius_j;
  return a * b / (a + b);
}
inline double rolling_inertia(double inertia, double mass, double radius) { return inertia + mass * radius * radius; }

// Energy in the rolling spring: |M_k|^2 / (2 k_r), with |M_k| of both springs under torsion.
inline double stored_energy(double rolling_stiffness, double spring_torque) {
  return rolling_stiffness > 0.0 ? 0.5 * spring_torque * spring_torque / rolling_stiffness : 0.0;
}

// Advances the contact's spring torque (and its twisting spring, where `twist` is given: the
// contacts of an "epsd_torsion" scene) by one step and returns the rolling torque on i.
inline Vec3 torque(const Parameters& p, const ContactState& c, double time_step, Vec3& spring_torque,
                   double* twist = nullptr) {
  // The spring turns with the contact, keeping its size (as the tangential history does).
  mindlin::rotate_into_tangent_plane(spring_torque, c.normal);
  const double twist_rate = c.relative_spin.dot(c.normal);
  const Vec3 rolling_spin = c.relative_spin - twist_rate * c.normal;
  const double k = stiffness(p, c.normal_stiffness);
  spring_torque -= k * time_step * rolling_spin;
  const bool torsion = twist != nullptr;
  if (torsion) *twist -= k * time_step * twist_rate;
  const double twisting = torsion ? *twist : 0.0;
  const double limit = p.rolling_friction_length * c.normal_elastic_force;  // M_m
  const double size = std::sqrt(spring_torque.squaredNorm() + twisting * twisting);
  if (size >= limit) {
    // Fully mobilised: the torque is the constant-torque model's, and the dashpot is off.
    if (size > 0.0) {
      spring_torque *= limit / size;
      if (torsion) *twist *= limit / size;
    }
    return torsion ? Vec3(spring_torque + *twist * c.normal) : spring_torque;
  }
  const double dashpot = p.damping_ratio * 2.0 * std::sqrt(c.rolling_inertia * k);
  if (!torsion) return spring_torque - dashpot * rolling_spin;
  return spring_torque + *twist * c.normal - dashpot * c.relative_spin;
}

}  // namespace sandpile::epsd_rolling
