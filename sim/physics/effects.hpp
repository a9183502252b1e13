#pragma once
// Which physical effects a scene calls for. Decided once from the coefficients: an effect
// whose coefficient is zero is not compiled into the loop that runs and stores nothing.
#include <string>

#include "sim/scene/material.hpp"

namespace sandpile {

struct ContactEffects {
  bool damping = false;     // normal damping, and tangential damping where tangential is on
  bool tangential = false;  // Mindlin tangential force with per-contact history
  bool rolling = false;     // rolling-friction torque
  bool linear_tangential = false;  // the tangential spring is linear_tangential.hpp, not Mindlin's
  bool epsd_rolling = false;       // the rolling torque is epsd_rolling.hpp's spring, with history
  bool rolling_torsion = false;    // and that spring resists twisting too

  static ContactEffects from(const ContactCoefficients& c) {
    const bool epsd = c.rolling_friction > 0.0 && c.epsd_rolling;
    return {c.damping > 0.0, c.sliding_friction > 0.0, c.rolling_friction > 0.0,
            c.sliding_friction > 0.0 && c.linear_tangential, epsd, epsd && c.rolling_torsion};
  }
  // The constant torque of rolling_friction.hpp, applied in the kicks.
  bool constant_rolling() const { return rolling && !epsd_rolling; }
  bool operator==(const ContactEffects&) const = default;
};

struct Effects {
  ContactEffects particle_particle;
  ContactEffects particle_wall;
  bool gravity = false;
  int wall_count = 0;

  // e.g. "hertz, normal-damping, tangential-history, tangential-damping, rolling-friction,
  // gravity, walls=9"; pairing-specific differences are spelled out.
  std::string describe() const;
};

}  // namespace sandpile
