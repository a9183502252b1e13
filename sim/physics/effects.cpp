#include "sim/physics/effects.hpp"

namespace sandpile {
namespace {

std::string describe_contact(const ContactEffects& e) {
  std::string s = "hertz";
  if (e.damping) s += ", normal-damping";
  if (e.tangential) s += e.linear_tangential ? ", tangential-history (linear spring)" : ", tangential-history";
  if (e.tangential && e.damping) s += ", tangential-damping";
  if (e.rolling) {
    s += !e.epsd_rolling ? ", rolling-friction"
                         : (e.rolling_torsion ? ", rolling-friction (EPSD spring, with twisting)" : ", rolling-friction (EPSD spring)");
  }
  return s;
}

}  // namespace

std::string Effects::describe() const {
  std::string s;
  if (particle_particle == particle_wall) {
    s = describe_contact(particle_particle) + ", ";
  } else {
    s = "particle-particle: " + describe_contact(particle_particle) +
        "; particle-wall: " + describe_contact(particle_wall) + "; ";
  }
  if (gravity) s += "gravity, ";
  return s + "walls=" + std::to_string(wall_count);
}

}  // namespace sandpile
