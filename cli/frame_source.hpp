#pragma once
// What the analysis subcommands share: which file and frame to read, and where the plate is.
#include <CLI/CLI.hpp>

#include <optional>
#include <string>
#include <vector>

#include "analysis/frame.hpp"

namespace sandpile::cli {

struct FrameSource {
  std::string input;                 // run.h5 or a LIGGGHTS/LAMMPS dump
  std::string frame = "last";        // "last" or an index
  std::optional<double> time;        // overrides frame: the frame closest to this time
  std::string scene;                 // a scene file giving the plate (for dumps)
  std::vector<double> plate;         // x_min x_max top [y_min y_max], metres

  void add_options(CLI::App& command);
  Frame load(bool with_contacts = true) const;
  // From --plate, else --scene, else the scene stored in run.h5; throws saying what to give.
  PlateGeometry plate_geometry() const;
};

// Twice the median radius of the spheres on the plate (all spheres if none are): the d that
// bin widths and windows are given in.
double typical_diameter(const Frame& frame, const PlateGeometry& plate);

}  // namespace sandpile::cli
