#pragma once
// LAMMPS data files of atom_style sphere (read_data / write_data): the Atoms section
// "id type diameter density x y z" and the Velocities section "id vx vy vz omegax omegay omegaz".
// Written by `sandpile export`, read as an initial state by `[particles] from = "..."`.
#include <filesystem>
#include <ostream>
#include <string>

#include "analysis/frame.hpp"
#include "analysis/formats/liggghts_writer.hpp"

namespace sandpile {

// Every sphere is of type 1 and gets `density` (kg/m^3); the header declares `atom_types` types
// (LIGGGHTS gives its walls a type of their own). `title` is the file's first line.
void write_lammps_data(std::ostream& out, const Frame& frame, double density, const DumpBox& box,
                       const std::string& title, int atom_types = 1);

// Reads positions, radii (diameter / 2), velocities and spins (zero without a Velocities
// section). Throws std::runtime_error naming the file, the line and what was expected.
Frame read_lammps_data(const std::filesystem::path& file);

// True when the file starts like a LAMMPS data file (a title line, then a header with
// "atoms"), as opposed to a dump (its first line is "ITEM: TIMESTEP").
bool looks_like_lammps_data(const std::filesystem::path& file);

}  // namespace sandpile
