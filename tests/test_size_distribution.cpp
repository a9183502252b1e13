// Size distributions of the random fill ([particles] size_distribution): the sampled sizes
// against the CDFs of the laws, derived here from the laws' definitions (not from the code), by
// number and by mass; a sieve table's mass fractions; the truncation.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <memory>
#include <random>
#include <vector>

#include "sim/scene/size_distribution.hpp"
#include "sim/scene/unit_uniform.hpp"

using namespace sandpile;

namespace {

constexpr std::size_t kDraws = 20000;

// The standard normal CDF, from erfc (not GSL, which the code uses).
double phi_cdf(double z) { return 0.5 * std::erfc(-z / std::sqrt(2.0)); }

// Diameters drawn as the fill draws them: one unit_uniform of mt19937_64 each, through the
// number law's inverse CDF. (So a right CDF gives the KS statistic of the uniforms themselves:
// each law gets its own seed.)
std::vector<double> draw(const SizeDistributionSpec& spec, std::size_t n, std::uint64_t seed = 7) {
  const NumberSizeLaw law(spec);
  std::mt19937_64 engine(seed);
  std::vector<double> d(n);
  for (double& x : d) x = law.quantile(unit_uniform(engine));
  return d;
}

// The Kolmogorov-Smirnov statistic sup |F_n - F| of the draws against a CDF.
double ks_statistic(std::vector<double> x, const std::function<double(double)>& cdf) {
  std::sort(x.begin(), x.end());
  const double n = double(x.size());
  double d = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double f = cdf(x[i]);
    d = std::max({d, std::abs(f - double(i) / n), std::abs(double(i + 1) / n - f)});
  }
  return d;
}

// The KS statistic of the mass-weighted empirical CDF (weights d^3) against a mass CDF.
double weighted_ks_statistic(std::vector<double> x, const std::function<double(double)>& cdf, double& effective_n) {
  std::sort(x.begin(), x.end());
  double total = 0.0, squares = 0.0;
  for (double d : x) total += d * d * d, squares += std::pow(d, 6);
  effective_n = total * total / squares;  // Kish's effective sample size of the weights
  double below = 0.0, sup = 0.0;
  for (double d : x) {
    const double f = cdf(d);
    sup = std::max(sup, std::abs(f - below / total));
    below += d * d * d;
    sup = std::max(sup, std::abs(below / total - f));
  }
  return sup;
}

// The critical value of the KS statistic at alpha = 0.001 for n draws (asymptotic Kolmogorov).
double ks_critical(double n) { return std::sqrt(-std::log(0.001 / 2.0) / 2.0) / std::sqrt(n); }

// The CDF of a normal law of t (t = d, or ln d) with mean m and sd s truncated to [lo, hi].
std::function<double(double)> truncated_normal_cdf(double m, double s, double lo, double hi) {
  const double p_lo = phi_cdf((lo - m) / s), p_hi = phi_cdf((hi - m) / s);
  return [=](double t) { return std::clamp((phi_cdf((t - m) / s) - p_lo) / (p_hi - p_lo), 0.0, 1.0); };
}

// The CDF of a density on [lo, hi] by the trapezoidal rule on a fine grid, interpolated linearly.
std::function<double(double)> numerical_cdf(const std::function<double(double)>& density, double lo, double hi) {
  const int n = 200000;
  auto cumulative = std::make_shared<std::vector<double>>(n + 1, 0.0);
  const double h = (hi - lo) / n;
  for (int k = 1; k <= n; ++k) {
    (*cumulative)[k] = (*cumulative)[k - 1] + 0.5 * h * (density(lo + (k - 1) * h) + density(lo + k * h));
  }
  const double total = cumulative->back();
  return [=](double d) {
    if (d <= lo) return 0.0;
    if (d >= hi) return 1.0;
    const double at = (d - lo) / h;
    const int k = std::min(int(at), n - 1);
    return ((*cumulative)[k] + (at - k) * ((*cumulative)[k + 1] - (*cumulative)[k])) / total;
  };
}

SizeDistributionSpec lognormal(double d50, double sigma, SizeMeasure by) {
  SizeDistributionSpec s;
  s.law = SizeLaw::lognormal;
  s.d50 = d50;
  s.sigma = sigma;
  s.by = by;
  return s;
}

