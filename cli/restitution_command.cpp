// `sandpile restitution`: the map between the restitution coefficient e and the damping c of our
// normal law (Hertz plus its damping, force clamped at zero), as CSV rows e,c. docs/MODEL.md's
// table is generated from it.
#include <iomanip>
#include <iostream>
#include <memory>
#include <vector>

#include "cli/commands.hpp"
#include "sim/physics/contact/restitution.hpp"

namespace sandpile::cli {

void add_restitution_command(CLI::App& app) {
  auto restitutions = std::make_shared<std::vector<double>>();
  auto dampings = std::make_shared<std::vector<double>>();
  CLI::App* command = app.add_subcommand(
      "restitution", "damping c for restitution e of our contact law, or e for c (CSV: restitution,damping)");
  command->add_option("--e", *restitutions, "restitution coefficients in (0, 1]: prints the c of each");
  command->add_option("--damping", *dampings, "damping coefficients c >= 0: prints the e of each");
  command->callback([restitutions, dampings] {
    run_reporting_errors([&] {
      if (restitutions->empty() && dampings->empty()) throw std::runtime_error("give --e or --damping values");
      std::cout << std::setprecision(6) << "restitution,damping\n";
      for (double e : *restitutions) std::cout << e << "," << restitution::damping_for(e) << "\n";
      for (double c : *dampings) std::cout << restitution::of_damping(c) << "," << c << "\n";
    });
  });
}

}  // namespace sandpile::cli
