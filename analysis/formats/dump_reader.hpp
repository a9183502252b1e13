#pragma once
// LIGGGHTS / LAMMPS `dump custom` text files: ITEM: TIMESTEP, NUMBER OF ATOMS, BOX BOUNDS and
// ATOMS blocks, one or many frames per file, columns in any order. Needs id, x, y, z and radius;
// uses vx vy vz and omegax omegay omegaz when present. A malformed file is an error naming the
// file, the line and the problem.
#include <filesystem>
#include <vector>

#include "analysis/frame.hpp"

namespace sandpile {

std::vector<Frame> read_dump_frames(const std::filesystem::path& file);

}  // namespace sandpile
