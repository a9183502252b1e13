#include "cli/sweep/results_table.hpp"

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "analysis/tail_criteria.hpp"
#include "cli/sweep/sweep_point.hpp"

namespace sandpile {
namespace {

using nlohmann::json;

std::string cell(const json& v) {
  if (v.is_null()) return "";
  if (v.is_string()) {
    std::string s = v.get<std::string>();
    for (char& c : s) {
      if (c == ',' || c == '\n') c = ';';
    }
    return s;
  }
  if (v.is_boolean()) return v.get<bool>() ? "true" : "false";
  if (v.is_number_integer() || v.is_number_unsigned()) return v.dump();
  std::ostringstream s;
  s.precision(10);
  s << v.get<double>();
  return s.str();
}

json at(const json& j, const std::string& path) {
  const json* node = &j;
  std::istringstream parts(path);
  std::string part;
  while (std::getline(parts, part, '/')) {
    if (!node->is_object() || !node->contains(part)) return json();
    node = &(*node)[part];
  }
  return *node;
}

}  // namespace

TableCounts write_results_table(const Sweep& sweep, const std::filesystem::path& out) {
  // Columns: the varied values, then what the issue asks of each point, then every candidate
  // criterion's angle (the method comparison).
  std::vector<std::pair<std::string, std::string>> columns = {
      {"seed", "seed"}, {"base", "base"}, {"status", "status"},
      {"angle_mean_degrees", "angle_degrees"}, {"angle_mean_error_degrees", "angle_error_degrees"},
      {"angle_left_degrees", "left/angle_degrees"}, {"angle_left_error_degrees", "left/angle_error_degrees"},
      {"angle_right_degrees", "right/angle_degrees"}, {"angle_right_error_degrees", "right/angle_error_degrees"},
      {"sensitivity_range_degrees", "sensitivity_range_degrees"},
      {"sensitivity_range_left_degrees", "sensitivity_range_left_degrees"},
      {"sensitivity_range_right_degrees", "sensitivity_range_right_degrees"},
      {"method", "method"}, {"heap_formed", "heap_formed"}, {"spheres_on_plate", "spheres_on_plate"}, {"initial_spheres", "initial_spheres"},
      {"at_rest", "at_rest"}, {"rest_time_s", "rest_time_s"}, {"rest_after_opening_s", "rest_after_opening_s"},
      {"final_Ft", "tangential_force_Ft"}, {"final_M_per_s2", "rolling_torque_M_per_s2"},
      {"final_M_normalised", "rolling_torque_normalised"}, {"wall_seconds", "wall_seconds"},
      {"steps", "steps"}, {"time_step_s", "time_step_s"}, {"particle_steps_per_second", "particle_steps_per_second"},
      {"threads", "threads"}, {"problem", "angle_problem"}, {"error", "error"},
      // Heaps round an axis (the lifted cylinder): the silhouettes beside the radial angle.
      {"silhouette_mean_degrees", "silhouette_mean_degrees"}, {"silhouette_sd_degrees", "silhouette_sd_degrees"},
      {"silhouette_sides", "silhouette_sides"}, {"heap_height_m", "heap_height_m"}, {"edge_radius_m", "edge_radius_m"}};
  for (AngleMethod m : all_angle_methods()) {
    columns.push_back({"angle_" + method_name(m) + "_degrees", "methods/" + method_name(m) + "/angle_degrees"});
    columns.push_back({"sensitivity_" + method_name(m) + "_degrees",
                       "methods/" + method_name(m) + "/sensitivity_range_degrees"});
  }
  TableCounts counts;
  std::ostringstream csv;
  csv << "point";
  for (const SweepVariable& v : sweep.variables) csv << "," << v.name;
  for (const auto& [name, path] : columns) csv << "," << name;
  csv << "\n";
  json rows = json::array();
  for (const SweepPoint& p : sweep.points) {
    json j;
    std::ifstream in(point_result(out, p.index));
    if (in) {
      try {
        j = json::parse(in);
      } catch (const json::exception&) {
        j = json::object();
      }
    }
    if (!j.is_object() || j.value("overrides", "") != p.signature()) {
      j = {{"status", "pending"}, {"seed", p.seed}, {"base", p.base}};
    }
    const std::string status = j.value("status", "pending");
    if (status == "ok") ++counts.finished;
    else if (status == "failed") ++counts.failed;
    else ++counts.pending;
    csv << p.index;
    json row = {{"point", p.index}};
    for (std::size_t k = 0; k < sweep.variables.size(); ++k) {
      const SweepVariable& v = sweep.variables[k];
      const json value = v.words.empty() ? json(p.values[k]) : json(v.text(p.values[k]));
      csv << "," << cell(value);
      row[v.name] = value;
    }
    for (const auto& [name, path] : columns) {
      const json v = at(j, path);
      csv << "," << cell(v);
      row[name] = v;
    }
    csv << "\n";
    rows.push_back(row);
  }
  json variables = json::array();
  for (const SweepVariable& v : sweep.variables) {
    variables.push_back({{"name", v.name}, {"key", v.key}, {"values", v.words.empty() ? json(v.values) : json(v.words)}});
  }
  const json table = {{"sweep", sweep.name}, {"description", sweep.description}, {"file", sweep.file.string()},
                      {"scene", sweep.scene.string()}, {"quick", sweep.quick}, {"variables", variables},
                      {"angle_method", method_name(kDefaultAngleMethod)}, {"rows", rows}};
  write_atomically(out / "results.csv", csv.str());
  write_atomically(out / "results.json", table.dump(1) + "\n");
  return counts;
}

}  // namespace sandpile
