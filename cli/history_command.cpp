// `sandpile history`: F_t, M and kinetic energy of the heap over every frame (CSV), from our
// run.h5 or from LIGGGHTS/LAMMPS dumps with their contact dumps.
#include <fstream>
#include <iostream>
#include <memory>

#include <nlohmann/json.hpp>

#include "cli/commands.hpp"
#include "cli/frame_source.hpp"
#include "cli/history_report.hpp"

namespace sandpile::cli {
namespace {

struct HistoryArguments {
  FrameSource source;
  HistoryOptions options;
  std::string out, final_json;
};

}  // namespace

void add_history_command(CLI::App& app) {
  auto args = std::make_shared<HistoryArguments>();
  CLI::App* history = app.add_subcommand(
      "history", "dimensionless tangential force F_t and rolling torque M of the heap over a run (CSV)");
  args->source.add_options(*history);
  history->add_option("--density", args->options.density, "particle density, kg/m^3 (default: from the run's scene)");
  history->add_option("--rolling-friction", args->options.rolling_friction, "dumps: particle-particle mu_r (m)");
  history->add_option("--wall-rolling-friction", args->options.wall_rolling_friction, "dumps: particle-wall mu_r (m)");
  history->add_option("--gravity", args->options.gravity, "dumps: |g| (m/s^2)")->capture_default_str();
  history->add_option("--out", args->out, "write the CSV here instead of standard output");
  history->add_option("--final", args->final_json, "also write the last frame's values as JSON to this file");
  history->callback([args] {
    run_reporting_errors([&] {
      const std::string& input = args->source.input();
      std::ostringstream csv;
      csv << "time_s,step,particles_on_plate,tangential_force_Ft,rolling_torque_M_per_s2,rolling_torque_over_mgd,kinetic_energy_J\n";
      HeapForces last;
      for (const HistoryRow& row : heap_history(args->source, args->options)) {
        last = row.forces;
        csv << last.time << "," << row.step << "," << last.particles << "," << last.tangential_force << ","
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
