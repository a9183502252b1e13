#pragma once
// The --region option of the network and field commands: the heap on the plate (its default), the
// whole frame, or a box.
#include <string>
#include <vector>

#include "analysis/network/region.hpp"
#include "cli/frame_source.hpp"

namespace sandpile::cli {

// words: {"heap"}, {"all"} or {"box", x0, x1, y0, y1, z0, z1} (m). The heap's plate comes from
// `source`. Throws std::runtime_error naming --region and what was expected.
NetworkRegion region_option(const FrameSource& source, const std::vector<std::string>& words);

}  // namespace sandpile::cli
