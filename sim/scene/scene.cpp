#include "sim/scene/scene.hpp"

#include <algorithm>

namespace sandpile {

double Scene::largest_diameter() const {
  double d = 0.0;
  if (fill) d = fill->size_distribution ? truncation(*fill->size_distribution).max : fill->diameter;
  for (const ParticleSpec& p : particles) d = std::max(d, p.diameter);
  if (insertion) {
    const InsertionSpec& s = insertion->spec;
    d = std::max(d, s.size_distribution ? truncation(*s.size_distribution).max : s.diameter);
  }
  return d;
}

}  // namespace sandpile
