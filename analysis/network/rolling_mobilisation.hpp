#pragma once
// How close each pair contact's rolling resistance is to its bound: m_r = |M| / (mu_r |F_n|), with
// |M| the larger of the rolling torques on its two spheres and mu_r the particle-particle rolling
// friction length. |F_n| includes damping where the law bounds by the elastic part: in a moving
// contact m_r can pass 1 (at rest the two agree).
// The paper's constant-torque model is at its bound (m_r = 1) whenever the sphere turns and 0 when
// it does not; an elastic-plastic spring-dashpot (EPSD) model takes any value up to 1. Only inputs
// that store the rolling torque (run.h5) can give it: the command leaves it out for dumps.
#include "analysis/network/friction_mobilisation.hpp"

namespace sandpile {

struct RollingMobilisation {
  double rolling_friction = 0.0;  // mu_r, m
  double tolerance = 1e-3;
  std::size_t contacts = 0;  // pair contacts with |F_n| > 0
  std::size_t at_limit = 0;  // m_r >= 1 - tolerance: rolling
  double at_limit_share = 0.0;
  double mean = 0.0;
  std::vector<MobilisationBin> bins;  // equal bins over [0, 1), then [1, inf)
};

// Throws std::invalid_argument unless rolling_friction > 0, tolerance in [0, 1) and bins > 0.
RollingMobilisation rolling_mobilisation(const NetworkContactList& list, double rolling_friction, double tolerance = 1e-3,
                                         int bins = 20);

}  // namespace sandpile
