// `sandpile fit-thickness`: theta(w) = theta_0 (1 + alpha exp(-k w)) fitted to (w, theta, error) rows.
#include <iostream>
#include <memory>

#include "analysis/thickness_fit.hpp"
#include "cli/commands.hpp"
#include "sim/io/json_writer.hpp"

namespace sandpile::cli {

void add_fit_command(CLI::App& app) {
  auto input = std::make_shared<std::string>();
  CLI::App* fit = app.add_subcommand(
      "fit-thickness", "fit theta(w) = theta_0 (1 + alpha exp(-k w)) to CSV rows w,theta,error (JSON)");
  fit->add_option("rows", *input, "CSV of container thickness, angle (degrees), standard error")->required();
  fit->callback([input] {
    run_reporting_errors([&] {
      const auto points = read_thickness_csv(*input);
      const ThicknessFit f = fit_thickness_law(points);
      std::vector<JsonObject> linearised;
      for (std::size_t i = 0; i < points.size(); ++i) {
        JsonObject row;
        row.add("w", points[i].thickness).add("relative_excess", f.relative_excess[i]);
        linearised.push_back(row);
      }
      JsonObject j;
      j.add("theta_0", f.theta_0).add("theta_0_error", f.theta_0_error)
          .add("alpha", f.alpha).add("alpha_error", f.alpha_error)
          .add("k", f.k).add("k_error", f.k_error)
          .add("chi_squared", f.chi_squared).add("degrees_of_freedom", f.degrees_of_freedom)
          .add("iterations", f.iterations).add("linearised", linearised);
      std::cout << j.str() << "\n";
    });
  });
}

}  // namespace sandpile::cli
