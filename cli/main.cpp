// sandpile: one executable, one subcommand per job (see `sandpile --help`).
#include <CLI/CLI.hpp>

#include <iostream>

#include "cli/commands.hpp"

int main(int argc, char** argv) {
  CLI::App app{"sandpile: DEM of spheres with rolling friction, and heap analysis"};
  app.require_subcommand(1);
  sandpile::cli::add_run_command(app);
  sandpile::cli::add_angle_commands(app);
  sandpile::cli::add_history_command(app);
  sandpile::cli::add_fit_command(app);
  sandpile::cli::add_arches_command(app);
  sandpile::cli::add_network_command(app);
  sandpile::cli::add_viz_commands(app);
  sandpile::cli::add_figures_command(app);
  sandpile::cli::add_restitution_command(app);
  sandpile::cli::add_export_command(app);
  sandpile::cli::add_sweep_command(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  return sandpile::cli::exit_code();
}
