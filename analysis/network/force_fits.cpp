#include "analysis/network/force_fits.hpp"

#include <gsl/gsl_fit.h>

#include <cmath>
#include <stdexcept>

namespace sandpile {
namespace {

// ln mu_k = c0 + c1 x_k + offset_k for Poisson counts n_k, by IRLS: each step fits the working
// response eta + (n - mu) / mu with weights mu, which converges to the maximum of the likelihood;
// the last step's covariance is then the inverse Fisher information.
void poisson_line(const std::vector<double>& x, const std::vector<double>& offset, const std::vector<double>& n,
                  double sign, LawFit& fit) {
  const std::size_t m = x.size();
  std::vector<double> eta(m), mu(m), z(m), w(m);
  for (std::size_t k = 0; k < m; ++k) {
    mu[k] = n[k] + 0.5;  // a start that every bin, empty or not, can take the log of
    eta[k] = std::log(mu[k]);
  }
  double c0 = 0, c1 = 0, cov00 = 0, cov01 = 0, cov11 = 0, chi2 = 0, previous = NAN;
  bool converged = false;
  for (int step = 0; step < 100 && !converged; ++step) {
    for (std::size_t k = 0; k < m; ++k) {
      z[k] = eta[k] - offset[k] + (n[k] - mu[k]) / mu[k];
      w[k] = mu[k];
    }
    gsl_fit_wlinear(x.data(), 1, w.data(), 1, z.data(), 1, m, &c0, &c1, &cov00, &cov01, &cov11, &chi2);
    for (std::size_t k = 0; k < m; ++k) {
      eta[k] = c0 + c1 * x[k] + offset[k];
      mu[k] = std::exp(eta[k]);
    }
    converged = std::abs(c1 - previous) <= 1e-12 * (1.0 + std::abs(c1));
    previous = c1;
  }
  double pearson = 0.0;
  std::size_t used = 0;
  for (std::size_t k = 0; k < m; ++k) {
    if (mu[k] < 5.0) continue;  // chi^2 means little where too few are expected
    pearson += (n[k] - mu[k]) * (n[k] - mu[k]) / mu[k];
    ++used;
  }
  fit.ok = converged && std::isfinite(c1) && std::isfinite(cov11);
  if (!fit.ok) fit.problem = "the Poisson fit did not converge in 100 steps";
  fit.value = sign * c1;
  fit.error = std::sqrt(cov11);
  if (used > 2) fit.chi2_per_dof = pearson / double(used - 2);
}

std::size_t occupied(const std::vector<double>& n) {
  std::size_t bins = 0;
  for (const double c : n) bins += c > 0;
  return bins;
}

}  // namespace

LawFit fit_exponential_tail(const std::vector<double>& ratios, double bin_width) {
  if (!(bin_width > 0.0)) throw std::invalid_argument("tail bin width must be positive");
  std::vector<double> counts;
  LawFit fit;
  for (const double r : ratios) {
    if (!(r >= 1.0)) continue;
    const std::size_t k = std::size_t((r - 1.0) / bin_width);
    if (k >= counts.size()) counts.resize(k + 1, 0.0);
    ++counts[k];
    ++fit.samples;
  }
  counts.resize(2 * counts.size(), 0.0);
  std::vector<double> x(counts.size()), offset(counts.size(), 0.0);
  for (std::size_t k = 0; k < counts.size(); ++k) x[k] = 1.0 + (double(k) + 0.5) * bin_width;
  fit.bins = counts.size();
  fit.from = 1.0;
  fit.to = 1.0 + double(fit.bins) * bin_width;
  if (occupied(counts) < 3) {
    fit.problem = "the contacts above the mean fill fewer than 3 bins of width " + std::to_string(bin_width);
    return fit;
  }
  poisson_line(x, offset, counts, -1.0, fit);
  return fit;
}

LawFit fit_power_law_below_mean(const ForceDistribution& distribution, double from) {
  if (!(from > 0.0 && from < 1.0)) throw std::invalid_argument("the power law's range must start in (0, 1)");
  LawFit fit;
  std::vector<double> x, offset, counts;
  // Every bin from the one holding `from` to the one ending at 1, empty ones too: the law
  // predicts how few they hold.
  const double b = double(distribution.bins_per_decade);
  for (long k = long(std::floor(b * std::log10(from))); k < 0; ++k) {
    const double lower = std::pow(10.0, double(k) / b), upper = std::pow(10.0, double(k + 1) / b);
    std::size_t count = 0;
    for (const LogBin& bin : distribution.bins) {
      if (std::abs(bin.lower - lower) <= 1e-9 * lower) count = bin.count;
    }
    x.push_back(0.5 * std::log(lower * upper));
    offset.push_back(std::log(upper - lower));
    counts.push_back(double(count));
    fit.samples += count;
    if (fit.from == 0.0) fit.from = lower;
    fit.to = upper;
  }
  fit.bins = x.size();
  if (occupied(counts) < 3) {
    fit.problem = "the contacts between " + std::to_string(from) + " and 1 times the mean fill fewer than 3 "
                  "logarithmic bins";
    return fit;
  }
  poisson_line(x, offset, counts, 1.0, fit);
  return fit;
}

}  // namespace sandpile
