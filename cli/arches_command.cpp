// `sandpile arches`: how the heap's weight reaches the plate and the walls (JSON).
#include <iostream>
#include <memory>

#include <nlohmann/json.hpp>

#include "cli/arches_report.hpp"
#include "cli/commands.hpp"
#include "cli/frame_source.hpp"

namespace sandpile::cli {

void add_arches_command(CLI::App& app) {
  struct Arguments {
    FrameSource source;
    int bins = 8;
  };
  auto args = std::make_shared<Arguments>();
  CLI::App* arches = app.add_subcommand(
      "arches", "shares of the heap's weight on plate, front/rear and side walls; strong-chain clusters (JSON)");
  args->source.add_options(*arches);
  arches->add_option("--thickness-bins", args->bins, "bins across the container thickness")->capture_default_str();
  arches->callback([args] {
    run_reporting_errors([&] {
      require_arches_input(args->source);
      const nlohmann::ordered_json j = arches_report(args->source, args->source.load(), args->bins);
      std::cout << j.dump(2) << "\n";
    });
  });
}

}  // namespace sandpile::cli
