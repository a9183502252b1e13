#include "analysis/tail_criteria.hpp"

#include <gsl/gsl_fit.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace sandpile {
namespace {

constexpr std::size_t kMinimumPoints = 3;
// Bin centres lie on odd multiples of half the bin width, and margins and spans given in whole
// diameters meet them exactly but for rounding: a point on a window's boundary is inside it, up to
// this fraction of the length compared (without it, 16.5 d <= 19.5 d - 3 d and a neighbour
// exactly 2 d away were in or out by the last bit of their sums).
constexpr double kOnTheBoundary = 1e-9;

double highest(const std::vector<ProfilePoint>& side) {
  double h = 0.0;
  for (const ProfilePoint& p : side) h = std::max(h, p.height);
  return h;
}

// Distance from the edge of the side's highest point (the first one, if several).
double apex_distance(const std::vector<ProfilePoint>& side) {
  double best = -1.0, at = 0.0;
  for (const ProfilePoint& p : side) {
    if (p.height > best) best = p.height, at = p.distance_from_edge;
  }
  return at;
}

PointRange range_where(const std::vector<ProfilePoint>& side, auto keep) {
  PointRange r{side.size(), side.size()};
  for (std::size_t k = 0; k < side.size(); ++k) {
    if (keep(side[k])) {
      if (r.first == side.size()) r.first = k;
      r.last = k + 1;
    }
  }
  if (r.first == side.size()) return {};
  return r;
}

double slope_of(const std::vector<ProfilePoint>& side, std::size_t first, std::size_t last) {
  std::vector<double> s, h;
  for (std::size_t k = first; k < last; ++k) {
    s.push_back(side[k].distance_from_edge);
    h.push_back(side[k].height);
  }
  if (s.size() < 2 || s.front() == s.back()) return 0.0;
  double c0, c1, cov00, cov01, cov11, residual;
  gsl_fit_linear(s.data(), 1, h.data(), 1, s.size(), &c0, &c1, &cov00, &cov01, &cov11, &residual);
  return c1;
}

double squared_residual_of_line(const std::vector<ProfilePoint>& side, std::size_t first, std::size_t last) {
  std::vector<double> s, h;
  for (std::size_t k = first; k < last; ++k) s.push_back(side[k].distance_from_edge), h.push_back(side[k].height);
  if (s.size() < 2) return 0.0;
  double c0, c1, cov00, cov01, cov11, residual;
  gsl_fit_linear(s.data(), 1, h.data(), 1, s.size(), &c0, &c1, &cov00, &cov01, &cov11, &residual);
  return residual;
}

double squared_residual_of_level(const std::vector<ProfilePoint>& side, std::size_t first, std::size_t last) {
  if (last <= first) return 0.0;
  double mean = 0.0, sum = 0.0;
  for (std::size_t k = first; k < last; ++k) mean += side[k].height;
  mean /= double(last - first);
  for (std::size_t k = first; k < last; ++k) sum += (side[k].height - mean) * (side[k].height - mean);
  return sum;
}

// The foot is the flat layer at the plate edge: the profile up to `top_margin` below the
// side's highest point is split into a level foot and a straight slope at the break that
// leaves the least squared residual (no foot is one of the choices); the slope is fitted from
// `start_shift` beyond that break.
PointRange foot_layer_range(const std::vector<ProfilePoint>& side, double start_shift, double top_margin) {
  const double top = highest(side) - top_margin;
  const double apex = apex_distance(side);
  std::size_t last = 0;
  for (std::size_t k = 0; k < side.size() && side[k].distance_from_edge <= apex; ++k) {
    if (side[k].height <= top) last = k + 1;
  }
  if (last < kMinimumPoints) return {};
  std::size_t best_break = 0;
  double best = 1e300;
  for (std::size_t k = 0; k + kMinimumPoints <= last; ++k) {
    const double r = squared_residual_of_level(side, 0, k) + squared_residual_of_line(side, k, last);
    if (r < best) best = r, best_break = k;
  }
  const double from = side[best_break].distance_from_edge + start_shift;
  std::size_t first = 0;
  while (first < last && side[first].distance_from_edge < from - 1e-12) ++first;
  return {first, last};
}

// The run of points where the local slope (a straight fit over `span` around each point) is at
// least `fraction` of the slope fitted over the run itself: start from the whole side, keep the
// longest contiguous run that qualifies, refit, repeat until the run stops changing.
PointRange slope_run_range(const std::vector<ProfilePoint>& side, double fraction, double span) {
  const std::size_t n = side.size();
  if (n < kMinimumPoints) return {};
  std::vector<double> local(n);
  for (std::size_t k = 0; k < n; ++k) {
    std::size_t a = k, b = k + 1;
    const double reach = 0.5 * span * (1.0 + kOnTheBoundary);
    while (a > 0 && side[k].distance_from_edge - side[a - 1].distance_from_edge <= reach) --a;
    while (b < n && side[b].distance_from_edge - side[k].distance_from_edge <= reach) ++b;
    local[k] = slope_of(side, a, b);
  }
  PointRange run{0, n};
  for (int iteration = 0; iteration < 20; ++iteration) {
    const double reference = slope_of(side, run.first, run.last);
    if (!(reference > 0.0)) return {};
    PointRange best, current;
    for (std::size_t k = 0; k <= n; ++k) {
      if (k < n && local[k] >= fraction * reference) {
        if (current.size() == 0) current = {k, k + 1};
        else current.last = k + 1;
      } else {
        if (current.size() > best.size()) best = current;
        current = {};
      }
    }
    if (best.size() == 0) return {};
    if (best.first == run.first && best.last == run.last) break;
    run = best;
  }
  return run;
}

}  // namespace

