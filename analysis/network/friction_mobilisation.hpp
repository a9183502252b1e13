#pragma once
// How close each pair contact is to sliding: m = |F_t| / (mu_s |F_n|), its distribution and the
// share of contacts at the Coulomb limit (m >= 1 - tolerance).
#include <vector>

#include "analysis/network/contact_list.hpp"

namespace sandpile {

struct MobilisationBin {
  double lower = 0.0, upper = 0.0;
  std::size_t count = 0;
};

struct FrictionMobilisation {
  double sliding_friction = 0.0;  // mu_s
  double tolerance = 1e-3;
  std::size_t contacts = 0;       // pair contacts with |F_n| > 0 (m is undefined for the others)
  std::size_t sliding = 0;        // m >= 1 - tolerance
  double sliding_share = 0.0;
  double mean = 0.0;              // <m>
  // `bins` equal bins over [0, 1), then one [1, inf) for m at or above the limit (rounding, or a
  // normal force that includes damping while the limit is mu_s times the elastic part).
  std::vector<MobilisationBin> bins;
};

// A mobilisation's tally, shared by the sliding and the rolling one: `values` (each contact's m)
// counted in the bins above, the count at the limit (m >= 1 - tolerance) and the mean.
// Throws std::invalid_argument unless tolerance is in [0, 1) and bins > 0.
struct MobilisationTally {
  std::size_t contacts = 0, at_limit = 0;
  double at_limit_share = 0.0, mean = 0.0;
  std::vector<MobilisationBin> bins;
};
MobilisationTally tally_mobilisation(const std::vector<double>& values, double tolerance, int bins);

// Throws std::invalid_argument unless sliding_friction > 0, tolerance in [0, 1) and bins > 0.
FrictionMobilisation friction_mobilisation(const NetworkContactList& list, double sliding_friction,
                                           double tolerance = 1e-3, int bins = 20);

}  // namespace sandpile
