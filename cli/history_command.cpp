// `sandpile history`: F_t, M and kinetic energy of the heap over every frame (CSV), from our
// run.h5 or from LIGGGHTS/LAMMPS dumps with their contact dumps.
#include <fstream>
#include <iostream>
#include <memory>

#include "analysis/heap_forces.hpp"
#include "analysis/formats/run_file_reader.hpp"
#include "cli/commands.hpp"
#include "cli/frame_source.hpp"
#include <nlohmann/json.hpp>

namespace sandpile::cli {
namespace {

struct HistoryArguments {
  FrameSource source;
  std::optional<double> density;  // kg/m^3; default: the run's scene
  std::optional<double> rolling_friction, wall_rolling_friction;  // m, for dumps
  double gravity = 9.81;          // m/s^2, for dumps
  std::string out, final_json;
};

// Dumps have no mu_r F_cn per contact: it is mu_r (of the pairing) times the dumped normal force.
void fill_rolling_resistance(Frame& frame, const HistoryArguments& a) {
  for (FrameContact& c : frame.contacts) {
    const double mu = c.with_wall ? a.wall_rolling_friction.value_or(a.rolling_friction.value_or(0.0))
                                  : a.rolling_friction.value_or(0.0);
    c.rolling_resistance = mu * c.normal_force.norm();
  }
}

}  // namespace

void add_history_command(CLI::App& app) {
  auto args = std::make_shared<HistoryArguments>();
  CLI::App* history = app.add_subcommand(
      "history", "dimensionless tangential force F_t and rolling torque M of the heap over a run (CSV)");
  args->source.add_options(*history);
  history->add_option("--density", args->density, "particle density, kg/m^3 (default: from the run's scene)");
  history->add_option("--rolling-friction", args->rolling_friction, "dumps: particle-particle mu_r (m)");
  history->add_option("--wall-rolling-friction", args->wall_rolling_friction, "dumps: particle-wall mu_r (m)");
  history->add_option("--gravity", args->gravity, "dumps: |g| (m/s^2)")->capture_default_str();
  history->add_option("--out", args->out, "write the CSV here instead of standard output");
  history->add_option("--final", args->final_json, "also write the last frame's values as JSON to this file");
  history->callback([args] {
    run_reporting_errors([&] {
      const std::string& input = args->source.input();
      const bool run_file = args->source.is_run_file();
      const auto scene = run_file ? read_run_scene(input) : std::nullopt;
      const double density = args->density.value_or(scene ? scene->material.density : 0.0);
      if (!(density > 0.0)) throw std::runtime_error(input + ": no stored scene: give --density");
      if (!run_file && args->source.contact_files.empty()) {
        throw std::runtime_error(input + ": F_t and M need contact forces: give --contacts (and --wall-contacts)");
      }
      if (run_file && !run_has_contacts(input)) {
        throw std::runtime_error(input + ": written with [output] contacts = false, so it holds no contact forces: "
                                 "F_t and M cannot be computed (run the scene again with contacts = true)");
      }
      if (!run_file && !args->rolling_friction) throw std::runtime_error(input + ": give --rolling-friction (mu_r in m) for M");
      const double gravity = scene ? scene->gravity.norm() : args->gravity;
      const PlateGeometry plate = args->source.plate_geometry();

      std::ostringstream csv;
      csv << "time_s,step,particles_on_plate,tangential_force_Ft,rolling_torque_M_per_s2,rolling_torque_over_mgd,kinetic_energy_J\n";
      HeapForces last;
      for (Frame& frame : args->source.load_series()) {
        if (!run_file) fill_rolling_resistance(frame, *args);
        last = heap_forces(frame, plate, density, gravity);
        csv << last.time << "," << frame.step << "," << last.particles << "," << last.tangential_force << ","
            << last.rolling_torque << "," << last.rolling_torque_normalised << "," << last.kinetic_energy << "\n";
      }
      if (args->out.empty()) std::cout << csv.str();
      else if (!(std::ofstream(args->out) << csv.str())) throw std::runtime_error(args->out + ": cannot write");
      if (!args->final_json.empty()) {
        const nlohmann::ordered_json j{{"input", input}, {"time", last.time}, {"particles_on_plate", last.particles},
                                       {"tangential_force_Ft", last.tangential_force},
                                       {"rolling_torque_M_per_s2", last.rolling_torque},
                                       {"rolling_torque_over_mgd", last.rolling_torque_normalised},
                                       {"kinetic_energy_J", last.kinetic_energy}};
        if (!(std::ofstream(args->final_json) << j.dump(2) << "\n")) throw std::runtime_error(args->final_json + ": cannot write");
      }
    });
  });
}

}  // namespace sandpile::cli
