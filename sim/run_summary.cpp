#include "sim/run_summary.hpp"

#include <fstream>
#include <iomanip>
#include <stdexcept>

namespace sandpile {
namespace {

std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    if (c == '\n') {
      out += "\\n";
      continue;
    }
    out += c;
  }
  return out + "\"";
}

}  // namespace

void write_summary_json(const RunSummary& s, const std::filesystem::path& path) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error(path.string() + ": cannot write the run summary");
  out << std::setprecision(10);
  out << "{\n"
      << "  \"scene\": " << quoted(s.scene_path) << ",\n"
      << "  \"effects\": " << quoted(s.effects) << ",\n"
      << "  \"threads\": " << s.threads << ",\n"
      << "  \"time_step\": " << s.time_step << ",\n"
      << "  \"time_step_choice\": " << quoted(s.time_step_choice) << ",\n"
      << "  \"steps\": " << s.steps << ",\n"
      << "  \"neighbor_rebuilds\": " << s.rebuilds << ",\n"
      << "  \"simulated_time\": " << s.simulated_time << ",\n"
      << "  \"wall_seconds\": " << s.wall_seconds << ",\n"
      << "  \"particle_steps_per_second\": " << s.particle_steps_per_second << ",\n"
      << "  \"initial_particles\": " << s.initial_particles << ",\n"
      << "  \"final_particles\": " << s.final_particles << ",\n"
      << "  \"particles_on_plate\": " << s.particles_on_plate << ",\n"
      << "  \"frames\": " << s.frames << ",\n"
      << "  \"final_kinetic_energy\": " << s.final_kinetic_energy << ",\n"
      << "  \"at_rest\": " << (s.at_rest ? "true" : "false") << ",\n"
      << "  \"rest_time\": ";
  if (s.rest_time) out << *s.rest_time;
  else out << "null";
  out << "\n}\n";
}

}  // namespace sandpile
