// P(f/<f>), its two fitted laws and the friction mobilisation: hand-counted bins, samples drawn
// from the laws themselves (the fit must find the law it was drawn from, within its error), and
// hand-built contact forces.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "analysis/network/contact_list.hpp"
#include "analysis/network/force_distribution.hpp"
#include "analysis/network/force_fits.hpp"
#include "analysis/network/friction_mobilisation.hpp"
#include "analysis/network/rolling_mobilisation.hpp"
#include "tests/network_packings.hpp"

using namespace sandpile;
using namespace sandpile::testing;

namespace {

// Ratios above the mean drawn from exp(-beta x) on [1, inf), with `below` uniform ones under it.
std::vector<double> exponential_tail_samples(double beta, std::size_t n, std::size_t below, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::exponential_distribution<double> tail(beta);
  std::uniform_real_distribution<double> low(0.0, 1.0);
  std::vector<double> x;
  for (std::size_t k = 0; k < n; ++k) x.push_back(1.0 + tail(rng));
  for (std::size_t k = 0; k < below; ++k) x.push_back(low(rng));
  return x;
}

}  // namespace

TEST(NetworkForceStatistics, LogBinsCountedByHand) {
  const ForceDistribution d = log_binned_distribution({0.0, 0.5, 1.0, 1.2, 3.0, 0.05}, 1);
  EXPECT_EQ(d.samples, 6u);
  EXPECT_EQ(d.zero, 1u);
  ASSERT_EQ(d.bins.size(), 3u);  // [0.01, 0.1), [0.1, 1), [1, 10)
  EXPECT_DOUBLE_EQ(d.bins[0].lower, 0.01);
  EXPECT_EQ(d.bins[0].count, 1u);
  EXPECT_EQ(d.bins[1].count, 1u);
  EXPECT_DOUBLE_EQ(d.bins[2].lower, 1.0);
  EXPECT_DOUBLE_EQ(d.bins[2].upper, 10.0);
  EXPECT_EQ(d.bins[2].count, 3u);  // 1 is the lower edge of its bin
  EXPECT_NEAR(d.bins[1].density, 1.0 / (6 * 0.9), 1e-14);
  EXPECT_NEAR(d.bins[2].density, 3.0 / (6 * 9.0), 1e-14);
  EXPECT_THROW(log_binned_distribution({1.0}, 0), std::invalid_argument);
}

TEST(NetworkForceStatistics, NormalForceRatiosAreOverTheirMean) {
  Frame f = simple_cubic_block(3, 1, 1, 0.01);
  f.contacts.push_back(pair_contact(f, 0, 1, 1.0, Vec3(0, 0.3, 0)));
  f.contacts.push_back(pair_contact(f, 1, 2, 3.0, Vec3(0, 0, 0.1)));
  const NetworkContactList list = build_contact_list(f, NetworkRegion::all());
  const ForceRatios normal = normal_force_ratios(list);
  EXPECT_DOUBLE_EQ(normal.mean, 2.0);
  ASSERT_EQ(normal.ratios.size(), 2u);
  EXPECT_DOUBLE_EQ(normal.ratios[0], 0.5);
  EXPECT_DOUBLE_EQ(normal.ratios[1], 1.5);
  const ForceRatios tangential = tangential_force_ratios(list);
  EXPECT_DOUBLE_EQ(tangential.mean, 0.2);
  EXPECT_DOUBLE_EQ(tangential.ratios[0], 1.5);
}

TEST(NetworkForceStatistics, TailFitFindsTheBetaItWasDrawnFrom) {
  const double beta = 1.7;
  const LawFit fit = fit_exponential_tail(exponential_tail_samples(beta, 20000, 15000, 11));
  ASSERT_TRUE(fit.ok) << fit.problem;
  EXPECT_EQ(fit.from, 1.0);
  EXPECT_GT(fit.bins, 10u);
  EXPECT_GT(fit.error, 0.0);
  EXPECT_LT(std::abs(fit.value - beta), 3.0 * fit.error) << fit.value << " +- " << fit.error;
}

TEST(NetworkForceStatistics, TailFitErrorIsTheSpreadOverSeeds) {
  // The stated error must be the seed-to-seed spread of the estimate, not merely cover it.
  const double beta = 2.3;
  const int seeds = 40;
  double sum = 0, sum2 = 0, stated = 0;
  for (int s = 0; s < seeds; ++s) {
    const LawFit fit = fit_exponential_tail(exponential_tail_samples(beta, 5000, 0, 100 + s));
    ASSERT_TRUE(fit.ok) << fit.problem;
    sum += fit.value;
    sum2 += fit.value * fit.value;
    stated += fit.error / seeds;
  }
  const double mean = sum / seeds, spread = std::sqrt((sum2 - seeds * mean * mean) / (seeds - 1));
  EXPECT_GT(spread, 0.7 * stated);
  EXPECT_LT(spread, 1.4 * stated);
  // And the 40 estimates centre on beta (their mean's error is spread / sqrt(40)).
  EXPECT_LT(std::abs(mean - beta), 3.0 * spread / std::sqrt(double(seeds)));
}

TEST(NetworkForceStatistics, TailFitNeedsThreeBins) {
  // Every ratio in the first two bins of width 0.25.
  const LawFit fit = fit_exponential_tail({0.2, 0.5, 1.1, 1.2, 1.3, 1.4, 1.45, 1.3});
  EXPECT_FALSE(fit.ok);
  EXPECT_NE(fit.problem.find("fewer than 3 bins"), std::string::npos);
  EXPECT_THROW(fit_exponential_tail({1.0}, 0.0), std::invalid_argument);
}

