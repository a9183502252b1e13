// `sandpile history`: F_t, M and kinetic energy of the heap over every frame of a run (CSV).
#include <fstream>
#include <iostream>
#include <memory>

#include "analysis/heap_forces.hpp"
#include "analysis/run_file_reader.hpp"
#include "cli/commands.hpp"
#include "cli/frame_source.hpp"
#include "sim/json_writer.hpp"

namespace sandpile::cli {
namespace {

struct HistoryArguments {
  FrameSource source;
  std::optional<double> density;  // kg/m^3; default: the run's scene
  std::string out, final_json;
};

}  // namespace

void add_history_command(CLI::App& app) {
  auto args = std::make_shared<HistoryArguments>();
  CLI::App* history = app.add_subcommand(
      "history", "dimensionless tangential force F_t and rolling torque M of the heap over a run (CSV)");
  args->source.add_options(*history);
  history->add_option("--density", args->density, "particle density, kg/m^3 (default: from the run's scene)");
  history->add_option("--out", args->out, "write the CSV here instead of standard output");
  history->add_option("--final", args->final_json, "also write the last frame's values as JSON to this file");
  history->callback([args] {
    run_reporting_errors([&] {
      const std::string& input = args->source.input();
      if (!args->source.is_run_file()) throw std::runtime_error(input + ": histories need contact forces: give a run.h5");
      const auto scene = read_run_scene(input);
      double density = args->density.value_or(scene ? scene->material.density : 0.0);
      if (!(density > 0.0)) throw std::runtime_error(input + ": no stored scene: give --density");
      const double gravity = scene ? scene->gravity.norm() : 9.81;
      const PlateGeometry plate = args->source.plate_geometry();

      std::ostringstream csv;
      csv << "time_s,particles_on_plate,tangential_force_Ft,rolling_torque_M_per_s2,rolling_torque_over_mgd,kinetic_energy_J\n";
      HeapForces last;
      const std::size_t frames = count_run_frames(input);
      for (std::size_t k = 0; k < frames; ++k) {
        last = heap_forces(read_run_frame(input, long(k)), plate, density, gravity);
        csv << last.time << "," << last.particles << "," << last.tangential_force << "," << last.rolling_torque
            << "," << last.rolling_torque_normalised << "," << last.kinetic_energy << "\n";
      }
      if (args->out.empty()) std::cout << csv.str();
      else if (!(std::ofstream(args->out) << csv.str())) throw std::runtime_error(args->out + ": cannot write");
      if (!args->final_json.empty()) {
        JsonObject j;
        j.add("input", input).add("time", last.time).add("particles_on_plate", last.particles)
            .add("tangential_force_Ft", last.tangential_force).add("rolling_torque_M_per_s2", last.rolling_torque)
            .add("rolling_torque_over_mgd", last.rolling_torque_normalised).add("kinetic_energy_J", last.kinetic_energy);
        if (!(std::ofstream(args->final_json) << j.str() << "\n")) throw std::runtime_error(args->final_json + ": cannot write");
      }
    });
  });
}

}  // namespace sandpile::cli
