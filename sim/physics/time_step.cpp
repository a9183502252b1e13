#include "sim/physics/time_step.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>

#include "sim/scene/scene_error.hpp"

namespace sandpile {

double rayleigh_time(double radius, const Material& m) {
  return std::numbers::pi * radius * std::sqrt(m.density / m.shear_modulus()) /
         (0.1631 * m.poisson_ratio + 0.8766);
}

double hertz_contact_duration(double reduced_mass, double reduced_radius, double effective_modulus,
                              double impact_speed) {
  if (impact_speed <= 0.0) return std::numeric_limits<double>::infinity();
  return 2.87 * std::pow(reduced_mass * reduced_mass /
                             (reduced_radius * effective_modulus * effective_modulus * impact_speed),
                         0.2);
}

namespace {

// The largest speed a sphere can reach: its initial speed plus a free fall over the scene's
// whole extent along gravity (particles, walls, fill region and insertion region).
double largest_speed(const Scene& scene, const std::vector<ParticleSpec>& particles) {
  double fastest = 0.0, lo = std::numeric_limits<double>::infinity(), hi = -lo;
  const double g = scene.gravity.norm();
  const Vec3 down = g > 0.0 ? Vec3(scene.gravity / g) : Vec3::Zero();
  auto extend = [&](const Vec3& x) {
    lo = std::min(lo, x.dot(down));
    hi = std::max(hi, x.dot(down));
  };
  for (const ParticleSpec& p : particles) {
    fastest = std::max(fastest, p.velocity.norm());
    extend(p.position);
  }
  for (const Wall& w : scene.walls) {
    // A moving wall strikes at its own surface speed too (a disc's or cylinder's rim spins fastest).
    fastest = std::max(fastest, w.motion.velocity.norm() + std::abs(w.motion.spin) * w.radius);
    extend(w.point);
    if (w.shape == WallShape::rectangle) extend(w.point + w.edge_a + w.edge_b);
    if (w.shape == WallShape::cylinder) extend(w.point + w.length * w.normal);
  }
  if (scene.insertion) {
    // Spheres poured in arrive at the stream's speed, anywhere in its region.
    fastest = std::max(fastest, scene.insertion->spec.velocity.norm());
    const Vec3 lo = scene.insertion->spec.region.lower_corner(), hi = scene.insertion->spec.region.upper_corner();
    for (int corner = 0; corner < 8; ++corner) {
      extend(Vec3(corner & 1 ? hi.x() : lo.x(), corner & 2 ? hi.y() : lo.y(), corner & 4 ? hi.z() : lo.z()));
    }
  }
  const double drop = hi > lo ? hi - lo : 0.0;
  return std::sqrt(fastest * fastest + 2.0 * g * drop);
}

}  // namespace

TimeStepChoice choose_time_step(const Scene& scene, const std::vector<ParticleSpec>& particles) {
  TimeStepChoice choice;
  double smallest = std::numeric_limits<double>::infinity();
  for (const ParticleSpec& p : particles) smallest = std::min(smallest, p.diameter);
  // The stream's spheres are drawn before the run (its plan): the smallest of them counts too.
  if (scene.insertion) {
    for (double d : scene.insertion->plan.diameters) smallest = std::min(smallest, d);
  }
  if (!std::isfinite(smallest)) smallest = scene.largest_diameter();
  const double radius = 0.5 * smallest;
  const double mass = scene.material.density * std::numbers::pi * smallest * smallest * smallest / 6.0;

  choice.rayleigh_time = rayleigh_time(radius, scene.material);
  choice.impact_speed =
      scene.max_impact_speed ? *scene.max_impact_speed : 2.0 * largest_speed(scene, particles);
  choice.contact_duration = hertz_contact_duration(0.5 * mass, 0.5 * radius,
                                                   scene.material.effective_modulus(),
                                                   choice.impact_speed);
  const double bound = std::min(choice.rayleigh_time, choice.contact_duration);
  choice.stability_limit = kStabilityFraction * bound;
  const char* bounded_by = choice.rayleigh_time <= choice.contact_duration
                               ? "the Rayleigh time"
                               : "the Hertz contact duration";

  std::ostringstream why;
  why.precision(4);
  why << "T_R = " << choice.rayleigh_time << " s, t_c = " << choice.contact_duration
      << " s at an impact speed of " << choice.impact_speed << " m/s; ";
  if (scene.time_step) {
    choice.time_step = *scene.time_step;
    if (choice.time_step > choice.stability_limit) {
      std::ostringstream error;
      error << scene.source_path << ": [run] time_step = " << choice.time_step
            << " s cannot be stable: " << why.str() << "the limit is min(T_R, t_c)/pi = "
            << choice.stability_limit << " s (set time_step = \"auto\" or a smaller value)";
      throw SceneError(error.str());
    }
    why << "dt set by the scene (" << choice.time_step / bound << " of " << bounded_by << ")";
  } else {
    choice.time_step = scene.time_step_fraction * bound;
    why << "dt = " << scene.time_step_fraction << " x " << bounded_by;
  }
  choice.explanation = why.str();
  return choice;
}

}  // namespace sandpile
