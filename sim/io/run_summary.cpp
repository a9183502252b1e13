#include "sim/io/run_summary.hpp"

#include <fstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

namespace sandpile {

void write_summary_json(const RunSummary& s, const std::filesystem::path& path) {
  nlohmann::ordered_json j;
  j["scene"] = s.scene_path;
  j["diameter_m"] = s.diameter ? nlohmann::ordered_json(*s.diameter) : nlohmann::ordered_json(nullptr);
  j["size_distribution"] =
      s.size_distribution.empty() ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(s.size_distribution);
  j["effects"] = s.effects;
  j["threads"] = s.threads;
  j["time_step"] = s.time_step;
  j["time_step_choice"] = s.time_step_choice;
  j["steps"] = s.steps;
  j["neighbor_rebuilds"] = s.rebuilds;
  j["steps_on_one_thread"] = s.steps_on_one_thread;
  j["simulated_time"] = s.simulated_time;
  j["wall_seconds"] = s.wall_seconds;
  j["output_seconds"] = s.output_seconds;
  j["particle_steps_per_second"] = s.particle_steps_per_second;
  j["initial_particles"] = s.initial_particles;
  j["final_particles"] = s.final_particles;
  if (s.insertion) {
    j["insertion"] = {{"planned", s.insertion->planned}, {"inserted", s.insertion->inserted},
                      {"planned_mass_kg", s.insertion->planned_mass_kg}, {"inserted_mass_kg", s.insertion->inserted_mass_kg}};
  }
  j["particles_on_plate"] = s.particles_on_plate;
  j["frames"] = s.frames;
  j["final_kinetic_energy"] = s.final_kinetic_energy;
  j["at_rest"] = s.at_rest;
  j["rest_time"] = s.rest_time ? nlohmann::ordered_json(*s.rest_time) : nlohmann::ordered_json(nullptr);
  if (s.resumed_from_step) j["resumed_from_step"] = *s.resumed_from_step;
  nlohmann::ordered_json timeline = nlohmann::ordered_json::array();
  for (const TimelineEntry& e : s.timeline) {
    timeline.push_back({{"time", e.time}, {"step", e.step}, {"wall_seconds", e.wall_seconds}, {"particles", e.particles},
                        {"steps_on_one_thread", e.steps_on_one_thread}, {"neighbor_rebuilds", e.rebuilds}});
  }
  j["timeline"] = std::move(timeline);
  // Written beside and renamed over: a reader never sees half a summary.
  const std::filesystem::path partial = path.string() + ".partial";
  {
    std::ofstream out(partial);
    out << j.dump(2) << "\n";
    out.flush();
    if (!out) {
      std::error_code ignored;
      std::filesystem::remove(partial, ignored);
      throw std::runtime_error(path.string() + ": cannot write the run summary (disk full?)");
    }
  }
  std::error_code error;
  std::filesystem::rename(partial, path, error);
  if (error) throw std::runtime_error(path.string() + ": cannot write the run summary: " + error.message());
}

}  // namespace sandpile