TEST(NetworkForceStatistics, PowerLawFitFindsTheExponentItWasDrawnFrom) {
  // Density proportional to x^alpha on (0, 1): x = U^(1 / (alpha + 1)).
  const double alpha = 0.4;
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<double> x;
  for (int k = 0; k < 30000; ++k) x.push_back(std::pow(u(rng), 1.0 / (alpha + 1.0)));
  for (int k = 0; k < 5000; ++k) x.push_back(1.0 + 3.0 * u(rng));  // above the mean: not fitted
  const LawFit fit = fit_power_law_below_mean(log_binned_distribution(x, 5));
  ASSERT_TRUE(fit.ok) << fit.problem;
  EXPECT_DOUBLE_EQ(fit.to, 1.0);
  EXPECT_GT(fit.bins, 5u);
  EXPECT_LT(std::abs(fit.value - alpha), 3.0 * fit.error) << fit.value << " +- " << fit.error;
  EXPECT_LT(fit.error, 0.05);
}

TEST(NetworkForceStatistics, FrictionMobilisationOfHandBuiltContacts) {
  // mu_s = 0.5: |F_t| / (mu_s |F_n|) = 0.2, 0.5, 0.9995 (sliding within 1e-3), 1 (sliding).
  const double mu = 0.5;
  Frame f = simple_cubic_block(6, 1, 1, 0.01);
  const double fn = 2.0;
  const double m[4] = {0.2, 0.5, 0.9995, 1.0};
  for (std::size_t k = 0; k < 4; ++k) {
    f.contacts.push_back(pair_contact(f, k, k + 1, fn, Vec3(0, m[k] * mu * fn, 0)));
  }
  f.contacts.push_back(pair_contact(f, 4, 5, 0.0, Vec3(0, 0.1, 0)));  // no normal force: no m
  const FrictionMobilisation fm = friction_mobilisation(build_contact_list(f, NetworkRegion::all()), mu);
  EXPECT_EQ(fm.contacts, 4u);
  EXPECT_EQ(fm.sliding, 2u);
  EXPECT_DOUBLE_EQ(fm.sliding_share, 0.5);
  EXPECT_NEAR(fm.mean, (0.2 + 0.5 + 0.9995 + 1.0) / 4, 1e-14);
  ASSERT_EQ(fm.bins.size(), 21u);
  EXPECT_EQ(fm.bins[4].count, 1u);   // [0.20, 0.25)
  EXPECT_EQ(fm.bins[10].count, 1u);  // [0.50, 0.55)
  EXPECT_EQ(fm.bins[19].count, 1u);  // [0.95, 1)
  EXPECT_EQ(fm.bins[20].count, 1u);  // at the limit
  EXPECT_THROW(friction_mobilisation(build_contact_list(f, NetworkRegion::all()), 0.0), std::invalid_argument);
}

// m_r = |M| / (mu_r |F_n|) on hand-built contacts: mu_r = 5e-5 m and |F_n| = 0.4 N bound the
// torque at 2e-5 N m, so torques 0, 5e-6, 1e-5 and 2e-5 N m give 0, 0.25, 0.5 and 1 (at the
// limit); a contact without normal force is left out; the larger of the two spheres' torques counts.
TEST(RollingMobilisation, TorqueOverItsBoundBinnedAndAtTheLimit) {
  NetworkContactList list;
  for (const double torque : {0.0, 5e-6, 1e-5, 2e-5}) {
    PairContact p;
    p.normal_force = Vec3(0.0, 0.0, -0.4);
    p.rolling_torque = Vec3(0.0, torque, 0.0);
    list.pairs.push_back(p);
  }
  PairContact open;
  open.rolling_torque = Vec3(1.0, 0.0, 0.0);
  list.pairs.push_back(open);
  // The constant torque acts on the sphere that turns: here only the second one (0.5 of the bound).
  PairContact second;
  second.normal_force = Vec3(0.0, 0.0, -0.4);
  second.rolling_torque_j = Vec3(1e-5, 0.0, 0.0);
  list.pairs.push_back(second);
  const RollingMobilisation m = rolling_mobilisation(list, 5e-5, 1e-3, 4);
  EXPECT_EQ(m.contacts, 5u);
  EXPECT_EQ(m.at_limit, 1u);
  EXPECT_DOUBLE_EQ(m.at_limit_share, 0.2);
  EXPECT_NEAR(m.mean, (0.0 + 0.25 + 0.5 + 1.0 + 0.5) / 5.0, 1e-12);
  ASSERT_EQ(m.bins.size(), 5u);  // [0, .25) [.25, .5) [.5, .75) [.75, 1) [1, inf)
  const std::vector<std::size_t> counts{1, 1, 2, 0, 1};
  for (std::size_t k = 0; k < counts.size(); ++k) EXPECT_EQ(m.bins[k].count, counts[k]) << "bin " << k;
  EXPECT_THROW(rolling_mobilisation(list, 5e-5, 1.0), std::invalid_argument);
  EXPECT_THROW(rolling_mobilisation(list, 0.0), std::invalid_argument);
}

// At the limit within the tolerance: m_r = 0.9995 counts as rolling with 1e-3, not with 1e-4.
TEST(RollingMobilisation, TheToleranceDecidesWhatIsAtTheLimit) {
  NetworkContactList list;
  PairContact p;
  p.normal_force = Vec3(0.0, 0.0, -1.0);
  p.rolling_torque = Vec3(0.9995 * 5e-5, 0.0, 0.0);
  list.pairs.push_back(p);
  EXPECT_EQ(rolling_mobilisation(list, 5e-5, 1e-3).at_limit, 1u);
  EXPECT_EQ(rolling_mobilisation(list, 5e-5, 1e-4).at_limit, 0u);
}