const std::vector<AngleMethod>& all_angle_methods() {
  static const std::vector<AngleMethod> methods = {AngleMethod::height_fraction, AngleMethod::apex_distance,
                                                   AngleMethod::foot_layer, AngleMethod::slope_run};
  return methods;
}

std::string method_name(AngleMethod method) {
  switch (method) {
    case AngleMethod::height_fraction: return "height_fraction";
    case AngleMethod::apex_distance: return "apex_distance";
    case AngleMethod::foot_layer: return "foot_layer";
    case AngleMethod::slope_run: return "slope_run";
  }
  return "";
}

AngleMethod method_from_name(const std::string& name) {
  for (AngleMethod m : all_angle_methods()) {
    if (method_name(m) == name) return m;
  }
  throw std::invalid_argument("unknown angle method \"" + name +
                              "\" (height_fraction, apex_distance, foot_layer or slope_run)");
}

std::string describe(AngleMethod method, const MethodParameters& p) {
  std::ostringstream s;
  switch (method) {
    case AngleMethod::height_fraction:
      s << "points between " << p.a * 100 << "% and " << p.b * 100 << "% of each side's height";
      break;
    case AngleMethod::apex_distance:
      s << "points from " << p.a << " d off the plate edge to " << p.b << " d short of each side's highest point";
      break;
    case AngleMethod::foot_layer:
      s << "points from the end of the level foot layer (a level-plus-line least-squares break, shifted by "
        << p.a << " d) up to " << p.b << " d below each side's highest point";
      break;
    case AngleMethod::slope_run:
      s << "the longest run of points whose local slope (fitted over " << p.b << " d) is at least " << p.a
        << " of the run's fitted slope";
      break;
  }
  return s.str();
}

MethodParameters default_parameters(AngleMethod method) {
  switch (method) {
    case AngleMethod::height_fraction: return {0.2, 0.8};
    case AngleMethod::apex_distance: return {2.0, 3.0};
    case AngleMethod::foot_layer: return {0.0, 1.5};
    case AngleMethod::slope_run: return {0.5, 4.0};
  }
  return {};
}

