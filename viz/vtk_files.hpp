#pragma once
// VTK XML PolyData files for ParaView, written with VTK's own writers (binary, zlib-compressed):
// particles as points with their fields, the force network as lines with forces as cell data,
// and walls as polygons. A .pvd collection (a plain index of those files, which VTK itself has no
// writer for) lets ParaView play a run as a time series.
#include <filesystem>
#include <string>
#include <vector>

#include "analysis/force_network.hpp"
#include "analysis/frame.hpp"
#include "sim/physics/wall.hpp"

namespace sandpile {

// Point data: radius, id, velocity, angular_velocity, speed, force (sum over the frame's contacts
// when it has them, else zero) and contact_count.
void write_particles_vtp(const Frame& frame, const std::filesystem::path& file);
// One line per stick; cell data normal_force, tangential_force, rolling_resistance, to_wall.
void write_network_vtp(const ForceNetwork& network, const std::filesystem::path& file);
// The walls present at `time`: rectangles as quads, planes as squares of side `plane_size` (m)
// centred on the closest point to `centre`.
void write_walls_vtp(const std::vector<Wall>& walls, double time, const Vec3& centre, double plane_size,
                     const std::filesystem::path& file);

// A force chain (analysis/network/force_chains.hpp) as a polyline through its particles' centres;
// cell data length (particles), mean_major_stress (Pa) and closed (a loop: the line returns to its start).
struct ChainPolyline {
  std::vector<Vec3> centres;
  double mean_major_stress = 0.0;
  bool closed = false;
};
void write_chains_vtp(const std::vector<ChainPolyline>& chains, const std::filesystem::path& file);

struct PvdEntry {
  double time;
  std::string file;  // relative to the .pvd
};
void write_pvd(const std::vector<PvdEntry>& entries, const std::filesystem::path& file);

}  // namespace sandpile