SizeDistributionSpec normal(double mean, double sd, SizeMeasure by) {
  SizeDistributionSpec s;
  s.law = SizeLaw::normal;
  s.mean = mean;
  s.sd = sd;
  s.by = by;
  return s;
}

SizeDistributionSpec uniform(double min, double max, SizeMeasure by) {
  SizeDistributionSpec s;
  s.law = SizeLaw::uniform;
  s.min = min;
  s.max = max;
  s.by = by;
  return s;
}

// A sieve analysis as a lab reports it: mass passing at each size.
SizeDistributionSpec sieve_table() {
  SizeDistributionSpec s;
  s.law = SizeLaw::sieve;
  s.sieve = {{0.004, 0.0}, {0.0056, 0.1}, {0.008, 0.4}, {0.0112, 0.7}, {0.016, 0.95}, {0.02, 1.0}};
  return s;
}

}  // namespace

// The lognormal law by number: ln d normal (ln d50, sigma), cut at +-3 sigma.
TEST(SizeDistribution, LognormalByNumberPassesKolmogorovSmirnov) {
  const double d50 = 0.01, sigma = 0.2, mu = std::log(d50);
  const auto d = draw(lognormal(d50, sigma, SizeMeasure::number), kDraws);
  const auto cdf = truncated_normal_cdf(mu, sigma, mu - 3 * sigma, mu + 3 * sigma);
  EXPECT_LT(ks_statistic(d, [&](double x) { return cdf(std::log(x)); }), ks_critical(kDraws));
}

// By mass, d^3 n(d) is lognormal (ln d50, sigma), so n(d) is lognormal (ln d50 - 3 sigma^2, sigma),
// cut at the same diameters d50 exp(+-3 sigma).
TEST(SizeDistribution, LognormalByMassPassesKolmogorovSmirnov) {
  const double d50 = 0.01, sigma = 0.3, mu = std::log(d50);
  const auto d = draw(lognormal(d50, sigma, SizeMeasure::mass), kDraws, 8);
  const auto number_cdf = truncated_normal_cdf(mu - 3 * sigma * sigma, sigma, mu - 3 * sigma, mu + 3 * sigma);
  EXPECT_LT(ks_statistic(d, [&](double x) { return number_cdf(std::log(x)); }), ks_critical(kDraws));
  // The mass-weighted empirical CDF against the stated mass law, at the weights' effective size.
  const auto mass_cdf = truncated_normal_cdf(mu, sigma, mu - 3 * sigma, mu + 3 * sigma);
  double effective_n = 0.0;
  const double weighted = weighted_ks_statistic(d, [&](double x) { return mass_cdf(std::log(x)); }, effective_n);
  EXPECT_LT(weighted, ks_critical(effective_n));
}

// Planted bugs: the same draws against a sigma 10% off, and mass draws against the number law
// (the d^-3 weight forgotten), must both fail the test that the right law passes.
TEST(SizeDistribution, WrongSigmaOrMissingMassWeightFailsTheSameTest) {
  const double d50 = 0.01, sigma = 0.2, mu = std::log(d50);
  const auto by_number = draw(lognormal(d50, sigma, SizeMeasure::number), kDraws);
  const double wrong = 1.1 * sigma;
  const auto wrong_cdf = truncated_normal_cdf(mu, wrong, mu - 3 * sigma, mu + 3 * sigma);
  EXPECT_GT(ks_statistic(by_number, [&](double x) { return wrong_cdf(std::log(x)); }), ks_critical(kDraws));

  const auto by_mass = draw(lognormal(d50, sigma, SizeMeasure::mass), kDraws);
  const auto unweighted = truncated_normal_cdf(mu, sigma, mu - 3 * sigma, mu + 3 * sigma);
  EXPECT_GT(ks_statistic(by_mass, [&](double x) { return unweighted(std::log(x)); }), ks_critical(kDraws));
}

