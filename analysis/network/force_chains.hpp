#pragma once
// Force chains after Peters, Muthuswamy, Wibowo & Tordesillas, Phys. Rev. E 72, 041307 (2005):
// quasi-linear paths of highly stressed particles along which the stress is carried.
//   1. Each region particle's stress (particle_stresses, walls included), its major (most
//      compressive) principal value sigma_1 and direction v.
//   2. A particle is highly stressed when sigma_1 exceeds the mean sigma_1 of the region.
//   3. Each highly stressed particle picks, on each side of itself along v, the pair contact to a
//      highly stressed neighbour that carries a normal force and whose branch lies closest to v,
//      within max_angle of it: at most one partner ahead and one behind.
//   4. A link is kept when both particles pick it; every particle then has at most two links, and
//      the connected paths of at least min_length particles are the chains.
#include <cstddef>
#include <vector>

#include "analysis/network/contact_list.hpp"

namespace sandpile {

struct ForceChainOptions {
  double max_angle_degrees = 45.0;  // Peters et al.'s criterion angle
  std::size_t min_length = 3;       // particles
};

struct ForceChain {
  std::vector<std::size_t> particles;  // list indices, in order from one end (a closed loop: from any)
  bool closed = false;                 // a loop, every particle with two links
};

struct ForceChains {
  std::vector<double> major_stress;  // sigma_1 of each region particle (Pa), list order
  std::vector<Vec3> major_direction;
  double mean_major_stress = 0.0;    // over the region's particles (Pa)
  std::vector<bool> highly_stressed;
  std::vector<ForceChain> chains;
  std::size_t particles_in_chains() const;
};

// Throws std::invalid_argument for an angle outside (0, 90] degrees or a minimum length below 2.
ForceChains find_force_chains(const NetworkContactList& list, const ForceChainOptions& options = {});

}  // namespace sandpile
