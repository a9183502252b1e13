#include "cli/arches_report.hpp"

#include <stdexcept>

#include "analysis/formats/run_file_reader.hpp"
#include "analysis/wall_arches.hpp"

namespace sandpile::cli {

void require_arches_input(const FrameSource& source) {
  const std::string& input = source.input();
  if (!source.is_run_file()) throw std::runtime_error(input + ": arches need wall contacts: give a run.h5");
  if (!read_run_scene(input)) throw std::runtime_error(input + ": no stored scene, so the walls are unknown");
  if (!run_has_contacts(input)) {
    throw std::runtime_error(input + ": written with [output] contacts = false, so it holds no contact forces: "
                             "the shares of the heap's weight cannot be computed (run the scene again with "
                             "contacts = true)");
  }
}

nlohmann::ordered_json arches_report(const FrameSource& source, const Frame& frame, int thickness_bins) {
  require_arches_input(source);
  const std::string& input = source.input();
  const auto scene = read_run_scene(input);
  const ArchAnalysis a = analyse_arches(frame, source.plate_geometry(), wall_roles(scene->walls),
                                        scene->material.density, scene->gravity, thickness_bins);
  nlohmann::ordered_json bins = nlohmann::ordered_json::array();
  for (std::size_t b = 0; b < a.thickness_bin_centres.size(); ++b) {
    bins.push_back({{"y_m", a.thickness_bin_centres[b]}, {"mean_normal_force_N", a.mean_normal_force_by_thickness[b]}});
  }
  return nlohmann::ordered_json{
      {"input", input}, {"time", frame.time}, {"heap_particles", a.heap_particles},
      {"heap_weight_N", a.heap_weight}, {"plate_share", a.plate_share},
      {"front_rear_share", a.front_rear_share}, {"side_share", a.side_share},
      {"other_share", a.other_share}, {"strong_contacts", a.strong_contacts},
      {"strong_force_share", a.strong_force_share}, {"strong_clusters", a.clusters},
      {"strong_clusters_on_front_rear", a.clusters_on_front_rear},
      {"front_rear_cluster_force_share", a.front_rear_cluster_force_share},
      {"normal_force_across_thickness", bins}};
}

}  // namespace sandpile::cli
