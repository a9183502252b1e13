#pragma once
// The fabric tensor of the region's pair contacts, phi = <n (x) n>, its deviatoric anisotropy
// a_c = (5/2)(phi_1 - phi_3) and its major principal direction (docs/NETWORK.md).
#include "analysis/network/contact_list.hpp"
#include "analysis/network/tensor.hpp"

namespace sandpile {

struct Fabric {
  std::size_t contacts = 0;
  Mat3 tensor = Mat3::Zero();    // (1/N_c) sum_c n_c n_c^T; trace 1
  Vec3 eigenvalues = Vec3::Zero();  // phi_1 >= phi_2 >= phi_3
  Vec3 principal_direction = Vec3::UnitZ();  // of phi_1
  // a_c of E(n) = (1 + a_c (3 cos^2 theta - 1)) / (4 pi) about the principal direction (Azema,
  // Radjai & Saussine, Mech. Mater. 41, 2009): 0 for isotropic contacts, 5/2 when all are parallel.
  double anisotropy = 0.0;
};

// Pair contacts only (wall contacts are not part of the packing's fabric). An empty list gives
// contacts = 0 and a zero tensor.
Fabric fabric(const NetworkContactList& list);

}  // namespace sandpile
