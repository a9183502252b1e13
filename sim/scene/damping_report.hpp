#pragma once
// The damping coefficient c each pairing runs with, and the restitution e it came from where the
// scene gave e instead of c: printed at the start of a run so the c in use is never a guess.
#include <sstream>
#include <string>

#include "sim/scene/scene.hpp"

namespace sandpile {

inline std::string describe_damping(const Scene& scene) {
  std::ostringstream s;
  s.precision(6);
  auto one = [&](const char* pairing, const ContactCoefficients& c) {
    s << pairing << " c = " << c.damping;
    if (c.restitution) s << " (from restitution e = " << *c.restitution << ")";
  };
  one("particle-particle", scene.particle_particle);
  s << ", ";
  one("particle-wall", scene.particle_wall);
  return s.str();
}

}  // namespace sandpile
