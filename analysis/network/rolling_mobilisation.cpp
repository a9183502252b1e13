#include "analysis/network/rolling_mobilisation.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>

namespace sandpile {

RollingMobilisation rolling_mobilisation(const NetworkContactList& list, double rolling_friction, double tolerance,
                                         int bins) {
  if (!(rolling_friction > 0.0)) throw std::invalid_argument("the rolling friction mu_r must be positive");
  if (!(tolerance >= 0.0 && tolerance < 1.0)) throw std::invalid_argument("the rolling tolerance must be in [0, 1)");
  if (bins <= 0) throw std::invalid_argument("the rolling mobilisation needs at least one bin");
  RollingMobilisation out;
  out.rolling_friction = rolling_friction;
  out.tolerance = tolerance;
  for (int k = 0; k < bins; ++k) out.bins.push_back({double(k) / bins, double(k + 1) / bins, 0});
  out.bins.push_back({1.0, std::numeric_limits<double>::infinity(), 0});
  double sum = 0.0;
  for (const PairContact& p : list.pairs) {
    const double bound = rolling_friction * p.normal_force.norm();
    if (!(bound > 0.0)) continue;
    // The larger of the two spheres' torques: the constant torque is at its bound on a sphere
    // that turns, whichever of the two it is (an EPSD spring's are equal and opposite).
    const double m = std::max(p.rolling_torque.norm(), p.rolling_torque_j.norm()) / bound;
    ++out.contacts;
    sum += m;
    if (m >= 1.0 - tolerance) ++out.at_limit;
    ++out.bins[std::min(std::size_t(m * bins), std::size_t(bins))].count;
  }
  if (out.contacts > 0) {
    out.at_limit_share = double(out.at_limit) / double(out.contacts);
    out.mean = sum / double(out.contacts);
  }
  return out;
}

}  // namespace sandpile
