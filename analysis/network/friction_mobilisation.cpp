#include "analysis/network/friction_mobilisation.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>

namespace sandpile {

FrictionMobilisation friction_mobilisation(const NetworkContactList& list, double sliding_friction, double tolerance,
                                           int bins) {
  if (!(sliding_friction > 0.0)) throw std::invalid_argument("the sliding friction mu_s must be positive");
  if (!(tolerance >= 0.0 && tolerance < 1.0)) throw std::invalid_argument("the sliding tolerance must be in [0, 1)");
  if (bins <= 0) throw std::invalid_argument("the mobilisation needs at least one bin");
  FrictionMobilisation out;
  out.sliding_friction = sliding_friction;
  out.tolerance = tolerance;
  for (int k = 0; k < bins; ++k) out.bins.push_back({double(k) / bins, double(k + 1) / bins, 0});
  out.bins.push_back({1.0, std::numeric_limits<double>::infinity(), 0});
  double sum = 0.0;
  for (const PairContact& p : list.pairs) {
    const double fn = p.normal_force.norm();
    if (!(fn > 0.0)) continue;
    const double m = p.tangential_force.norm() / (sliding_friction * fn);
    ++out.contacts;
    sum += m;
    if (m >= 1.0 - tolerance) ++out.sliding;
    const std::size_t k = std::min(std::size_t(m * bins), std::size_t(bins));
    ++out.bins[k].count;
  }
  if (out.contacts > 0) {
    out.sliding_share = double(out.sliding) / double(out.contacts);
    out.mean = sum / double(out.contacts);
  }
  return out;
}

}  // namespace sandpile
