#pragma once
// The F_t and M history of `sandpile history`: the inputs checked as the command checks them and
// one row per frame, shared by the command line and the Python module.
#include <cstdint>
#include <optional>
#include <vector>

#include "analysis/heap_forces.hpp"
#include "cli/frame_source.hpp"

namespace sandpile::cli {

struct HistoryOptions {
  std::optional<double> density;  // kg/m^3; default: the run's scene
  std::optional<double> rolling_friction, wall_rolling_friction;  // m, for dumps
  double gravity = 9.81;          // m/s^2, for dumps
};

struct HistoryRow {
  std::int64_t step = 0;
  HeapForces forces;
};

// Every frame of the source, in order. Throws std::runtime_error naming the input and the option
// to give when density, contacts or mu_r are missing.
std::vector<HistoryRow> heap_history(const FrameSource& source, const HistoryOptions& options);

}  // namespace sandpile::cli
