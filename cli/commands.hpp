#pragma once
// Each subcommand registers itself on the app and runs from its callback.
#include <CLI/CLI.hpp>

namespace sandpile::cli {

void add_run_command(CLI::App& app);
// The exit code the subcommand that ran asked for.
int exit_code();
void set_exit_code(int code);

}  // namespace sandpile::cli
