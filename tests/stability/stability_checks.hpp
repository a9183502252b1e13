#pragma once
// What every hard case checks after each step: a finite state, no energy gain beyond a stated
// tolerance, and no sphere centre through a plane wall.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "sim/observables.hpp"
#include "sim/simulation.hpp"

namespace sandpile::testing {

struct StepChecks {
  double energy_tolerance;  // relative gain in mechanical energy allowed (the integrator's error)
  double initial_energy = 0.0;
  double reference_energy = 0.0;  // the scale gains are measured against (|E| can be ~0)
  double largest_gain = 0.0;
  std::string failure;

  StepChecks(const Simulation& sim, double tolerance, double energy_scale = 0.0) : energy_tolerance(tolerance) {
    const Observables o = observe(sim);
    initial_energy = o.mechanical_energy();
    reference_energy = energy_scale > 0.0 ? energy_scale : std::abs(initial_energy);
  }

  // False (with `failure` set) once something is wrong.
  bool after_step(const Simulation& sim) {
    const ParticleArrays& p = sim.particles();
    for (std::size_t i = 0; i < p.size(); ++i) {
      if (!p.position[i].allFinite() || !p.velocity[i].allFinite() || !p.angular_velocity[i].allFinite() ||
          !p.force[i].allFinite() || !p.torque[i].allFinite()) {
        failure = "non-finite state of particle id " + std::to_string(p.id[i]) + " at step " + std::to_string(sim.step());
        return false;
      }
      for (const Wall& w : sim.walls()) {
        if (w.shape == WallShape::plane && is_active(w, sim.time()) &&
            (p.position[i] - w.point).dot(w.normal) <= 0.0) {
          failure = "particle id " + std::to_string(p.id[i]) + " went through wall " + w.name;
          return false;
        }
      }
    }
    const double gain = (observe(sim).mechanical_energy() - initial_energy) / reference_energy;
    largest_gain = std::max(largest_gain, gain);
    if (gain > energy_tolerance) {
      failure = "energy rose by " + std::to_string(gain) + " of the reference at step " + std::to_string(sim.step());
      return false;
    }
    return true;
  }
};

// Runs `steps` steps with the checks; stops at the first failure.
inline ::testing::AssertionResult run_checked(Simulation& sim, std::uint64_t steps, StepChecks& checks) {
  for (std::uint64_t k = 0; k < steps; ++k) {
    sim.advance();
    if (!checks.after_step(sim)) return ::testing::AssertionFailure() << checks.failure;
  }
  return ::testing::AssertionSuccess();
}

// Hertz: the largest overlap of an undamped impact at relative speed v, from energy balance
// (1/2) m* v^2 = (8/15) E* sqrt(R*) d^(5/2).
inline double hertz_max_overlap(double reduced_mass, double effective_modulus, double reduced_radius, double v) {
  return std::pow(15.0 * reduced_mass * v * v / (16.0 * effective_modulus * std::sqrt(reduced_radius)), 0.4);
}

// Velocity Verlet's energy error within a contact, relative: about (omega dt)^2 / 4 at the contact's
// stiffest, omega = sqrt(k / m*) with k = 2 E* sqrt(R* d_max) the Hertz stiffness at the deepest overlap.
inline double verlet_energy_error(double reduced_mass, double effective_modulus, double reduced_radius,
                                  double max_overlap, double time_step) {
  const double omega = std::sqrt(2.0 * effective_modulus * std::sqrt(reduced_radius * max_overlap) / reduced_mass);
  return 0.25 * omega * omega * time_step * time_step;
}

}  // namespace sandpile::testing
