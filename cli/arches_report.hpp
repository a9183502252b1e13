#pragma once
// The report of `sandpile arches` (how the heap's weight reaches the plate and the walls) as JSON,
// shared by the command line and the Python module.
#include <nlohmann/json.hpp>

#include "cli/frame_source.hpp"

namespace sandpile::cli {

// `frame` was read from `source`, a run.h5 (only run files know their walls). Throws
// std::runtime_error naming the input for dumps, runs without a scene or without contacts.
nlohmann::ordered_json arches_report(const FrameSource& source, const Frame& frame, int thickness_bins);

// The same checks, before a frame is read (the command line reads it only when they pass).
void require_arches_input(const FrameSource& source);

}  // namespace sandpile::cli
