#pragma once
// What the LAMMPS and LIGGGHTS decks of a scene share (analysis/formats/lammps_deck.hpp,
// analysis/formats/liggghts_deck.hpp): its walls as axis-aligned planes and plates, and the phases of a
// run between the cues at which walls (the gates) are removed. Neither code removes a wall
// mid-run, so a deck runs phase by phase and re-creates the plates at each cue.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "analysis/frame.hpp"
#include "analysis/formats/liggghts_writer.hpp"
#include "sim/scene/scene.hpp"

namespace sandpile {

// A scene's initial spheres as a deck's data file holds them (ids from 1, as both codes number
// atoms), a box around them and every wall, the smallest diameter (the contact coefficients are
// those of two of the smallest spheres) and the time step sandpile would run them at.
struct DeckStart {
  Frame spheres;
  DumpBox box;
  double smallest_diameter = 0.0;
  double time_step = 0.0;
};

// Loads imported particles first; throws std::runtime_error when the scene has no sphere.
DeckStart deck_start(const Scene& scene);

// A number as the decks write it: 10 significant digits.
std::string deck_number(double x);

// "x", "y", "z" by axis index, as the codes name planes (xplane, ...).
inline constexpr const char* kDeckAxis[3] = {"x", "y", "z"};

// The axis a unit vector lies along (0, 1, 2), or -1 when it is not axis-aligned.
int axis_of(const Vec3& v);

// A rectangle as an axis-aligned box [lo, hi] in the plane's two axes, at `level` along `normal_axis`.
struct PlateBox {
  int normal_axis = 2;
  double sign = 1.0;  // +1: the face looks along +axis
  double level = 0.0;
  Vec3 lo = Vec3::Zero(), hi = Vec3::Zero();  // the normal axis component is unused
};

// Throws std::runtime_error naming the wall when it is not an axis-aligned rectangle.
PlateBox plate_box(const Wall& w);

// The scene's two pairings and the table each is read from, for refusals that name the key.
struct NamedPairing {
  const char* table;  // "[contact.particle_particle]" or "[contact.particle_wall]"
  const ContactCoefficients* coefficients;
};
std::array<NamedPairing, 2> named_pairings(const Scene& scene);
// "FILE: [table] damping = c", or "... restitution = e, which is damping c = c" where the scene
// gave e: the key a pairing's damping came from.
std::string damping_key(const Scene& scene, const NamedPairing& pairing);

// Throws std::runtime_error, naming the scene file (and the wall), for what the decks cannot write:
// an [insertion]; a wall standing at the start that is a disc or cylinder, moves, or is a plane or
// rectangle that is not axis-aligned. `code` names the deck.
void refuse_what_decks_cannot_hold(const Scene& scene, const std::string& code);

// Two coplanar plates that share a whole edge are one plate while both exist (the seam is not an
// edge, as in sandpile: sim/physics/wall.hpp); merged() joins every such pair.
std::vector<PlateBox> merged(std::vector<PlateBox> plates);

// Whether a wall stands when the run starts: one removed at t <= 0 is never written.
inline bool stands_at_start(const Wall& w) { return w.removed_at > 0.0; }

// One stretch of a run between cues: from `start` (s) the planes removed at it are gone and
// `plates` (merged) stand; it runs up to step `run_upto`.
struct DeckPhase {
  double start = 0.0;
  std::vector<std::size_t> planes_removed;  // indices into scene.walls
  std::vector<PlateBox> plates;
  std::int64_t run_upto = 0;
};

// The phases of the scene's run at `time_step`: the first from t = 0, one more from each cue
// after it and before the end time; the last runs up to the step of scene.end_time.
std::vector<DeckPhase> deck_phases(const Scene& scene, double time_step);

}  // namespace sandpile
