// Size distributions of the random fill ([particles] size_distribution): the sampled sizes
// against the CDFs of the laws, derived here from the laws' definitions (not from the code), by
// number and by mass; a sieve table's mass fractions; the truncation. Then the chain from the
// scene file: the keys read back, the container in units of d50, --set on the inline table, the
// fill without overlap, its volume guard, and the time step of the smallest drawn sphere.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <memory>
#include <numbers>
#include <random>
#include <sstream>
#include <vector>

#include "sim/physics/time_step.hpp"
#include "sim/scene/random_fill.hpp"
#include "sim/scene/scene_error.hpp"
#include "sim/scene/scene_overrides.hpp"
#include "sim/scene/scene_parser.hpp"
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

// ---- The chain from the scene file: parser, fill, time step, skin ----

namespace {

std::string base_scene_text() {
  std::ifstream in(std::filesystem::path(SANDPILE_SOURCE_DIR) / "data/scenes/zhou2001_base.toml");
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

// The base scene with its `diameter = ...` line replaced by `replacement`.
std::string base_scene_with(const std::string& replacement) {
  std::string text = base_scene_text();
  const std::size_t at = text.find("diameter = 0.010");
  text.replace(at, text.find('\n', at) - at, replacement);
  return text;
}

// A scene without a container: `count` spheres of the distribution in the box [0, side]^3.
std::string box_scene(std::size_t count, double side, const std::string& distribution) {
  std::ostringstream s;
  s << "[run]\nend_time = 0.1\nseed = 5\n"
    << "[material]\ndensity = 2500.0\nyoungs_modulus = 2.16e6\npoisson_ratio = 0.3\n"
    << "[contact.particle_particle]\nsliding_friction = 0.4\nrolling_friction = 5e-5\ndamping = 0.4\n"
    << "[contact.particle_wall]\nsliding_friction = 0.4\nrolling_friction = 5e-5\ndamping = 0.4\n"
    << "[gravity]\nacceleration = [0.0, 0.0, -9.81]\n"
    << "[particles]\ncount = " << count << "\nregion_min = [0, 0, 0]\nregion_max = [" << side << ", " << side << ", "
    << side << "]\nsize_distribution = " << distribution << "\n"
    << "[output]\ninterval = 0.1\n";
  return s.str();
}

}  // namespace

TEST(SizeDistributionScene, ParserReadsTheKeysAndSizesTheContainerInD50) {
  const Scene s = parse_scene(
      base_scene_with(R"(size_distribution = { law = "lognormal", d50 = 0.012, sigma = 0.2, by = "mass" })"), "log.toml");
  ASSERT_TRUE(s.fill && s.fill->size_distribution);
  const SizeDistributionSpec& d = *s.fill->size_distribution;
  EXPECT_EQ(d.law, SizeLaw::lognormal);
  EXPECT_EQ(d.by, SizeMeasure::mass);
  EXPECT_EQ(d.d50, 0.012);
  EXPECT_EQ(d.sigma, 0.2);
  EXPECT_FALSE(d.min || d.max);
  EXPECT_EQ(s.fill->diameter, 0.012);
  // width = 40 d: the side walls at +-20 d50; the plate top at 20 d50.
  double right = 0.0;
  for (const Wall& w : s.walls) right = std::max(right, w.point.x());
  EXPECT_NEAR(right, 20 * 0.012, 1e-15);
  EXPECT_NEAR(s.heap_region->plate_top, 20 * 0.012, 1e-15);
  // The skin is 0.3 of the largest diameter the distribution allows, d50 e^(3 sigma).
  EXPECT_NEAR(s.largest_diameter(), 0.012 * std::exp(0.6), 1e-15);
  EXPECT_NEAR(s.neighbor_skin, 0.3 * 0.012 * std::exp(0.6), 1e-15);
}

TEST(SizeDistributionScene, ParserReadsASieveTableAsATable) {
  std::string text = base_scene_with("");
  const std::size_t after_count = text.find('\n', text.find("count = 2000")) + 1;
  text.insert(after_count, "[particles.size_distribution]\nsieve = [[0.004, 0.0], [0.008, 0.5], [0.016, 1.0]]\nmax = 0.012\n");
  const Scene s = parse_scene(text, "sieve.toml");
  ASSERT_TRUE(s.fill && s.fill->size_distribution);
  const SizeDistributionSpec& d = *s.fill->size_distribution;
  EXPECT_EQ(d.law, SizeLaw::sieve);
  EXPECT_EQ(d.by, SizeMeasure::mass);
  ASSERT_EQ(d.sieve.size(), 3u);
  EXPECT_EQ(d.sieve[1].size, 0.008);
  EXPECT_EQ(d.sieve[1].passing, 0.5);
  EXPECT_EQ(*d.max, 0.012);
  EXPECT_EQ(s.fill->diameter, 0.008);  // 50% passing
  EXPECT_EQ(s.largest_diameter(), 0.012);
}

TEST(SizeDistributionScene, SetReachesKeysOfTheInlineTable) {
  const std::string text =
      base_scene_with(R"(size_distribution = { law = "lognormal", d50 = 0.01, sigma = 0.2, by = "mass" })");
  const std::string edited = apply_overrides(
      text, "log.toml", {parse_override("particles.size_distribution.sigma=0.3"),
                         parse_override("particles.size_distribution.min=0.006")});
  const Scene s = parse_scene(edited, "log.toml");
  ASSERT_TRUE(s.fill && s.fill->size_distribution);
  EXPECT_EQ(s.fill->size_distribution->sigma, 0.3);
  EXPECT_EQ(s.fill->size_distribution->min, 0.006);  // added to the inline table
  EXPECT_EQ(s.fill->size_distribution->by, SizeMeasure::mass);
  EXPECT_EQ(s.fill->size_distribution->d50, 0.01);
}

TEST(SizeDistributionScene, FillPlacesPolydisperseSpheresWithoutOverlapInsideTheRegion) {
  const double side = 0.12;
  const Scene s = parse_scene(
      box_scene(400, side, R"({ law = "lognormal", d50 = 0.01, sigma = 0.3, by = "mass" })"), "box.toml");
  const auto spheres = initial_particles(s);
  ASSERT_EQ(spheres.size(), 400u);
  // Ids in drawn order: the k-th sphere has the k-th size drawn from the seed's engine.
  const NumberSizeLaw law(*s.fill->size_distribution);
  std::mt19937_64 engine(s.seed);
  double smallest = 1.0, largest = 0.0;
  for (std::size_t k = 0; k < spheres.size(); ++k) {
    EXPECT_EQ(spheres[k].diameter, law.quantile(unit_uniform(engine))) << k;
    smallest = std::min(smallest, spheres[k].diameter);
    largest = std::max(largest, spheres[k].diameter);
  }
  EXPECT_GT(largest / smallest, 2.0);  // exp(6 sigma) = 6 at most: several sizes
  for (std::size_t i = 0; i < spheres.size(); ++i) {
    const double ri = 0.5 * spheres[i].diameter;
    for (int a = 0; a < 3; ++a) {
      EXPECT_GE(spheres[i].position[a] - ri, 0.0) << i;
      EXPECT_LE(spheres[i].position[a] + ri, side) << i;
    }
    for (std::size_t j = i + 1; j < spheres.size(); ++j) {
      ASSERT_GE((spheres[i].position - spheres[j].position).norm(), ri + 0.5 * spheres[j].diameter) << i << ", " << j;
    }
  }
}

TEST(SizeDistributionScene, FillInTheContainerKeepsEverySphereInside) {
  const Scene s = parse_scene(
      base_scene_with(R"(size_distribution = { law = "uniform", min = 0.006, max = 0.016 })"), "uniform.toml");
  const double d = 0.011, half_width = 20 * d, thickness = 4 * d, plate = 20 * d, top = 60 * d;
  for (const ParticleSpec& p : initial_particles(s)) {
    const double r = 0.5 * p.diameter;
    ASSERT_GE(p.position.x() - r, -half_width - 1e-15);
    ASSERT_LE(p.position.x() + r, half_width + 1e-15);
    ASSERT_GE(p.position.y() - r, -1e-15);
    ASSERT_LE(p.position.y() + r, thickness + 1e-15);
    ASSERT_GE(p.position.z() - r, plate - 1e-15);  // fill_clearance 0.5 d: a sphere may touch the plate
    ASSERT_LE(p.position.z() + r, top + 1e-15);
  }
}

// The guard against overfilling counts the drawn volumes, not count spheres of d50.
TEST(SizeDistributionScene, FillFractionGuardUsesTheDrawnVolumes) {
  // Lognormal by mass, sigma = 0.5: the mean volume by number is d50^3 exp(-4.5 sigma^2) = 0.32 of
  // a d50 sphere's, so 0.45 counted in d50 spheres is about 0.15: it fits.
  const double d50_volume = std::numbers::pi * 1e-6 / 6.0;
  const double loose_side = std::cbrt(500 * d50_volume / 0.45);
  EXPECT_NO_THROW(initial_particles(parse_scene(
      box_scene(500, loose_side, R"({ law = "lognormal", d50 = 0.01, sigma = 0.5, by = "mass" })"), "loose.toml")));
  // Uniform by number on [0.01, 0.03]: mean d^3 = (b^4 - a^4) / (4 (b - a)) = 1e-5 m^3, 1.25 times
  // d50^3 = 8e-6: 0.26 counted in d50 spheres is 0.325, above the 0.30 limit.
  const double d50 = 0.02, v50 = std::numbers::pi * d50 * d50 * d50 / 6.0;
  const double side = std::cbrt(2000 * v50 / 0.26);
  try {
    initial_particles(parse_scene(box_scene(2000, side, R"({ law = "uniform", min = 0.01, max = 0.03 })"), "dense.toml"));
    FAIL() << "a fill of 0.325 was accepted";
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("they would fill 0.3"), std::string::npos) << e.what();
  }
}

