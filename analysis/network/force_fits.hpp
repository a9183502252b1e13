#pragma once
// The two laws of P(f/<f>) (Radjai et al. 1996, 1998): an exponential exp(-beta f/<f>) above the
// mean and a power law (f/<f>)^alpha below it. Each is a Poisson maximum-likelihood fit of the
// bin counts, ln mu_k = c0 + c1 x_k, found by iteratively reweighted least squares (GSL's
// weighted line fit, weights the fitted counts), with its standard error from the Fisher
// information. Counts, not ln counts, are fitted, so sparse and empty bins bias nothing.
#include <optional>
#include <string>
#include <vector>

#include "analysis/network/force_distribution.hpp"

namespace sandpile {

struct LawFit {
  bool ok = false;
  std::string problem;      // why not ok
  double value = 0.0;       // beta of the tail, or alpha of the power law
  double error = 0.0;       // standard error (inverse Fisher information of the Poisson model)
  std::size_t bins = 0;     // bins fitted, empty ones included
  std::size_t samples = 0;  // contacts in them
  double from = 0.0, to = 0.0;  // the range of f/<f> fitted
  // Pearson's sum (n - mu)^2 / mu over the bins where mu >= 5, per degree of freedom; none
  // when fewer than 3 bins expect that many.
  std::optional<double> chi2_per_dof;
};

// Linear bins of `bin_width` from f/<f> = 1 to twice the largest ratio's bin, so the bins past
// the data (whose emptiness the exponential predicts) enter too. x_k is a bin's centre: equal
// widths make a bin's expected count proportional to exp(-beta x_k). Needs contacts in 3 bins.
// Throws std::invalid_argument for a bin width that is not positive.
LawFit fit_exponential_tail(const std::vector<double>& ratios, double bin_width = 0.25);

// The logarithmic bins of `distribution` from the one holding `from` up to the one ending at 1,
// empty ones included: x_k = ln of the geometric centre c_k, with ln(width_k) as an offset, since
// a bin's expected count is proportional to c_k^alpha width_k. Needs contacts in 3 bins. Throws
// std::invalid_argument unless 0 < from < 1.
LawFit fit_power_law_below_mean(const ForceDistribution& distribution, double from = 0.01);

}  // namespace sandpile
