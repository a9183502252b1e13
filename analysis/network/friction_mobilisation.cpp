#include "analysis/network/friction_mobilisation.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>

namespace sandpile {

MobilisationTally tally_mobilisation(const std::vector<double>& values, double tolerance, int bins) {
  if (!(tolerance >= 0.0 && tolerance < 1.0)) throw std::invalid_argument("the mobilisation tolerance must be in [0, 1)");
  if (bins <= 0) throw std::invalid_argument("the mobilisation needs at least one bin");
  MobilisationTally t;
  for (int k = 0; k < bins; ++k) t.bins.push_back({double(k) / bins, double(k + 1) / bins, 0});
  t.bins.push_back({1.0, std::numeric_limits<double>::infinity(), 0});
  double sum = 0.0;
  for (const double m : values) {
    sum += m;
    if (m >= 1.0 - tolerance) ++t.at_limit;
    ++t.bins[std::min(std::size_t(m * bins), std::size_t(bins))].count;
  }
  t.contacts = values.size();
  if (t.contacts > 0) {
    t.at_limit_share = double(t.at_limit) / double(t.contacts);
    t.mean = sum / double(t.contacts);
  }
  return t;
}

FrictionMobilisation friction_mobilisation(const NetworkContactList& list, double sliding_friction, double tolerance,
                                           int bins) {
  if (!(sliding_friction > 0.0)) throw std::invalid_argument("the sliding friction mu_s must be positive");
  std::vector<double> m;
  for (const PairContact& p : list.pairs) {
    const double fn = p.normal_force.norm();
    if (fn > 0.0) m.push_back(p.tangential_force.norm() / (sliding_friction * fn));
  }
  const MobilisationTally t = tally_mobilisation(m, tolerance, bins);
  FrictionMobilisation out;
  out.sliding_friction = sliding_friction;
  out.tolerance = tolerance;
  out.contacts = t.contacts;
  out.sliding = t.at_limit;
  out.sliding_share = t.at_limit_share;
  out.mean = t.mean;
  out.bins = t.bins;
  return out;
}

}  // namespace sandpile
