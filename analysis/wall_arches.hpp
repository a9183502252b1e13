#pragma once
// How the heap's weight reaches the container (the paper's wall arching): the share carried by
// the plate, the front/rear walls and the side walls from the wall-contact forces on the heap's
// spheres; the mean normal force across the thickness; and the strong-force chains (contacts
// above the mean normal force) grouped into clusters, with those that end on the front/rear walls.
#include <vector>

#include "analysis/frame.hpp"
#include "sim/physics/wall.hpp"

namespace sandpile {

enum class WallRole { plate, front_rear, side, floor, other };

// By geometry: horizontal rectangles are plates (and gates), planes facing +-y front/rear,
// planes facing +-x sides, a plane facing +z the floor.
std::vector<WallRole> wall_roles(const std::vector<Wall>& walls);

struct ArchAnalysis {
  std::size_t heap_particles = 0;
  double heap_weight = 0.0;          // N
  double plate_share = 0.0;          // vertical wall force / heap weight
  double front_rear_share = 0.0;
  double side_share = 0.0;
  double other_share = 0.0;          // 1 - the others: carried by spheres off the plate, or unbalanced
  std::vector<double> thickness_bin_centres;       // m (y)
  std::vector<double> mean_normal_force_by_thickness;  // N, pair contacts among heap spheres
  std::size_t strong_contacts = 0;
  double strong_force_share = 0.0;   // of the total normal force in heap contacts
  std::size_t clusters = 0;          // connected groups of strong pair contacts
  std::size_t clusters_on_front_rear = 0;
  double front_rear_cluster_force_share = 0.0;  // of the strong force, in clusters touching front/rear
};

ArchAnalysis analyse_arches(const Frame& frame, const PlateGeometry& plate, const std::vector<WallRole>& roles,
                            double density, const Vec3& gravity, int thickness_bins);

}  // namespace sandpile
