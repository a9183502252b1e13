#include "cli/frame_source.hpp"

#include <algorithm>
#include <stdexcept>

#include "analysis/dump_reader.hpp"
#include "analysis/run_file_reader.hpp"
#include "analysis/scene_plate.hpp"
#include "analysis/surface_profile.hpp"
#include "sim/scene_parser.hpp"

namespace sandpile::cli {
namespace {

bool is_run_file(const std::string& path) {
  return path.size() > 3 && (path.ends_with(".h5") || path.ends_with(".hdf5"));
}

}  // namespace

void FrameSource::add_options(CLI::App& command) {
  command.add_option("input", input, "run.h5 of `sandpile run`, or a LIGGGHTS/LAMMPS dump custom file")->required();
  command.add_option("--frame", frame, "frame index (negative from the end) or \"last\"")->capture_default_str();
  command.add_option("--time", time, "use the frame closest to this time (s)");
  command.add_option("--scene", scene, "scene file whose container gives the plate (for dumps)");
  command.add_option("--plate", plate, "plate as x_min x_max top [y_front y_rear] in metres (for dumps)")
      ->expected(3, 5);
}

Frame FrameSource::load(bool with_contacts) const {
  if (is_run_file(input)) {
    long index = -1;
    if (time) {
      index = frame_index_at_time(input, *time);
    } else if (frame != "last") {
      try {
        index = std::stol(frame);
      } catch (const std::exception&) {
        throw std::runtime_error("--frame: expected an integer or \"last\", got \"" + frame + "\"");
      }
    }
    return read_run_frame(input, index, with_contacts);
  }
  std::vector<Frame> frames = read_dump_frames(input);
  if (time) {
    throw std::runtime_error(input + ": dumps carry timesteps, not times: use --frame");
  }
  long index = long(frames.size()) - 1;
  if (frame != "last") index = std::stol(frame) < 0 ? long(frames.size()) + std::stol(frame) : std::stol(frame);
  if (index < 0 || index >= long(frames.size())) {
    throw std::runtime_error(input + ": frame " + frame + " does not exist (" + std::to_string(frames.size()) + " frames)");
  }
  return frames[index];
}

PlateGeometry FrameSource::plate_geometry() const {
  if (!plate.empty()) {
    PlateGeometry p;
    p.x_min = plate[0];
    p.x_max = plate[1];
    p.top = plate[2];
    p.y_min = plate.size() >= 4 ? plate[3] : -1e300;
    p.y_max = plate.size() >= 5 ? plate[4] : 1e300;
    if (!(p.x_max > p.x_min)) throw std::runtime_error("--plate: x_max must exceed x_min");
    return p;
  }
  if (!scene.empty()) {
    if (auto p = plate_of_scene(load_scene(scene))) return *p;
    throw std::runtime_error(scene + ": the scene has no [container], so no plate");
  }
  if (is_run_file(input)) {
    const auto stored = read_run_scene(input);
    if (stored) {
      if (auto p = plate_of_scene(*stored)) return *p;
    }
    throw std::runtime_error(input + ": the run's scene has no plate; give --plate x_min x_max top");
  }
  throw std::runtime_error(input + ": a dump carries no walls; give the plate with --plate x_min x_max top "
                           "or --scene SCENE.toml");
}

double typical_diameter(const Frame& frame, const PlateGeometry& plate) {
  std::vector<double> radii;
  for (std::size_t i = 0; i < frame.size(); ++i) {
    if (on_plate(plate, frame.position[i])) radii.push_back(frame.radius[i]);
  }
  if (radii.empty()) radii = frame.radius;
  if (radii.empty()) return 0.0;
  std::nth_element(radii.begin(), radii.begin() + radii.size() / 2, radii.end());
  return 2.0 * radii[radii.size() / 2];
}

}  // namespace sandpile::cli