TEST(SizeDistribution, NormalByNumberPassesKolmogorovSmirnov) {
  const double mean = 0.01, sd = 0.0015;
  const auto d = draw(normal(mean, sd, SizeMeasure::number), kDraws, 9);
  EXPECT_LT(ks_statistic(d, truncated_normal_cdf(mean, sd, mean - 3 * sd, mean + 3 * sd)), ks_critical(kDraws));
  const auto wrong = truncated_normal_cdf(mean, 1.1 * sd, mean - 3 * sd, mean + 3 * sd);
  EXPECT_GT(ks_statistic(d, wrong), ks_critical(kDraws));
}

// By mass the number density is d^-3 times the normal density, integrated numerically here.
TEST(SizeDistribution, NormalByMassPassesKolmogorovSmirnov) {
  const double mean = 0.01, sd = 0.002, lo = mean - 3 * sd, hi = mean + 3 * sd;
  const auto d = draw(normal(mean, sd, SizeMeasure::mass), kDraws, 10);
  const auto number_cdf = numerical_cdf(
      [&](double x) { return std::exp(-0.5 * std::pow((x - mean) / sd, 2)) / (x * x * x); }, lo, hi);
  EXPECT_LT(ks_statistic(d, number_cdf), ks_critical(kDraws));
  double effective_n = 0.0;
  const double weighted = weighted_ks_statistic(d, truncated_normal_cdf(mean, sd, lo, hi), effective_n);
  EXPECT_LT(weighted, ks_critical(effective_n));
  EXPECT_GT(ks_statistic(d, truncated_normal_cdf(mean, sd, lo, hi)), ks_critical(kDraws));  // unweighted: wrong
}

// Uniform by number: F = (d - a) / (b - a). By mass, n(d) ~ d^-3 on [a, b]:
// F = (a^-2 - d^-2) / (a^-2 - b^-2).
TEST(SizeDistribution, UniformByNumberAndByMassPassKolmogorovSmirnov) {
  const double a = 0.006, b = 0.014;
  const auto n = draw(uniform(a, b, SizeMeasure::number), kDraws, 12);
  EXPECT_LT(ks_statistic(n, [&](double x) { return (x - a) / (b - a); }), ks_critical(kDraws));
  const auto m = draw(uniform(a, b, SizeMeasure::mass), kDraws, 13);
  const auto number_cdf = [&](double x) { return (1 / (a * a) - 1 / (x * x)) / (1 / (a * a) - 1 / (b * b)); };
  EXPECT_LT(ks_statistic(m, number_cdf), ks_critical(kDraws));
  double effective_n = 0.0;
  const double weighted = weighted_ks_statistic(m, [&](double x) { return (x - a) / (b - a); }, effective_n);
  EXPECT_LT(weighted, ks_critical(effective_n));
  EXPECT_GT(ks_statistic(m, [&](double x) { return (x - a) / (b - a); }), ks_critical(kDraws));
}

// A sieve table, mass passing linear in ln d between its rows: a mass density g/d with
// g = dF / d(ln d) on each interval, so a number density g d^-4, whose integral is g (a^-3 - d^-3) / 3.
TEST(SizeDistribution, SieveTablePassesKolmogorovSmirnovByNumber) {
  const SizeDistributionSpec s = sieve_table();
  const auto d = draw(s, kDraws, 14);
  auto number_below = [&](double x) {
    double n = 0.0;
    for (std::size_t k = 1; k < s.sieve.size(); ++k) {
      const double a = s.sieve[k - 1].size, b = s.sieve[k].size;
      const double g = (s.sieve[k].passing - s.sieve[k - 1].passing) / std::log(b / a);
      const double top = std::clamp(x, a, b);
      n += g * (std::pow(a, -3) - std::pow(top, -3)) / 3.0;
    }
    return n;
  };
  const double total = number_below(1.0);
  EXPECT_LT(ks_statistic(d, [&](double x) { return number_below(x) / total; }), ks_critical(kDraws));
}

// The mass below each sieve size, summed over enough drawn spheres, is the table's.
TEST(SizeDistribution, SieveMassFractionsComeOutWithinOnePercent) {
  const SizeDistributionSpec s = sieve_table();
  const auto d = draw(s, 200000, 11);
  double total = 0.0;
  for (double x : d) total += x * x * x;
  for (const SieveRow& row : s.sieve) {
    double below = 0.0;
    for (double x : d) if (x < row.size) below += x * x * x;
    EXPECT_NEAR(below / total, row.passing, 0.01) << "sieve " << row.size << " m";
  }
}

