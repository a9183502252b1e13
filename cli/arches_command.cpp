// `sandpile arches`: how the heap's weight reaches the plate and the walls (JSON).
#include <iostream>
#include <memory>

#include "analysis/formats/run_file_reader.hpp"
#include "analysis/wall_arches.hpp"
#include "cli/commands.hpp"
#include "cli/frame_source.hpp"
#include <nlohmann/json.hpp>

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
      const std::string& input = args->source.input();
      if (!args->source.is_run_file()) throw std::runtime_error(input + ": arches need wall contacts: give a run.h5");
      const auto scene = read_run_scene(input);
      if (!scene) throw std::runtime_error(input + ": no stored scene, so the walls are unknown");
      if (!run_has_contacts(input)) {
        throw std::runtime_error(input + ": written with [output] contacts = false, so it holds no contact forces: "
                                 "the shares of the heap's weight cannot be computed (run the scene again with "
                                 "contacts = true)");
      }
      const Frame frame = args->source.load();
      const ArchAnalysis a = analyse_arches(frame, args->source.plate_geometry(), wall_roles(scene->walls),
                                            scene->material.density, scene->gravity, args->bins);
      nlohmann::ordered_json bins = nlohmann::ordered_json::array();
      for (std::size_t b = 0; b < a.thickness_bin_centres.size(); ++b) {
        bins.push_back({{"y_m", a.thickness_bin_centres[b]}, {"mean_normal_force_N", a.mean_normal_force_by_thickness[b]}});
      }
      const nlohmann::ordered_json j{
          {"input", input}, {"time", frame.time}, {"heap_particles", a.heap_particles},
          {"heap_weight_N", a.heap_weight}, {"plate_share", a.plate_share},
          {"front_rear_share", a.front_rear_share}, {"side_share", a.side_share},
          {"other_share", a.other_share}, {"strong_contacts", a.strong_contacts},
          {"strong_force_share", a.strong_force_share}, {"strong_clusters", a.clusters},
          {"strong_clusters_on_front_rear", a.clusters_on_front_rear},
          {"front_rear_cluster_force_share", a.front_rear_cluster_force_share},
          {"normal_force_across_thickness", bins}};
      std::cout << j.dump(2) << "\n";
    });
  });
}

}  // namespace sandpile::cli
