#pragma once
// The report of `sandpile angle` as JSON, and the surface profile of `sandpile profile`: one
// function each, called by the command line and by the Python module (python/), so both give
// the same numbers for the same frame.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "analysis/frame.hpp"
#include "analysis/repose_angle.hpp"
#include "analysis/surface_profile.hpp"

namespace sandpile::cli {

struct AngleOptions {
  double bin = 1.0;                     // profile bin width, units of d
  std::vector<double> window_fraction;  // lower upper: a fixed height-fraction window
  std::vector<double> window_distance;  // lower upper, units of d: a fixed distance window
  double alpha_probe = 1.0;             // units of d
  std::string method;                   // a tail criterion; empty: the default
};

// One side's fit as the reports give it: angle, error, slope, intercept, r^2, range and points, or
// the problem.
nlohmann::ordered_json side_json(const SideFit& side);

// Every criterion on both surfaces, the chosen one as "result", and its window sensitivity.
// `input` names the file in the report. Throws std::invalid_argument or std::runtime_error for
// an unknown method or a bad window, naming the option.
nlohmann::ordered_json angle_report(const Frame& frame, const PlateGeometry& plate, const AngleOptions& options,
                                    const std::string& input);

// "bins" (highest top per bin of bin d) or "alpha" (every exposed sphere, probe alpha_probe d).
SurfaceProfile chosen_profile(const Frame& frame, const PlateGeometry& plate, const std::string& method, double bin,
                              double alpha_probe);

}  // namespace sandpile::cli
