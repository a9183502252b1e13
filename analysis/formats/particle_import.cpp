#include "analysis/formats/particle_import.hpp"

#include <algorithm>
#include <numeric>
#include <stdexcept>

#include "analysis/formats/dump_reader.hpp"
#include "analysis/formats/lammps_data_file.hpp"
#include "sim/scene/scene_error.hpp"

namespace sandpile {

Frame read_initial_state(const ParticleImport& import) {
  if (looks_like_lammps_data(import.path)) return read_lammps_data(import.path);
  std::vector<Frame> frames = read_dump_frames(import.path);
  long index = import.frame < 0 ? import.frame + long(frames.size()) : import.frame;
  if (index < 0 || index >= long(frames.size())) {
    throw std::runtime_error(import.path + ": frame " + std::to_string(import.frame) + " does not exist (" +
                             std::to_string(frames.size()) + " frames)");
  }
  return std::move(frames[index]);
}

void load_imported_particles(Scene& scene) {
  if (!scene.particles_from) return;
  Frame frame;
  try {
    frame = read_initial_state(*scene.particles_from);
  } catch (const std::exception& e) {
    throw SceneError(scene.source_path + ": [particles] from: " + e.what());
  }
  if (frame.size() == 0) {
    throw SceneError(scene.source_path + ": [particles] from: " + scene.particles_from->path + " holds no spheres");
  }
  // Ids order the spheres, so a dump written in any order imports the same way.
  std::vector<std::size_t> order(frame.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return frame.id[a] < frame.id[b]; });
  for (std::size_t i : order) {
    scene.particles.push_back(ParticleSpec{frame.position[i], frame.velocity[i], frame.angular_velocity[i],
                                           2.0 * frame.radius[i]});
  }
  scene.particles_from.reset();
  scene.neighbor_skin = scene.neighbor_skin_diameters * scene.largest_diameter();
}

}  // namespace sandpile
