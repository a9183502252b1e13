#include "analysis/network/force_distribution.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

namespace sandpile {
namespace {

template <class Size>
ForceRatios ratios_of(const NetworkContactList& list, Size size) {
  ForceRatios out;
  out.ratios.reserve(list.pairs.size());
  for (const PairContact& p : list.pairs) out.ratios.push_back(size(p));
  if (out.ratios.empty()) return out;
  double sum = 0.0;
  for (const double f : out.ratios) sum += f;
  out.mean = sum / double(out.ratios.size());
  for (double& f : out.ratios) f = out.mean > 0.0 ? f / out.mean : 0.0;
  return out;
}

}  // namespace

ForceRatios normal_force_ratios(const NetworkContactList& list) {
  return ratios_of(list, [](const PairContact& p) { return p.normal_force.norm(); });
}

ForceRatios tangential_force_ratios(const NetworkContactList& list) {
  return ratios_of(list, [](const PairContact& p) { return p.tangential_force.norm(); });
}

ForceDistribution log_binned_distribution(const std::vector<double>& ratios, int bins_per_decade) {
  if (bins_per_decade <= 0) throw std::invalid_argument("bins per decade must be positive");
  ForceDistribution out;
  out.bins_per_decade = bins_per_decade;
  out.samples = ratios.size();
  std::map<long, std::size_t> counts;  // bin k holds [10^(k/b), 10^((k+1)/b))
  const double b = double(bins_per_decade);
  auto edge = [&](long k) { return std::pow(10.0, double(k) / b); };
  for (const double x : ratios) {
    if (!(x > 0.0)) {
      ++out.zero;
      continue;
    }
    long k = long(std::floor(b * std::log10(x)));
    // log10 rounds: keep x inside [edge(k), edge(k + 1)) exactly as the edges are written.
    if (x < edge(k)) --k;
    else if (x >= edge(k + 1)) ++k;
    ++counts[k];
  }
  if (counts.empty()) return out;
  for (long k = counts.begin()->first; k <= counts.rbegin()->first; ++k) {
    LogBin bin;
    bin.lower = edge(k);
    bin.upper = edge(k + 1);
    const auto found = counts.find(k);
    bin.count = found == counts.end() ? 0 : found->second;
    bin.density = double(bin.count) / (double(out.samples) * (bin.upper - bin.lower));
    out.bins.push_back(bin);
  }
  return out;
}

}  // namespace sandpile
