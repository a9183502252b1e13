#pragma once
// Love-Weber stress from the contacts, compression positive: sigma = (1/V) sum_c f_c (x) l_c with
// f_c the force i exerts on j and l_c = x_j - x_i (docs/NETWORK.md). Per particle, each contact's
// branch is cut at the contact point and the wall forces enter as boundary forces, so the
// particles' moments add up to the region's.
#include <optional>
#include <vector>

#include "analysis/network/contact_list.hpp"
#include "analysis/network/tensor.hpp"

namespace sandpile {

// The part of a pair's branch that belongs to the region's particles: the whole branch when
// both are inside, the inside particle's part (to the contact point) when the pair crosses.
Vec3 branch_inside(const NetworkContactList& list, const PairContact& p);
// f_c (x) l_c with the inside branch (N m).
Mat3 pair_stress_moment(const NetworkContactList& list, const PairContact& p);
// -F (x) r, F the wall's force on the particle, r from its centre to the contact point (N m).
Mat3 wall_stress_moment(const WallContact& w);

struct RegionStress {
  Mat3 pair_moment = Mat3::Zero();  // sum over pair contacts (N m)
  Mat3 wall_moment = Mat3::Zero();  // sum over wall contacts of the region's particles (N m)
  Mat3 moment() const { return pair_moment + wall_moment; }
  std::optional<double> volume;     // m^3, when the region has one
  std::optional<Mat3> stress;       // moment / volume (Pa)
};
RegionStress region_stress(const NetworkContactList& list, std::optional<double> volume);

// sigma_i = (1/V_i) sum over i's contacts of -F_i (x) r_i, V_i = 4/3 pi R_i^3 (the sphere's own
// volume, as Yade's bodyStressTensors), for each of the region's particles in list order.
std::vector<Mat3> particle_stresses(const NetworkContactList& list);

// p = tr(sigma) / 3 and q = sqrt(3/2 s : s), s the deviator of sigma's symmetric part.
double mean_stress(const Mat3& sigma);
double deviatoric_stress(const Mat3& sigma);

}  // namespace sandpile