// The time step is set by the smallest sphere drawn, not by d50 nor by a listed sphere.
TEST(SizeDistributionScene, TimeStepUsesTheSmallestDrawnSphere) {
  std::string text = box_scene(300, 0.12, R"({ law = "lognormal", d50 = 0.01, sigma = 0.3 })");
  text += "[[particles.list]]\nposition = [0.5, 0.5, 0.5]\ndiameter = 0.02\n";
  const Scene s = parse_scene(text, "box.toml");
  const auto spheres = initial_particles(s);
  double smallest = 1.0;
  for (std::size_t k = 1; k < spheres.size(); ++k) smallest = std::min(smallest, spheres[k].diameter);
  ASSERT_LT(smallest, 0.009);
  const TimeStepChoice c = choose_time_step(s, spheres);
  // T_R = pi R sqrt(rho / G) / (0.1631 nu + 0.8766), G = E / (2 (1 + nu)).
  const double R = 0.5 * smallest, G = 2.16e6 / 2.6;
  EXPECT_NEAR(c.rayleigh_time, std::numbers::pi * R * std::sqrt(2500.0 / G) / (0.1631 * 0.3 + 0.8766), 1e-18);
  // t_c = 2.87 (m*^2 / (R* E*^2 v))^(1/5) for two of the smallest: m* = m / 2, R* = R / 2.
  const double m = 2500.0 * std::numbers::pi * std::pow(smallest, 3) / 6.0, E_star = 2.16e6 / (2 * (1 - 0.09));
  const double t_c = 2.87 * std::pow((0.25 * m * m) / (0.5 * R * E_star * E_star * c.impact_speed), 0.2);
  EXPECT_NEAR(c.contact_duration, t_c, 1e-12 * t_c);
}