// d50 of a sieve table: 50% passing lies (0.5 - 0.4) / (0.7 - 0.4) = 1/3 of the way, in ln d,
// from 0.008 m (40% passing) to 0.0112 m (70%).
TEST(SizeDistribution, StatedDiameterIsTheMedianOfTheStatedMeasure) {
  EXPECT_NEAR(stated_diameter(sieve_table()), 0.008 * std::pow(0.0112 / 0.008, 1.0 / 3.0), 1e-15);
  EXPECT_EQ(stated_diameter(lognormal(0.01, 0.2, SizeMeasure::mass)), 0.01);
  EXPECT_EQ(stated_diameter(normal(0.012, 0.001, SizeMeasure::number)), 0.012);
  EXPECT_DOUBLE_EQ(stated_diameter(uniform(0.006, 0.014, SizeMeasure::mass)), 0.01);
}

TEST(SizeDistribution, DefaultTruncationIsThreeSigmasOrTheTable) {
  const SizeRange log = truncation(lognormal(0.01, 0.2, SizeMeasure::mass));
  EXPECT_NEAR(log.min, 0.01 * std::exp(-0.6), 1e-15);
  EXPECT_NEAR(log.max, 0.01 * std::exp(0.6), 1e-15);
  const SizeRange lin = truncation(normal(0.01, 0.001, SizeMeasure::number));
  EXPECT_NEAR(lin.min, 0.007, 1e-15);
  EXPECT_NEAR(lin.max, 0.013, 1e-15);
  const SizeRange table = truncation(sieve_table());
  EXPECT_EQ(table.min, 0.004);
  EXPECT_EQ(table.max, 0.02);
}

TEST(SizeDistribution, EveryDrawRespectsTheTruncation) {
  for (SizeMeasure by : {SizeMeasure::number, SizeMeasure::mass}) {
    SizeDistributionSpec s = lognormal(0.01, 0.4, by);
    s.min = 0.008;  // lopsided: 0.56 sigma below d50, 3 sigma above
    for (double d : draw(s, kDraws)) {
      ASSERT_GE(d, 0.008);
      ASSERT_LE(d, 0.01 * std::exp(1.2));
    }
    SizeDistributionSpec n = normal(0.01, 0.002, by);
    n.max = 0.011;
    const auto drawn = draw(n, kDraws);
    EXPECT_GE(*std::min_element(drawn.begin(), drawn.end()), 0.004);
    EXPECT_LE(*std::max_element(drawn.begin(), drawn.end()), 0.011);
    // The draws reach the bounds: the truncation is not narrower than asked.
    EXPECT_LT(*std::min_element(drawn.begin(), drawn.end()), 0.0045);
    EXPECT_GT(*std::max_element(drawn.begin(), drawn.end()), 0.0109);
    SizeDistributionSpec t = sieve_table();
    t.max = 0.01;
    for (double d : draw(t, kDraws)) ASSERT_LE(d, 0.01);
  }
}

TEST(SizeDistribution, ImpossibleTruncationsNameTheKey) {
  // mean - 3 sd = -0.002 m: no default lower bound; a given min is the way out.
  SizeDistributionSpec wide = normal(0.01, 0.004, SizeMeasure::number);
  ASSERT_TRUE(find_problem(wide));
  EXPECT_EQ(find_problem(wide)->key, "sd");
  wide.min = 0.001;
  EXPECT_FALSE(find_problem(wide));
  SizeDistributionSpec crossed = lognormal(0.01, 0.2, SizeMeasure::number);
  crossed.min = 0.02;  // above the default max d50 e^0.6 = 0.0182
  ASSERT_TRUE(find_problem(crossed));
  EXPECT_EQ(find_problem(crossed)->key, "min");
  SizeDistributionSpec far = normal(0.01, 0.0001, SizeMeasure::number);
  far.min = 0.02;  // 100 sd above the mean: nothing left to draw
  far.max = 0.03;
  ASSERT_TRUE(find_problem(far));
  EXPECT_EQ(find_problem(far)->key, "min");
}
