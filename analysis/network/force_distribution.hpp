#pragma once
// P(f/<f>) of the region's pair contacts, normal and tangential, in logarithmic bins with their
// counts (docs/NETWORK.md).
#include <vector>

#include "analysis/network/contact_list.hpp"

namespace sandpile {

// |F| / <|F|> of each pair contact; mean is <|F|> (N). All ratios are zero when the mean is.
struct ForceRatios {
  double mean = 0.0;
  std::vector<double> ratios;
};
ForceRatios normal_force_ratios(const NetworkContactList& list);
ForceRatios tangential_force_ratios(const NetworkContactList& list);

struct LogBin {
  double lower = 0.0, upper = 0.0;  // of f/<f>; upper / lower = 10^(1 / bins_per_decade)
  std::size_t count = 0;
  double density = 0.0;  // count / (samples * (upper - lower)): P(f/<f>), zero forces included in samples
};

struct ForceDistribution {
  int bins_per_decade = 5;
  std::size_t samples = 0;
  std::size_t zero = 0;       // ratios of 0, which no logarithmic bin holds
  std::vector<LogBin> bins;   // from the lowest to the highest occupied bin, empty ones between kept
};

// Bin edges are 10^(k / bins_per_decade) for integer k, so 1 (the mean) is always an edge.
// Throws std::invalid_argument when bins_per_decade is not positive.
ForceDistribution log_binned_distribution(const std::vector<double>& ratios, int bins_per_decade = 5);

}  // namespace sandpile
