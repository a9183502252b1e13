#pragma once
// Reads Frames from our run.h5 (docs/FORMAT.md), including files of runs still going or killed
// (opened in SWMR read mode). A damaged file (every dataset carries a Fletcher32 checksum) throws
// one line naming the damaged frame and the last good one.
#include <filesystem>
#include <optional>

#include "analysis/frame.hpp"
#include "sim/scene/scene.hpp"

namespace sandpile {

std::size_t count_run_frames(const std::filesystem::path& file);
// Frame `index`; negative counts from the end (-1 is the last). Throws naming file and problem.
// Contacts are read unless with_contacts is false (profiles and angles need none).
Frame read_run_frame(const std::filesystem::path& file, long index, bool with_contacts = true);
// The frame whose time is closest to `time`.
long frame_index_at_time(const std::filesystem::path& file, double time);
// False where the run was made with [output] contacts = false (no contact forces stored).
bool run_has_contacts(const std::filesystem::path& file);
// The scene the run was made from (stored in the file as text), parsed again.
std::optional<Scene> read_run_scene(const std::filesystem::path& file);

}  // namespace sandpile
