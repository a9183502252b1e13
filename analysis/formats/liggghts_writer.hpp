#pragma once
// Frames written as LIGGGHTS files that LPP/pizza, OVITO and the LIGGGHTS ParaView readers open,
// in the column layout of tests/data/liggghts (and read back by dump_reader/contact_dump_reader):
//   particles: dump custom   id type x y z vx vy vz omegax omegay omegaz radius
//   pairs:     dump local of compute pair/gran/local pos id force_normal force_tangential
//   walls:     dump local of compute wall/gran/local pos id force_normal force_tangential
// Forces are those on the first particle (id1); for walls x2 y2 z2 is the contact point.
#include <ostream>
#include <string>
#include <vector>

#include "analysis/frame.hpp"

namespace sandpile {

// The compute keywords these files are written with: give them to --liggghts-contacts and
// --liggghts-wall-contacts to read the files back.
inline const std::vector<std::string> kExportedContactKeywords{"pos", "id", "force_normal", "force_tangential"};

// An axis-aligned box as LIGGGHTS writes it: lo, hi per axis.
struct DumpBox {
  Vec3 lo = Vec3::Zero(), hi = Vec3::Zero();
};
// The particles' extent, each padded by its radius (a box a dump reader can show).
DumpBox box_around(const Frame& frame);

void write_liggghts_particles(std::ostream& out, const Frame& frame, const DumpBox& box);
void write_liggghts_pair_contacts(std::ostream& out, const Frame& frame, const DumpBox& box);
void write_liggghts_wall_contacts(std::ostream& out, const Frame& frame, const DumpBox& box);

}  // namespace sandpile
