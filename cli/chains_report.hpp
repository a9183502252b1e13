#pragma once
// `sandpile chains` on one frame: the force chains (analysis/network/force_chains.hpp) of a region
// as JSON, and their polylines; one function, for the command line and the Python module alike.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "analysis/network/force_chains.hpp"
#include "cli/frame_source.hpp"
#include "viz/vtk_files.hpp"

namespace sandpile::cli {

struct ChainsOptions {
  std::vector<std::string> region{"heap"};  // heap, all, or box x0 x1 y0 y1 z0 z1 (m)
  ForceChainOptions chain;
};

struct ChainsReport {
  nlohmann::ordered_json json;
  std::vector<ChainPolyline> chains;  // for write_chains_vtp
};

// `frame` was read from `source` (its plate for --region heap). Throws std::runtime_error naming
// the option or the input for a bad angle, an empty region, or a frame without contacts.
ChainsReport chains_report(const FrameSource& source, const Frame& frame, const ChainsOptions& options);

}  // namespace sandpile::cli
