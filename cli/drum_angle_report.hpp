#pragma once
// The report of `sandpile angle` for a rotating drum: the free surface's dynamic angle in every
// frame from a stated time on (once the flow is steady), and their mean and spread.
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "analysis/drum_surface.hpp"

namespace sandpile::cli {

// `frames` in time order; those at or after `from` (s) are measured. Throws std::runtime_error when
// none is, naming the last frame's time.
nlohmann::ordered_json drum_angle_report(const std::vector<Frame>& frames, const DrumAxis& drum, double diameter,
                                         double bin, double from, const std::string& input);

}  // namespace sandpile::cli
