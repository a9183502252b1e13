#pragma once
// The one contact list every network measure visits (after freud's single neighbour loop): a
// frame's contacts that touch a region, built once, each pair with its branch vector and its
// split at the contact point, wall contacts kept apart. Nothing here knows which code wrote the
// frame.
#include <cstdint>
#include <string>
#include <vector>

#include "analysis/frame.hpp"
#include "analysis/network/region.hpp"

namespace sandpile {

// A contact between two particles. i and j index NetworkContactList::particles. Forces are those on i
// (j feels the opposite), as in FrameContact.
struct PairContact {
  std::size_t i = 0, j = 0;
  Vec3 branch = Vec3::Zero();       // x_j - x_i (m)
  Vec3 normal_force = Vec3::Zero();      // on i (N)
  Vec3 tangential_force = Vec3::Zero();  // on i (N)
  // From i's centre to the contact point, (R_i - delta/2) n with delta = R_i + R_j - |branch|,
  // so i's part plus j's part is the branch.
  Vec3 branch_i = Vec3::Zero();
  Vec3 rolling_torque = Vec3::Zero();    // on i (N m); zero where the input gives none
  Vec3 rolling_torque_j = Vec3::Zero();  // on j: the constant-torque model opposes each sphere's own spin
  Vec3 normal() const { return branch.normalized(); }  // from i towards j
  // The force i exerts on j: positive along the normal for a repulsive contact.
  Vec3 force_on_j() const { return -(normal_force + tangential_force); }
};

// A contact of a particle with a wall: the wall's forces act on the region as boundary forces.
struct WallContact {
  std::size_t i = 0;
  std::int64_t wall = -1;
  Vec3 branch = Vec3::Zero();            // contact point - x_i (m)
  Vec3 normal_force = Vec3::Zero();      // on i (N)
  Vec3 tangential_force = Vec3::Zero();  // on i (N)
};

struct NetworkParticle {
  std::int64_t id = -1;
  Vec3 position = Vec3::Zero();
  double radius = 0.0;
  bool in_region = false;  // else a partner outside the region of a contact that crosses its boundary
};

struct NetworkContactList {
  std::vector<NetworkParticle> particles;  // the region's particles first, then outside partners
  std::size_t region_particles = 0;        // particles[0 .. region_particles) are in the region
  std::vector<PairContact> pairs;  // every pair contact with at least one particle in the region
  std::vector<WallContact> walls;  // every wall contact of a particle in the region
  std::string source;              // the frame's file, for messages
  std::int64_t step = 0;
  double time = 0.0;
};

// Contacts naming a particle that is not in the frame are skipped (the readers refuse them).
// Throws std::invalid_argument for a pair whose two centres coincide (it has no normal) and for
// a wall contact whose point is not within a diameter of the particle's centre.
NetworkContactList build_contact_list(const Frame& frame, const NetworkRegion& region);

// How many of the list's pair contacts cross the region's boundary (one particle outside).
std::size_t crossing_pairs(const NetworkContactList& list);

}  // namespace sandpile
