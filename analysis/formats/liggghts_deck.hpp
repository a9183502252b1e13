#pragma once
// A LIGGGHTS input deck of a scene (`sandpile export --liggghts-input`): pair_style gran with
// hertz, tangential history, rolling_friction cdt and limitForce on; coefficientRestitution
// mapped from our damping c; plane walls as primitives, plates as STL meshes re-created at each
// cue (the gates), the sink as a fix massflow/mesh that deletes what crosses it; particle and
// contact dumps our readers take. Every model difference that remains is listed in
// `differences` (and in docs/MODEL.md). Tested with LIGGGHTS 3.8.0 (Debian's `liggghts`).
#include <filesystem>
#include <string>
#include <vector>

#include "sim/scene/scene.hpp"

namespace sandpile {

struct LiggghtsDeck {
  std::filesystem::path input;                // in.liggghts
  std::filesystem::path data;                 // data.initial.liggghts: the initial spheres (ids + 1), type 1
  std::vector<std::filesystem::path> meshes;  // the plates' and the sink's STL files
  std::vector<std::string> differences;
};

// LIGGGHTS 3.8's hertz damping is ours with c = sqrt(10/9) |beta(e)|, beta(e) = ln e / sqrt(ln^2 e
// + pi^2) (docs/MODEL.md, "Relation to LIGGGHTS's coefficientRestitution"): the e for a c. LIGGGHTS
// takes e > 0.05 only, so c must be below the c of e = 0.05 (throws std::runtime_error beyond).
double liggghts_restitution_for(double damping);

// Throws std::runtime_error, naming the scene file and its key, for what LIGGGHTS cannot take (a
// wall that is not axis-aligned, a damping beyond its coefficientRestitution, a Poisson ratio
// outside [0, 0.5], a rolling model other than the constant torque).
void check_liggghts_deck(const Scene& scene);
// Writes the deck, its data file and its meshes into `dir`, once check_liggghts_deck has passed (it
// throws before any file is written).
LiggghtsDeck write_liggghts_deck(const Scene& scene, const std::filesystem::path& dir);

}  // namespace sandpile
