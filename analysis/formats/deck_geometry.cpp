#include "analysis/formats/deck_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <sstream>
#include <stdexcept>

#include "analysis/formats/particle_import.hpp"
#include "sim/physics/time_step.hpp"
#include "sim/scene/random_fill.hpp"

namespace sandpile {
namespace {

bool merge_into(PlateBox& a, const PlateBox& b) {
  // Facing either way, as sandpile's coplanar test (|n . n'| = 1): the first plate's side is kept.
  if (a.normal_axis != b.normal_axis || std::abs(a.level - b.level) > 1e-12) return false;
  const double tolerance = 1e-9 * std::max((a.hi - a.lo).norm(), (b.hi - b.lo).norm());
  for (int k = 0; k < 3; ++k) {
    if (k == a.normal_axis) continue;
    const int other = 3 - k - a.normal_axis;
    const bool same_span = std::abs(a.lo[other] - b.lo[other]) < tolerance && std::abs(a.hi[other] - b.hi[other]) < tolerance;
    const bool touching = std::abs(a.hi[k] - b.lo[k]) < tolerance || std::abs(b.hi[k] - a.lo[k]) < tolerance;
    if (same_span && touching) {
      a.lo[k] = std::min(a.lo[k], b.lo[k]);
      a.hi[k] = std::max(a.hi[k], b.hi[k]);
      return true;
    }
  }
  return false;
}

}  // namespace

std::string deck_number(double x) {
  std::ostringstream s;
  s.precision(10);
  s << x;
  return s.str();
}

DeckStart deck_start(const Scene& given) {
  Scene scene = given;
  load_imported_particles(scene);
  const std::vector<ParticleSpec> particles = initial_particles(scene);
  if (particles.empty()) throw std::runtime_error(scene.source_path + ": no particles to export");
  DeckStart start;
  start.time_step = choose_time_step(scene, particles).time_step;
  Frame& initial = start.spheres;
  initial.source = scene.source_path;
  start.smallest_diameter = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < particles.size(); ++k) {
    initial.id.push_back(std::int64_t(k) + 1);
    initial.position.push_back(particles[k].position);
    initial.velocity.push_back(particles[k].velocity);
    initial.angular_velocity.push_back(particles[k].angular_velocity);
    initial.radius.push_back(0.5 * particles[k].diameter);
    start.smallest_diameter = std::min(start.smallest_diameter, particles[k].diameter);
  }
  DumpBox& box = start.box;
  box = box_around(initial);
  for (const Wall& w : scene.walls) {
    box.lo = box.lo.cwiseMin(w.point);
    box.hi = box.hi.cwiseMax(w.point);
    if (w.shape == WallShape::rectangle) {
      box.lo = box.lo.cwiseMin(w.point + w.edge_a + w.edge_b);
      box.hi = box.hi.cwiseMax(w.point + w.edge_a + w.edge_b);
    }
  }
  return start;
}

int axis_of(const Vec3& v) {
  for (int k = 0; k < 3; ++k) {
    if (std::abs(std::abs(v[k]) - 1.0) < 1e-12) return k;
  }
  return -1;
}

PlateBox plate_box(const Wall& w) {
  const int n = axis_of(w.normal);
  if (n < 0 || axis_of(w.axis_a) < 0 || axis_of(w.axis_b) < 0) {
    throw std::runtime_error("wall \"" + w.name + "\": only axis-aligned rectangles can be written as plates of a LAMMPS or LIGGGHTS deck");
  }
  PlateBox b;
  b.normal_axis = n;
  b.sign = w.normal[n] > 0 ? 1.0 : -1.0;
  b.level = w.point[n];
  const Vec3 far = w.point + w.edge_a + w.edge_b;
  b.lo = w.point.cwiseMin(far);
  b.hi = w.point.cwiseMax(far);
  return b;
}

