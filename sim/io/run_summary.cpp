#include "sim/io/run_summary.hpp"

#include <fstream>
#include <stdexcept>

#include "sim/io/json_writer.hpp"

namespace sandpile {

void write_summary_json(const RunSummary& s, const std::filesystem::path& path) {
  JsonObject j;
  j.add("scene", s.scene_path)
      .add("effects", s.effects)
      .add("threads", s.threads)
      .add("time_step", s.time_step)
      .add("time_step_choice", s.time_step_choice)
      .add("steps", (unsigned long long)s.steps)
      .add("neighbor_rebuilds", (unsigned long long)s.rebuilds)
      .add("simulated_time", s.simulated_time)
      .add("wall_seconds", s.wall_seconds)
      .add("particle_steps_per_second", s.particle_steps_per_second)
      .add("initial_particles", s.initial_particles)
      .add("final_particles", s.final_particles)
      .add("particles_on_plate", s.particles_on_plate)
      .add("frames", s.frames)
      .add("final_kinetic_energy", s.final_kinetic_energy)
      .add("at_rest", s.at_rest);
  if (s.rest_time) j.add("rest_time", *s.rest_time);
  else j.add_null("rest_time");
  std::ofstream out(path);
  if (!out) throw std::runtime_error(path.string() + ": cannot write the run summary");
  out << j.str() << "\n";
}

}  // namespace sandpile
