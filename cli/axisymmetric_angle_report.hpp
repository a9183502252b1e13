#pragma once
// The report of `sandpile angle` for a heap round a vertical axis (the lifted cylinder, the poured
// cone): the radial profile's angle as "result", with its window sensitivity, and the silhouettes
// from N azimuths beside it. Called by the command line and the Python module.
#include <string>

#include <nlohmann/json.hpp>

#include "analysis/axisymmetric_heap.hpp"
#include "cli/angle_report.hpp"

namespace sandpile::cli {

// `diameter` is the heap's d; `azimuths` the silhouettes' views. Throws std::invalid_argument for
// an unknown method, a bin width that is not positive or fewer than 1 azimuth, naming the option.
nlohmann::ordered_json axisymmetric_angle_report(const Frame& frame, const HeapAxis& axis, double diameter,
                                                 const AngleOptions& options, int azimuths, const std::string& input);

}  // namespace sandpile::cli
