#pragma once
// A LAMMPS input deck of a scene (`sandpile export --lammps-input`): pair_style granular with
// hertz/material, Tsuji damping at our c, Mindlin tangential and the sds rolling model, walls and
// plates as wall/gran fixes, gates removed on cue, dumps our readers take. Every model difference
// that remains is listed in `differences` (and in docs/MODEL.md). Tested with LAMMPS 29 Sep 2021.
#include <filesystem>
#include <string>
#include <vector>

#include "sim/scene/scene.hpp"

namespace sandpile {

struct LammpsDeck {
  std::filesystem::path input;  // in.sandpile
  std::filesystem::path data;   // data.initial.lammps: the scene's initial spheres (ids + 1)
  std::vector<std::string> differences;
};

// LAMMPS's Tsuji fit alpha(e) = 1.2728 - 4.2783 e + ... + 4.8218 e^6 (its damping eta_n =
// alpha sqrt(m* k_n), k_n = 4/3 E* a), and the e at which it equals alpha, by bisection
// (alpha(e) falls monotonically on [0, 1]).
double lammps_tsuji_alpha(double restitution);
double lammps_tsuji_restitution_for(double alpha);

// Throws std::runtime_error, naming the scene file and key, for what the deck cannot express (a
// damping beyond LAMMPS's Tsuji range, a wall that is not axis-aligned).
void check_lammps_deck(const Scene& scene);
// Writes the deck and its data file into `dir`, once check_lammps_deck has passed (it throws
// before any file is written).
LammpsDeck write_lammps_deck(const Scene& scene, const std::filesystem::path& dir);

}  // namespace sandpile
