#pragma once
// The time step: bounded by the Rayleigh time T_R = pi R sqrt(rho/G) / (0.1631 nu + 0.8766)
// and the Hertz contact duration t_c = 2.87 (m*^2 / (R* E*^2 v))^(1/5) at the largest expected
// impact speed v. "auto" takes a fraction of the smaller; an explicit step above the stability
// limit is refused (docs/MODEL.md, "Time step").
#include <string>
#include <vector>

#include "sim/scene/scene.hpp"

namespace sandpile {

double rayleigh_time(double radius, const Material& material);
double hertz_contact_duration(double reduced_mass, double reduced_radius, double effective_modulus,
                              double impact_speed);

struct TimeStepChoice {
  double time_step = 0.0;
  double rayleigh_time = 0.0;
  double contact_duration = 0.0;  // Hertz, two of the smallest spheres at impact_speed
  double impact_speed = 0.0;      // relative speed of two spheres, each at the largest speed
  double stability_limit = 0.0;
  std::string explanation;
};

// Verlet on the Hertz law is unstable above about 0.5 t_c for one contact; a sphere pressed by
// several neighbours is stiffer, so steps above min(T_R, t_c) / pi are refused.
constexpr double kStabilityFraction = 0.3183098861837907;  // 1 / pi

// Throws SceneError for an explicit step above the stability limit.
TimeStepChoice choose_time_step(const Scene& scene, const std::vector<ParticleSpec>& particles);

}  // namespace sandpile