std::vector<MethodParameters> sensitivity_parameters(AngleMethod method) {
  const MethodParameters d = default_parameters(method);
  // Steps chosen so each neighbour is a comparable change of the criterion: 0.1 of the height,
  // one bin (1 d), 1 d of start or height, 0.15 of the slope and 2 d of local span.
  double step_a = 0.1, step_b = 0.1;
  switch (method) {
    case AngleMethod::height_fraction: step_a = 0.1, step_b = 0.1; break;
    case AngleMethod::apex_distance: step_a = 1.0, step_b = 1.0; break;
    case AngleMethod::foot_layer: step_a = 1.0, step_b = 1.0; break;
    case AngleMethod::slope_run: step_a = 0.15, step_b = 2.0; break;
  }
  std::vector<MethodParameters> out;
  for (int i = -1; i <= 1; ++i) {
    for (int j = -1; j <= 1; ++j) out.push_back({d.a + i * step_a, d.b + j * step_b});
  }
  return out;
}

PointRange fit_range(const std::vector<ProfilePoint>& side, AngleMethod method, const MethodParameters& p,
                     double diameter) {
  switch (method) {
    case AngleMethod::height_fraction: {
      const double h = highest(side);
      return range_where(side, [&](const ProfilePoint& q) { return q.height >= p.a * h && q.height <= p.b * h; });
    }
    case AngleMethod::apex_distance: {
      const double apex = apex_distance(side), slack = kOnTheBoundary * diameter;
      return range_where(side, [&](const ProfilePoint& q) {
        return q.distance_from_edge >= p.a * diameter - slack && q.distance_from_edge <= apex - p.b * diameter + slack;
      });
    }
    case AngleMethod::foot_layer: return foot_layer_range(side, p.a * diameter, p.b * diameter);
    case AngleMethod::slope_run: return slope_run_range(side, p.a, p.b * diameter);
  }
  return {};
}

AngleResult measure_angle(const SurfaceProfile& profile, AngleMethod method, const MethodParameters& p,
                          double diameter) {
  auto fit = [&](std::vector<ProfilePoint> side) {
    // The alpha-shape profile lists spheres in any order: the criteria walk from the edge inwards.
    std::stable_sort(side.begin(), side.end(),
                     [](const ProfilePoint& a, const ProfilePoint& b) { return a.distance_from_edge < b.distance_from_edge; });
    const PointRange r = fit_range(side, method, p, diameter);
    std::vector<ProfilePoint> kept;
    for (std::size_t k = r.first; k < r.last; ++k) {
      // height_fraction and apex_distance select by value, not by run: keep only qualifying points.
      if (method == AngleMethod::height_fraction) {
        const double h = highest(side);
        if (side[k].height < p.a * h || side[k].height > p.b * h) continue;
      }
      kept.push_back(side[k]);
    }
    return fit_points(kept, side.empty());
  };
  AngleResult r = combine_sides(fit(profile.left), fit(profile.right), profile.heap_particles);
  r.window.lower = p.a;
  r.window.upper = p.b;
  return r;
}

MeasuredAngle measure_with_sensitivity(const SurfaceProfile& profile, AngleMethod method, double diameter) {
  MeasuredAngle m;
  m.method = method;
  m.result = measure_angle(profile, method, default_parameters(method), diameter);
  double lo = 1e300, hi = -1e300, lo_l = 1e300, hi_l = -1e300, lo_r = 1e300, hi_r = -1e300;
  for (const MethodParameters& p : sensitivity_parameters(method)) {
    AngleResult r = measure_angle(profile, method, p, diameter);
    if (r.ok) lo = std::min(lo, r.angle_degrees), hi = std::max(hi, r.angle_degrees);
    if (r.left.ok) lo_l = std::min(lo_l, r.left.angle_degrees), hi_l = std::max(hi_l, r.left.angle_degrees);
    if (r.right.ok) lo_r = std::min(lo_r, r.right.angle_degrees), hi_r = std::max(hi_r, r.right.angle_degrees);
    m.variants.emplace_back(p, std::move(r));
  }
  m.sensitivity_range_degrees = hi >= lo ? hi - lo : 0.0;
  m.sensitivity_range_left = hi_l >= lo_l ? hi_l - lo_l : 0.0;
  m.sensitivity_range_right = hi_r >= lo_r ? hi_r - lo_r : 0.0;
  return m;
}

}  // namespace sandpile
