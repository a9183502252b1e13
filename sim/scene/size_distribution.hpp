#pragma once
// The sizes of a random fill: `[particles] size_distribution` (docs/SCENE.md). A law (uniform,
// normal, lognormal) or a sieve table, stated by number or by mass, always truncated to a finite
// range of diameters. The scene parser reads the keys into a SizeDistributionSpec; this module
// knows the laws: their default truncation, their d50, and the number distribution that is
// sampled (a mass distribution weighted by d^-3), one uniform number per sphere.
#include <optional>
#include <string>
#include <vector>

namespace sandpile {

enum class SizeLaw { uniform, normal, lognormal, sieve };
// What the law describes: the share of the spheres (number) or of their mass at each size.
enum class SizeMeasure { number, mass };

// One row of a sieve analysis: the fraction of the mass passing a sieve of this size.
struct SieveRow {
  double size = 0.0;     // m
  double passing = 0.0;  // in [0, 1]
};

// The keys as given; which fields a law reads is listed beside each.
struct SizeDistributionSpec {
  SizeLaw law = SizeLaw::lognormal;
  SizeMeasure by = SizeMeasure::number;  // a sieve table is always by mass
  double d50 = 0.0;    // lognormal: the median of the stated measure before truncation, m
  double sigma = 0.0;  // lognormal: the standard deviation of ln d
  double mean = 0.0;   // normal: m (its median too, before truncation)
  double sd = 0.0;     // normal: m
  std::optional<double> min, max;  // truncation, m (uniform: the law's own bounds, both required)
  std::vector<SieveRow> sieve;     // sizes increasing, passing non-decreasing from 0 to 1
};

// Without min or max, a normal or lognormal law is cut this many standard deviations (of d, or of
// ln d) either side of its stated median, and a sieve table at its first and last size.
constexpr double kDefaultTruncationSigmas = 3.0;

struct SizeRange {
  double min = 0.0, max = 0.0;  // m
};

// The diameters every sphere of the fill lies between: min and max where given, else the defaults
// above. max is the largest diameter the fill can have (the neighbour skin is sized from it).
SizeRange truncation(const SizeDistributionSpec& spec);

// The d of the scene (what a [container] is sized in, what analysis bins by): d50 for the
// lognormal, mean for the normal, (min + max) / 2 for the uniform (each the median of the stated
// measure before truncation, and after a truncation symmetric about it), and the size at 50% mass
// passing for a sieve table.
double stated_diameter(const SizeDistributionSpec& spec);

// A spec the parser has read key by key can still be impossible as a whole (a default truncation
// that reaches d <= 0, a range holding none of the distribution): the key to blame and what was
// expected, for TableReader::fail.
struct SizeProblem {
  std::string key;
  std::string expected;
};
std::optional<SizeProblem> find_problem(const SizeDistributionSpec& spec);

const char* law_name(SizeLaw law);
const char* measure_name(SizeMeasure by);
// One line for the run's metadata and log, e.g. "lognormal by mass: d50 = 0.01 m, sigma = 0.2 (of
// ln d), truncated to [0.00549, 0.0182] m".
std::string describe(const SizeDistributionSpec& spec);

// The number distribution of the spheres drawn: the stated law itself by number, or the mass law
// weighted by d^-3 by mass, within the truncation. Built once per fill from a valid spec.
class NumberSizeLaw {
 public:
  explicit NumberSizeLaw(const SizeDistributionSpec& spec);
  // The diameter at which the number CDF reaches u, for u in [0, 1): a sphere's size from one
  // uniform number, so a seed gives the same sizes on every machine. Always within range().
  double quantile(double u) const;
  const SizeRange& range() const { return range_; }

 private:
  // A normal law of x (x = d, or x = ln d for the lognormal) truncated to [z_lo, z_hi] standard
  // deviations: sampled exactly through the inverse normal CDF.
  struct Gaussian {
    bool of_log = false;
    double mean = 0.0, sd = 0.0, z_lo = 0.0, z_hi = 0.0;
  };
  // Elsewhere the number density is a power of d on each piece of the range, d^power times a
  // constant: d^-3 for a uniform mass law, d^-4 on each interval of a sieve table (mass passing
  // linear in ln d), d^-3 times the normal density taken as constant on each of many small
  // pieces for a normal mass law. Each piece inverts exactly.
  struct Piece {
    double lo = 0.0, hi = 0.0;
    double before = 0.0;  // number fraction below lo
    double share = 0.0;   // number fraction within the piece
    int power = 0;
  };
  double piece_quantile(double u) const;

  SizeRange range_;
  std::optional<Gaussian> gaussian_;
  std::vector<Piece> pieces_;
};

}  // namespace sandpile
