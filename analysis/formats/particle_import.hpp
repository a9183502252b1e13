#pragma once
// Reads the file of `[particles] from = "..."` into the scene's listed particles: a LIGGGHTS or
// LAMMPS dump frame (plain or .gz) or a LAMMPS data file. It lives here, not in sim/, so the dump
// and data-file readers the analysis uses are the only ones (sim/ never depends on analysis/).
#include "analysis/frame.hpp"
#include "sim/scene/scene.hpp"

namespace sandpile {

// Appends the imported spheres (positions, velocities, spins, diameters) to scene.particles, in
// id order, sets the neighbour skin from the largest diameter and clears scene.particles_from.
// Does nothing without an import. Throws SceneError naming the scene, the file and the problem.
void load_imported_particles(Scene& scene);

// The frame the import takes from a file (exposed for tests and `sandpile export`).
Frame read_initial_state(const ParticleImport& import);

}  // namespace sandpile