std::array<NamedPairing, 2> named_pairings(const Scene& scene) {
  return {{{"[contact.particle_particle]", &scene.particle_particle}, {"[contact.particle_wall]", &scene.particle_wall}}};
}

std::string damping_key(const Scene& scene, const NamedPairing& pairing) {
  const ContactCoefficients& c = *pairing.coefficients;
  const std::string given =
      c.restitution ? "restitution = " + deck_number(*c.restitution) + ", which is damping c = " : "damping = ";
  return scene.source_path + ": " + pairing.table + " " + given + deck_number(c.damping);
}

void refuse_what_decks_cannot_hold(const Scene& scene, const std::string& code) {
  // LIGGGHTS's fix insert/stream and LAMMPS's fix pour could; the decks do not write them yet.
  if (scene.insertion) {
    throw std::runtime_error(scene.source_path + ": an [insertion] (or a poured_cone's stream): spheres poured in "
                             "during the run cannot be written as a " + code + " deck so far");
  }
  for (const Wall& w : scene.walls) {
    if (!stands_at_start(w)) continue;
    // LIGGGHTS's mesh walls and LAMMPS's wall/gran/region could hold these; the decks do not write them yet.
    if (w.shape == WallShape::disc || w.shape == WallShape::cylinder) {
      throw std::runtime_error(scene.source_path + ": wall \"" + w.name + "\": a " + wall_shape_name(w.shape) +
                               "; only planes and rectangles can be written as " + code + " walls so far");
    }
    if (w.motion.moves()) {
      throw std::runtime_error(scene.source_path + ": wall \"" + w.name + "\": it moves; only still walls can be written as " +
                               code + " walls so far");
    }
    const bool plane = w.shape == WallShape::plane;
    const bool aligned = axis_of(w.normal) >= 0 && (plane || (axis_of(w.axis_a) >= 0 && axis_of(w.axis_b) >= 0));
    if (!aligned) {
      throw std::runtime_error(scene.source_path + ": wall \"" + w.name + "\": only axis-aligned " +
                               (plane ? "planes" : "rectangles") + " can be written as " + code + " walls");
    }
  }
}

std::vector<PlateBox> merged(std::vector<PlateBox> plates) {
  for (bool again = true; again;) {
    again = false;
    for (std::size_t i = 0; i < plates.size() && !again; ++i) {
      for (std::size_t j = i + 1; j < plates.size() && !again; ++j) {
        if (merge_into(plates[i], plates[j])) {
          plates.erase(plates.begin() + long(j));
          again = true;
        }
      }
    }
  }
  return plates;
}

std::vector<DeckPhase> deck_phases(const Scene& scene, double time_step) {
  std::set<double> cues;
  for (const Wall& w : scene.walls) {
    if (std::isfinite(w.removed_at) && stands_at_start(w) && w.removed_at < scene.end_time) cues.insert(w.removed_at);
  }
  std::vector<double> starts{0.0};
  starts.insert(starts.end(), cues.begin(), cues.end());
  const std::int64_t last = std::int64_t(std::ceil(scene.end_time / time_step - 1e-9));
  std::vector<DeckPhase> phases;
  for (std::size_t k = 0; k < starts.size(); ++k) {
    DeckPhase phase;
    phase.start = starts[k];
    std::vector<PlateBox> plates;
    for (std::size_t w = 0; w < scene.walls.size(); ++w) {
      const Wall& wall = scene.walls[w];
      if (wall.shape == WallShape::plane && k > 0 && wall.removed_at == phase.start) {
        phase.planes_removed.push_back(w);
      }
      if (wall.shape == WallShape::rectangle && wall.removed_at > phase.start) plates.push_back(plate_box(wall));
    }
    phase.plates = merged(plates);
    phase.run_upto = k + 1 < starts.size() ? std::llround(starts[k + 1] / time_step) : last;
    phases.push_back(phase);
  }
  return phases;
}

}  // namespace sandpile
