#include "analysis/network/rolling_mobilisation.hpp"

#include <algorithm>
#include <stdexcept>

namespace sandpile {

RollingMobilisation rolling_mobilisation(const NetworkContactList& list, double rolling_friction, double tolerance,
                                         int bins) {
  if (!(rolling_friction > 0.0)) throw std::invalid_argument("the rolling friction mu_r must be positive");
  std::vector<double> m;
  for (const PairContact& p : list.pairs) {
    const double bound = rolling_friction * p.normal_force.norm();
    // The larger of the two spheres' torques: the constant torque is at its bound on a sphere
    // that turns, whichever of the two it is (an EPSD spring's are equal and opposite).
    if (bound > 0.0) m.push_back(std::max(p.rolling_torque.norm(), p.rolling_torque_j.norm()) / bound);
  }
  const MobilisationTally t = tally_mobilisation(m, tolerance, bins);
  RollingMobilisation out;
  out.rolling_friction = rolling_friction;
  out.tolerance = tolerance;
  out.contacts = t.contacts;
  out.at_limit = t.at_limit;
  out.at_limit_share = t.at_limit_share;
  out.mean = t.mean;
  out.bins = t.bins;
  return out;
}

}  // namespace sandpile
