#include "analysis/axisymmetric_heap.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include <gsl/gsl_statistics_double.h>

namespace sandpile {
namespace {

void require_bin_width(double bin_width) {
  if (!(bin_width > 0.0)) throw std::invalid_argument("profile bin width must be positive");
}

double from_axis(const HeapAxis& axis, const Vec3& x) { return std::hypot(x.x() - axis.x, x.y() - axis.y); }

bool on_base(const HeapAxis& axis, const Vec3& x) {
  return x.z() > axis.base && from_axis(axis, x) <= axis.edge_radius;
}

}  // namespace

double heap_edge_radius(const Frame& frame, const HeapAxis& axis, double bin_width) {
  require_bin_width(bin_width);
  if (std::isfinite(axis.edge_radius)) return axis.edge_radius;
  double farthest = 0.0;
  bool any = false;
  for (std::size_t i = 0; i < frame.size(); ++i) {
    if (!on_base(axis, frame.position[i])) continue;
    farthest = std::max(farthest, from_axis(axis, frame.position[i]) + frame.radius[i]);
    any = true;
  }
  return any ? std::ceil(farthest / bin_width - 1e-9) * bin_width : 0.0;
}

SurfaceProfile radial_profile(const Frame& frame, const HeapAxis& axis, double bin_width) {
  require_bin_width(bin_width);
  SurfaceProfile profile;
  profile.bin_width = bin_width;
  const double edge = heap_edge_radius(frame, axis, bin_width);
  const std::size_t rings = profile_bin_count(edge, bin_width, "from the heap's axis to its edge");
  // Ring k is cut into cells about bin_width long round it (at least one, at the axis).
  std::vector<std::size_t> first_cell(rings + 1, 0);
  for (std::size_t k = 0; k < rings; ++k) {
    const double middle = (double(k) + 0.5) * bin_width;
    const auto cells = std::max<std::size_t>(1, std::size_t(std::lround(2.0 * std::numbers::pi * middle / bin_width)));
    first_cell[k + 1] = first_cell[k] + cells;
  }
  std::vector<double> highest(first_cell[rings], -1.0);
  for (std::size_t i = 0; i < frame.size(); ++i) {
    const Vec3& x = frame.position[i];
    if (!on_base(axis, x)) continue;
    ++profile.heap_particles;
    const double top = x.z() + frame.radius[i] - axis.base;
    profile.heap_height = std::max(profile.heap_height, top);
    const double r = from_axis(axis, x);
    const auto ring = std::size_t(r / bin_width);
    if (ring >= rings) continue;
    const std::size_t cells = first_cell[ring + 1] - first_cell[ring];
    const double turn = std::atan2(x.y() - axis.y, x.x() - axis.x) / (2.0 * std::numbers::pi) + 0.5;  // [0, 1]
    const std::size_t cell = first_cell[ring] + std::min(cells - 1, std::size_t(turn * double(cells)));
    highest[cell] = std::max(highest[cell], top);
  }
  // From the edge inwards, as the slot's sides run.
  for (std::size_t k = rings; k-- > 0;) {
    double sum = 0.0;
    int filled = 0;
    for (std::size_t c = first_cell[k]; c < first_cell[k + 1]; ++c) {
      if (highest[c] < 0.0) continue;  // no sphere there: as the slot drops an empty bin
      sum += highest[c];
      ++filled;
    }
    if (filled == 0) continue;
    const double middle = (double(k) + 0.5) * bin_width;
    profile.left.push_back({edge - middle, middle, sum / filled});
  }
  return profile;
}

SurfaceProfile silhouette_profile(const Frame& frame, const HeapAxis& axis, double azimuth_radians,
                                  double bin_width) {
  const double edge = heap_edge_radius(frame, axis, bin_width);
  // The slot's profile on the frame turned so that the view's horizontal axis is x.
  Frame turned;
  turned.source = frame.source;
  const double c = std::cos(azimuth_radians), s = std::sin(azimuth_radians);
  for (std::size_t i = 0; i < frame.size(); ++i) {
    const Vec3& x = frame.position[i];
    if (!on_base(axis, x)) continue;
    const double along = (x.x() - axis.x) * c + (x.y() - axis.y) * s;
    turned.id.push_back(frame.id[i]);
    turned.position.push_back(Vec3(along, 0.0, x.z()));
    turned.radius.push_back(frame.radius[i]);
  }
  PlateGeometry view;
  view.x_min = -edge;
  view.x_max = edge;
  view.top = axis.base;
  return surface_profile(turned, view, bin_width);
}

AxisymmetricAngle measure_axisymmetric_heap(const Frame& frame, const HeapAxis& axis, double diameter, int azimuths,
                                            AngleMethod method, double bin_width) {
  if (azimuths < 1) throw std::invalid_argument("the silhouette needs at least 1 azimuth");
  const double bin = bin_width > 0.0 ? bin_width : diameter;
  AxisymmetricAngle out;
  out.edge_radius = heap_edge_radius(frame, axis, bin);
  out.radial_profile = radial_profile(frame, axis, bin);
  out.radial = measure_with_sensitivity(out.radial_profile, method, diameter);
  std::vector<double> sides;
  for (int k = 0; k < azimuths; ++k) {
    const double degrees = 180.0 * k / azimuths;
    out.azimuths_degrees.push_back(degrees);
    const SurfaceProfile seen = silhouette_profile(frame, axis, degrees * std::numbers::pi / 180.0, bin);
    out.silhouettes.push_back(measure_with_sensitivity(seen, method, diameter));
    for (const SideFit* side : {&out.silhouettes.back().result.left, &out.silhouettes.back().result.right}) {
      if (side->ok) sides.push_back(side->angle_degrees);
    }
  }
  out.silhouette_sides = int(sides.size());
  if (!sides.empty()) {
    out.silhouette_mean_degrees = gsl_stats_mean(sides.data(), 1, sides.size());
    if (sides.size() > 1) {
      out.silhouette_sd_degrees = gsl_stats_sd_m(sides.data(), 1, sides.size(), out.silhouette_mean_degrees);
      out.silhouette_se_degrees = out.silhouette_sd_degrees / std::sqrt(double(sides.size()));
    }
  }
  return out;
}

}  // namespace sandpile
