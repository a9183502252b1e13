#include "sim/scene/size_distribution.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include <gsl/gsl_cdf.h>

namespace sandpile {
namespace {

// A normal mass law has no closed-form number CDF: its range is cut into this many pieces, on
// each of which the normal density is taken as constant (its d^-3 weight is kept exactly). At
// 3 sd either side that is 0.0015 sd per piece; the CDF is off by far less than a KS test of
// millions of draws could see.
constexpr int kNormalMassPieces = 4096;

bool is_gaussian(SizeLaw law) { return law == SizeLaw::normal || law == SizeLaw::lognormal; }

// The stated law's centre and spread in the variable it is normal in (d, or ln d).
double centre_of(const SizeDistributionSpec& s) { return s.law == SizeLaw::lognormal ? std::log(s.d50) : s.mean; }
double spread_of(const SizeDistributionSpec& s) { return s.law == SizeLaw::lognormal ? s.sigma : s.sd; }
double variable_of(const SizeDistributionSpec& s, double d) { return s.law == SizeLaw::lognormal ? std::log(d) : d; }

// P(z_lo < Z < z_hi) for a standard normal Z, through the tail where P has its digits.
double normal_probability(double z_lo, double z_hi) {
  if (z_lo > 0.0) return gsl_cdf_ugaussian_Q(z_lo) - gsl_cdf_ugaussian_Q(z_hi);
  return gsl_cdf_ugaussian_P(z_hi) - gsl_cdf_ugaussian_P(z_lo);
}

// The mass passing a size, a sieve table interpolated linearly in ln d (0 below it, 1 above).
double sieve_passing(const std::vector<SieveRow>& rows, double d) {
  if (rows.empty() || d <= rows.front().size) return rows.empty() ? 0.0 : rows.front().passing;
  for (std::size_t k = 1; k < rows.size(); ++k) {
    if (d > rows[k].size) continue;
    const SieveRow &a = rows[k - 1], &b = rows[k];
    const double t = std::log(d / a.size) / std::log(b.size / a.size);
    return a.passing + t * (b.passing - a.passing);
  }
  return rows.back().passing;
}

// The size at which the mass passing reaches one half.
double sieve_median(const std::vector<SieveRow>& rows) {
  for (std::size_t k = 1; k < rows.size(); ++k) {
    const SieveRow &a = rows[k - 1], &b = rows[k];
    if (b.passing < 0.5) continue;
    if (b.passing == 0.5) return b.size;
    const double t = (0.5 - a.passing) / (b.passing - a.passing);
    return a.size * std::exp(t * std::log(b.size / a.size));
  }
  return rows.empty() ? 0.0 : rows.back().size;
}

// x^q for the exponents the pieces use, with IEEE operations where there is one (so those sizes
// round alike on every machine).
double power_of(double x, int q) {
  switch (q) {
    case 1: return x;
    case -2: return 1.0 / (x * x);
    case -3: return 1.0 / (x * x * x);
    default: return std::pow(x, double(q));
  }
}
double root_of(double y, int q) {  // the x with power_of(x, q) = y
  switch (q) {
    case 1: return y;
    case -2: return 1.0 / std::sqrt(y);
    case -3: return 1.0 / std::cbrt(y);
    default: return std::pow(y, 1.0 / double(q));
  }
}

// The integral of d^power over [lo, hi].
double power_integral(double lo, double hi, int power) {
  const int q = power + 1;  // never 0: the powers are 0, -3 and -4
  return (power_of(hi, q) - power_of(lo, q)) / double(q);
}

// The d in [lo, hi] below which a fraction v of the integral of d^power over [lo, hi] lies.
double power_inverse(double lo, double hi, int power, double v) {
  const int q = power + 1;
  const double a = power_of(lo, q), b = power_of(hi, q);
  return std::clamp(root_of(a + v * (b - a), q), lo, hi);
}

std::string format_range(const SizeRange& r) {
  std::ostringstream s;
  s << "[" << r.min << ", " << r.max << "] m";
  return s.str();
}

}  // namespace

SizeRange truncation(const SizeDistributionSpec& s) {
  SizeRange r;
  switch (s.law) {
    case SizeLaw::lognormal:
      r = {s.d50 * std::exp(-kDefaultTruncationSigmas * s.sigma), s.d50 * std::exp(kDefaultTruncationSigmas * s.sigma)};
      break;
    case SizeLaw::normal:
      r = {s.mean - kDefaultTruncationSigmas * s.sd, s.mean + kDefaultTruncationSigmas * s.sd};
      break;
    case SizeLaw::uniform:
      break;  // min and max are the law
    case SizeLaw::sieve:
      if (!s.sieve.empty()) r = {s.sieve.front().size, s.sieve.back().size};
      break;
  }
  // A sieve table holds no mass beyond its sizes, so a wider min or max changes nothing there.
  if (s.min) r.min = s.law == SizeLaw::sieve ? std::max(*s.min, r.min) : *s.min;
  if (s.max) r.max = s.law == SizeLaw::sieve ? std::min(*s.max, r.max) : *s.max;
  return r;
}

double stated_diameter(const SizeDistributionSpec& s) {
  switch (s.law) {
    case SizeLaw::lognormal: return s.d50;
    case SizeLaw::normal: return s.mean;
    case SizeLaw::uniform: return 0.5 * (s.min.value_or(0.0) + s.max.value_or(0.0));
    case SizeLaw::sieve: return sieve_median(s.sieve);
  }
  return 0.0;
}

std::optional<SizeProblem> find_problem(const SizeDistributionSpec& s) {
  if (s.law == SizeLaw::uniform && (!s.min || !s.max)) {
    return SizeProblem{s.min ? "max" : "min", "missing: the uniform law's bounds min and max (m)"};
  }
  const SizeRange r = truncation(s);
  if (!(r.min > 0.0) && !s.min && is_gaussian(s.law)) {
    std::ostringstream e;
    if (s.law == SizeLaw::normal) {
      e << "small enough that the default truncation at mean - " << kDefaultTruncationSigmas << " sd (" << r.min
        << " m) stays above 0, or give min > 0";
      return SizeProblem{"sd", e.str()};
    }
    e << "small enough that the default truncation at d50 exp(-" << kDefaultTruncationSigmas
      << " sigma) is a diameter above 0, or give min > 0";
    return SizeProblem{"sigma", e.str()};
  }
  if (!(r.min > 0.0)) return SizeProblem{"min", "a positive diameter (m)"};
  if (!(r.min < r.max)) {
    std::ostringstream e;
    e << "a truncation with max above min; they give " << format_range(r);
    if (s.law == SizeLaw::sieve) e << " within the table's sizes";
    return SizeProblem{s.max ? "max" : "min", e.str()};
  }
  double held = 1.0;
  if (is_gaussian(s.law)) {
    const double c = centre_of(s), w = spread_of(s);
    held = normal_probability((variable_of(s, r.min) - c) / w, (variable_of(s, r.max) - c) / w);
  } else if (s.law == SizeLaw::sieve) {
    held = sieve_passing(s.sieve, r.max) - sieve_passing(s.sieve, r.min);
  }
  if (!(held > 1e-9)) {
    std::ostringstream e;
    e << "min and max that keep some of the distribution; " << format_range(r) << " holds a fraction " << held
      << " of it";
    return SizeProblem{s.min ? "min" : "max", e.str()};
  }
  return std::nullopt;
}

const char* law_name(SizeLaw law) {
  switch (law) {
    case SizeLaw::uniform: return "uniform";
    case SizeLaw::normal: return "normal";
    case SizeLaw::lognormal: return "lognormal";
    case SizeLaw::sieve: return "sieve";
  }
  return "?";
}

const char* measure_name(SizeMeasure by) { return by == SizeMeasure::mass ? "mass" : "number"; }

std::string describe(const SizeDistributionSpec& s) {
  std::ostringstream out;
  const SizeRange r = truncation(s);
  switch (s.law) {
    case SizeLaw::lognormal:
      out << "lognormal by " << measure_name(s.by) << ": d50 = " << s.d50 << " m, sigma = " << s.sigma
          << " (of ln d), truncated to " << format_range(r);
      break;
    case SizeLaw::normal:
      out << "normal by " << measure_name(s.by) << ": mean = " << s.mean << " m, sd = " << s.sd
          << " m, truncated to " << format_range(r);
      break;
    case SizeLaw::uniform:
      out << "uniform by " << measure_name(s.by) << " on " << format_range(r);
      break;
    case SizeLaw::sieve:
      out << "sieve table by mass (passing interpolated linearly in ln d): [";
      for (std::size_t k = 0; k < s.sieve.size(); ++k) {
        out << (k ? ", " : "") << "[" << s.sieve[k].size << ", " << s.sieve[k].passing << "]";
      }
      out << "], d50 = " << stated_diameter(s) << " m, truncated to " << format_range(r);
      break;
  }
  return out.str();
}

NumberSizeLaw::NumberSizeLaw(const SizeDistributionSpec& s) : range_(truncation(s)) {
  const bool by_mass = s.by == SizeMeasure::mass || s.law == SizeLaw::sieve;
  if (s.law == SizeLaw::lognormal || (s.law == SizeLaw::normal && !by_mass)) {
    // A lognormal mass law is the number law lognormal(mu - 3 sigma^2, sigma): d^3 times the
    // number density shifts the log-mean by 3 sigma^2. The truncation is of d, the same for both.
    Gaussian g;
    g.of_log = s.law == SizeLaw::lognormal;
    g.sd = spread_of(s);
    g.mean = centre_of(s) - (g.of_log && by_mass ? 3.0 * s.sigma * s.sigma : 0.0);
    g.z_lo = (variable_of(s, range_.min) - g.mean) / g.sd;
    g.z_hi = (variable_of(s, range_.max) - g.mean) / g.sd;
    gaussian_ = g;
    return;
  }
  std::vector<Piece> pieces;
  if (s.law == SizeLaw::uniform) {
    pieces.push_back({range_.min, range_.max, 0.0, 1.0, by_mass ? -3 : 0});
  } else if (s.law == SizeLaw::normal) {
    const double width = (range_.max - range_.min) / kNormalMassPieces;
    auto weight = [&](double d) {
      const double z = (d - s.mean) / s.sd;
      return std::exp(-0.5 * z * z) / (d * d * d);
    };
    for (int k = 0; k < kNormalMassPieces; ++k) {
      const double lo = range_.min + k * width;
      const double hi = k + 1 == kNormalMassPieces ? range_.max : range_.min + (k + 1) * width;
      // Simpson's rule: the number in the piece, d^-3 times the normal density.
      const double share = (hi - lo) / 6.0 * (weight(lo) + 4.0 * weight(0.5 * (lo + hi)) + weight(hi));
      pieces.push_back({lo, hi, 0.0, share, -3});
    }
  } else {  // sieve
    // Mass passing linear in ln d: a mass density dF/dd = g / d on each interval, so a number
    // density g d^-4, with g = (F_b - F_a) / ln(d_b / d_a).
    for (std::size_t k = 1; k < s.sieve.size(); ++k) {
      const SieveRow &a = s.sieve[k - 1], &b = s.sieve[k];
      const double lo = std::max(a.size, range_.min), hi = std::min(b.size, range_.max);
      if (!(lo < hi) || !(b.passing > a.passing)) continue;
      const double g = (b.passing - a.passing) / std::log(b.size / a.size);
      pieces.push_back({lo, hi, 0.0, g * power_integral(lo, hi, -4), -4});
    }
  }
  double total = 0.0;
  for (const Piece& p : pieces) total += p.share;
  double before = 0.0;
  for (Piece& p : pieces) {
    p.share /= total;
    p.before = before;
    before += p.share;
  }
  pieces_ = std::move(pieces);
}

double NumberSizeLaw::quantile(double u) const {
  if (!gaussian_) return piece_quantile(u);
  const Gaussian& g = *gaussian_;
  // Through the lower tail, where P(z) has its digits: a range above the median is mirrored.
  double z;
  if (g.z_lo > 0.0) {
    const double q_lo = gsl_cdf_ugaussian_Q(g.z_lo), q_hi = gsl_cdf_ugaussian_Q(g.z_hi);
    z = gsl_cdf_ugaussian_Qinv(q_lo - u * (q_lo - q_hi));
  } else {
    const double p_lo = gsl_cdf_ugaussian_P(g.z_lo), p_hi = gsl_cdf_ugaussian_P(g.z_hi);
    z = gsl_cdf_ugaussian_Pinv(p_lo + u * (p_hi - p_lo));
  }
  const double x = g.mean + g.sd * std::clamp(z, g.z_lo, g.z_hi);
  return std::clamp(g.of_log ? std::exp(x) : x, range_.min, range_.max);
}

double NumberSizeLaw::piece_quantile(double u) const {
  // The last piece starting at or below u.
  auto it = std::upper_bound(pieces_.begin(), pieces_.end(), u, [](double v, const Piece& p) { return v < p.before; });
  const Piece& p = it == pieces_.begin() ? *it : *std::prev(it);
  const double v = p.share > 0.0 ? std::clamp((u - p.before) / p.share, 0.0, 1.0) : 0.0;
  return power_inverse(p.lo, p.hi, p.power, v);
}

}  // namespace sandpile
