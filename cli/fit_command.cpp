// `sandpile fit-thickness`: theta(w) = theta_0 (1 + alpha exp(-k w)) fitted to (w, theta, error) rows.
#include <iostream>
#include <memory>

#include "analysis/thickness_fit.hpp"
#include "cli/commands.hpp"
#include <nlohmann/json.hpp>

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
      nlohmann::ordered_json linearised = nlohmann::ordered_json::array();
      for (std::size_t i = 0; i < points.size(); ++i) {
        nlohmann::ordered_json row;
        row["w"] = points[i].thickness;
        row["relative_excess"] = f.relative_excess[i];
        linearised.push_back(row);
      }
      const nlohmann::ordered_json j{{"theta_0", f.theta_0}, {"theta_0_error", f.theta_0_error},
                                     {"alpha", f.alpha}, {"alpha_error", f.alpha_error},
                                     {"k", f.k}, {"k_error", f.k_error},
                                     {"chi_squared", f.chi_squared}, {"degrees_of_freedom", f.degrees_of_freedom},
                                     {"iterations", f.iterations}, {"linearised", linearised}};
      std::cout << j.dump(2) << "\n";
    });
  });
}

}  // namespace sandpile::cli
