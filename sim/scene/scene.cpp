#include "sim/scene/scene.hpp"

#include <algorithm>

namespace sandpile {

double Scene::largest_diameter() const {
  double d = fill ? fill->diameter : 0.0;
  for (const ParticleSpec& p : particles) d = std::max(d, p.diameter);
  return d;
}

}  // namespace sandpile
