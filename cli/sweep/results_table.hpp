#pragma once
// The sweep's one results table, DIR/results.csv and DIR/results.json: a row per point in point
// order, from the points' result.json files (missing points are rows with status "pending").
#include <filesystem>

#include "cli/sweep/sweep_file.hpp"

namespace sandpile {

struct TableCounts {
  std::size_t finished = 0, failed = 0, pending = 0;
};

TableCounts write_results_table(const Sweep& sweep, const std::filesystem::path& out);

}  // namespace sandpile
