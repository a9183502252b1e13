#pragma once
// The angle of a heap that stands round a vertical axis (the lab's lifted cylinder and poured
// cone), two ways. The radial profile: the surface height against distance from the axis, one
// side all the way round, fitted with the slot's criteria from the base's edge inwards. The
// silhouettes: the heap's outline as a camera level with the base sees it from N azimuths, each
// with two sides fitted as the slot's profile is; their mean and spread are what a lab that
// photographs the heap reports. docs/ANALYSIS.md.
#include <limits>
#include <vector>

#include "analysis/frame.hpp"
#include "analysis/surface_profile.hpp"
#include "analysis/tail_criteria.hpp"

namespace sandpile {

struct HeapAxis {
  double x = 0.0, y = 0.0;  // m, where the vertical axis through the heap's centre crosses the base
  double base = 0.0;        // m, the base's top
  // m, the base's radius; infinite for a floor without an edge, where the heap's own foot (the
  // farthest sphere on the base) is the edge instead.
  double edge_radius = std::numeric_limits<double>::infinity();
  bool operator==(const HeapAxis&) const = default;
};

// The edge the profiles measure from: the base's radius, or the farthest sphere top on the base
// rounded up to a whole bin. 0 with no sphere on the base.
double heap_edge_radius(const Frame& frame, const HeapAxis& axis, double bin_width);

// Annuli bin_width wide from the axis. An annulus's height is the mean, over cells about
// bin_width long round it, of each cell's highest sphere top: the height of a surface, where the
// annulus's own highest top would rise with its length (more spheres, a higher extreme) and
// flatten the outer slope. `left` holds the profile from the edge inwards; `right` is empty.
// Throws std::invalid_argument for a bin width that is not positive.
SurfaceProfile radial_profile(const Frame& frame, const HeapAxis& axis, double bin_width);

// The outline seen along the horizontal direction perpendicular to (cos a, sin a): every sphere's
// top against its coordinate along (cos a, sin a) from the axis, in bins, the highest in each.
// `left` is the side at negative coordinates, both sides from the edge inwards.
SurfaceProfile silhouette_profile(const Frame& frame, const HeapAxis& axis, double azimuth_radians,
                                  double bin_width);

struct AxisymmetricAngle {
  double edge_radius = 0.0;                  // m
  SurfaceProfile radial_profile;
  MeasuredAngle radial;                      // its one side is result.left
  std::vector<double> azimuths_degrees;
  std::vector<MeasuredAngle> silhouettes;    // one per azimuth, two sides each
  int silhouette_sides = 0;                  // sides fitted, of 2 per azimuth
  double silhouette_mean_degrees = 0.0;      // over the fitted sides
  double silhouette_sd_degrees = 0.0;        // their sample standard deviation
  double silhouette_se_degrees = 0.0;        // sd / sqrt(sides): how well the mean is known
};

// Both measures, the silhouettes at azimuths k 180 / N degrees (k = 0 .. N-1: each outline shows
// two opposite sides, so N views see 2N directions round the heap). Profiles in bins of
// bin_width (0: one diameter); the criteria's lengths are in units of `diameter`.
AxisymmetricAngle measure_axisymmetric_heap(const Frame& frame, const HeapAxis& axis, double diameter,
                                            int azimuths = 4, AngleMethod method = kDefaultAngleMethod,
                                            double bin_width = 0.0);

}  // namespace sandpile
