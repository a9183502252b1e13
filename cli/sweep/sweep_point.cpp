#include "cli/sweep/sweep_point.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iomanip>
#include <nlohmann/json.hpp>
#include <sstream>

#include "analysis/heap_forces.hpp"
#include "analysis/formats/run_file_reader.hpp"
#include "analysis/axisymmetric_heap.hpp"
#include "analysis/drum_surface.hpp"
#include "analysis/scene_plate.hpp"
#include "analysis/surface_profile.hpp"
#include "analysis/heap_verdict.hpp"
#include "analysis/tail_criteria.hpp"
#include "sim/run_driver.hpp"

namespace sandpile {
namespace {

using nlohmann::json;

json side_json(const SideFit& s) {
  if (!s.ok) return {{"ok", false}, {"problem", s.problem}};
  return {{"ok", true}, {"angle_degrees", s.angle_degrees}, {"angle_error_degrees", s.angle_error_degrees},
          {"points", s.points}};
}

// A heap round an axis (the lifted cylinder): the radial profile's angle with the same keys as a
// slot's, its one side as `left`, and the silhouettes' mean and spread beside it.
json analyse_round(const Scene& scene, const Frame& frame) {
  const HeapAxis axis = *heap_axis_of_scene(scene);
  const double d = scene.fill->diameter;
  const AxisymmetricAngle a = measure_axisymmetric_heap(frame, axis, d);
  const SideFit& side = a.radial.result.left;
  const HeapVerdict verdict = heap_verdict(a.radial_profile, a.radial.result, d);
  json j;
  j["geometry"] = "axisymmetric";
  j["method"] = method_name(kDefaultAngleMethod);
  j["heap_particles"] = a.radial_profile.heap_particles;
  j["heap_height_m"] = a.radial_profile.heap_height;
  j["heap_formed"] = verdict.formed;
  j["angle_ok"] = side.ok && verdict.formed;
  if (side.ok && verdict.formed) {
    j["angle_degrees"] = side.angle_degrees;
    j["angle_error_degrees"] = side.angle_error_degrees;
  } else if (side.ok) {
    j["fitted_angle_degrees"] = side.angle_degrees;
  }
  if (!verdict.formed) j["angle_problem"] = "no heap: " + verdict.reason;
  j["left"] = verdict.formed ? side_json(side) : json{{"ok", false}, {"problem", "no heap"}};
  j["right"] = {{"ok", false}, {"problem", "a heap round an axis has one side, all the way round"}};
  j["sensitivity_range_degrees"] = a.radial.sensitivity_range_left;
  j["edge_radius_m"] = a.edge_radius;
  j["silhouette_sides"] = a.silhouette_sides;
  j["silhouette_mean_degrees"] = verdict.formed && a.silhouette_sides > 0 ? json(a.silhouette_mean_degrees) : json();
  j["silhouette_sd_degrees"] = verdict.formed && a.silhouette_sides > 1 ? json(a.silhouette_sd_degrees) : json();
  json methods = json::object();
  for (AngleMethod m : all_angle_methods()) {
    const MeasuredAngle c = measure_with_sensitivity(a.radial_profile, m, d);
    methods[method_name(m)] = {{"angle_degrees", c.result.left.ok && verdict.formed ? json(c.result.left.angle_degrees) : json()},
                               {"sensitivity_range_degrees", c.sensitivity_range_left}};
  }
  j["methods"] = methods;
  return j;
}

// A rotating drum: the dynamic angle, the mean over the frames from one revolution after the
// drum reached full speed (as `sandpile angle` takes it), in the slot's angle columns.
json analyse_drum(const Scene& scene, const std::filesystem::path& run_file) {
  const SceneDrum drum = *drum_of_scene(scene);
  std::vector<Frame> frames;
  for (std::size_t k = 0, n = count_run_frames(run_file); k < n; ++k) frames.push_back(read_run_frame(run_file, long(k), false));
  const DrumDynamicAngle a = drum_dynamic_angle(frames, drum.axis, scene.fill->diameter, drum.averaged_from());
  json j;
  j["geometry"] = "rotating drum";
  j["method"] = "drum_surface";
  j["heap_formed"] = a.fitted > 0;  // a flowing surface, not a heap: "formed" where one was fitted
  j["angle_ok"] = a.fitted > 0;
  j["left"] = {{"ok", false}, {"problem", "a drum's surface is one line"}};
  j["right"] = j["left"];
  j["frames_fitted"] = a.fitted;
  if (a.fitted == 0) {
    j["angle_problem"] = "no frame from t = " + std::to_string(drum.averaged_from()) + " s on had a surface to fit";
    return j;
  }
  j["angle_degrees"] = a.mean_degrees;
  j["angle_error_degrees"] = a.se_degrees;  // the frames' se: a lower bound (they are correlated)
  j["sensitivity_range_degrees"] = json();
  return j;
}

json analyse(const Scene& scene, const std::filesystem::path& run_file) {
  if (scene.drum) return analyse_drum(scene, run_file);
  const Frame frame = read_run_frame(run_file, -1, true);
  if (scene.heap_base) return analyse_round(scene, frame);
  const PlateGeometry plate = *plate_of_scene(scene);
  const double d = scene.fill->diameter;
  const SurfaceProfile profile = surface_profile(frame, plate, d);
  const MeasuredAngle m = measure_with_sensitivity(profile, kDefaultAngleMethod, d);
  json j;
  j["method"] = method_name(kDefaultAngleMethod);
  j["heap_particles"] = profile.heap_particles;
  j["heap_height_m"] = profile.heap_height;
  // A layer left on the plate, or a surface that does not rise, is no heap: no angle (analysis/heap_verdict.hpp).
  const HeapVerdict verdict = heap_verdict(profile, m.result, d);
  j["heap_formed"] = verdict.formed;
  j["angle_ok"] = m.result.ok && verdict.formed;
  if (m.result.ok && verdict.formed) {
    j["angle_degrees"] = m.result.angle_degrees;
    j["angle_error_degrees"] = m.result.angle_error_degrees;
  } else if (m.result.ok) {
    j["fitted_angle_degrees"] = m.result.angle_degrees;
  }
  if (!verdict.formed) j["angle_problem"] = "no heap: " + verdict.reason;
  else if (!m.result.problem.empty()) j["angle_problem"] = m.result.problem;
  // A run without a heap has no side angles either (the table's angle columns stay empty).
  const json no_side = {{"ok", false}, {"problem", "no heap"}};
  j["left"] = verdict.formed ? side_json(m.result.left) : no_side;
  j["right"] = verdict.formed ? side_json(m.result.right) : no_side;
  j["sensitivity_range_degrees"] = m.sensitivity_range_degrees;
  j["sensitivity_range_left_degrees"] = m.sensitivity_range_left;
  j["sensitivity_range_right_degrees"] = m.sensitivity_range_right;
  // Every candidate criterion, so the method comparison can be made on any sweep's runs.
  json methods = json::object();
  for (AngleMethod a : all_angle_methods()) {
    const MeasuredAngle c = measure_with_sensitivity(profile, a, d);
    methods[method_name(a)] = {{"angle_degrees", c.result.ok && verdict.formed ? json(c.result.angle_degrees) : json()},
                               {"sensitivity_range_degrees", c.sensitivity_range_degrees}};
  }
  j["methods"] = methods;
  const double g = scene.gravity.norm();
  const HeapForces f = heap_forces(frame, plate, scene.material.density, g);
  j["tangential_force_Ft"] = f.tangential_force;
  j["rolling_torque_M_per_s2"] = f.rolling_torque;
  j["rolling_torque_normalised"] = f.rolling_torque_normalised;
  return j;
}

}  // namespace

std::filesystem::path point_directory(const std::filesystem::path& out, std::size_t index) {
  std::ostringstream name;
  name << std::setw(4) << std::setfill('0') << index;
  return out / "points" / name.str();
}

std::filesystem::path point_result(const std::filesystem::path& out, std::size_t index) {
  return point_directory(out, index) / "result.json";
}

bool point_finished(const std::filesystem::path& out, const SweepPoint& point) {
  std::ifstream in(point_result(out, point.index));
  if (!in) return false;
  try {
    const json j = json::parse(in);
    return j.value("status", "") == "ok" && j.value("overrides", "") == point.signature();
  } catch (const json::exception&) {
    return false;
  }
}

void write_atomically(const std::filesystem::path& path, const std::string& text) {
  const std::filesystem::path temporary = path.string() + ".partial";
  {
    std::ofstream out(temporary);
    if (!out) throw std::runtime_error(temporary.string() + ": cannot write");
    out << text;
    out.flush();
    if (!out) throw std::runtime_error(temporary.string() + ": write failed");
  }
  std::filesystem::rename(temporary, path);
}

void run_point(const Sweep& sweep, const SweepPoint& point, const std::filesystem::path& out,
               const PointOptions& options) {
  const std::filesystem::path dir = point_directory(out, point.index);
  std::filesystem::remove_all(dir);  // a half-finished attempt starts again
  std::filesystem::create_directories(dir);
  json j;
  j["point"] = point.index;
  j["sweep"] = sweep.name;
  j["overrides"] = point.signature();
  j["seed"] = point.seed;
  j["base"] = point.base;
  json varied = json::object();
  for (std::size_t k = 0; k < sweep.variables.size(); ++k) {
    const SweepVariable& v = sweep.variables[k];
    varied[v.name] = v.words.empty() ? json(point.values[k]) : json(v.text(point.values[k]));
  }
  j["varied"] = varied;
  try {
    const Scene scene = load_scene_with_overrides(sweep.scene, point.overrides);
    std::ofstream log(dir / "log.txt");
    RunOptions run;
    run.out_dir = dir;
    run.threads = options.threads;
    run.progress_every_seconds = 0.0;  // the sweep prints its own progress
    const RunSummary s = run_scene(scene, run, log);
    j["threads"] = options.threads;
    j["wall_seconds"] = s.wall_seconds;
    j["steps"] = s.steps;
    j["time_step_s"] = s.time_step;
    j["particle_steps_per_second"] = s.particle_steps_per_second;
    j["simulated_time_s"] = s.simulated_time;
    j["spheres_on_plate"] = s.particles_on_plate;
    j["initial_spheres"] = s.initial_particles;
    j["at_rest"] = s.at_rest;
    j["rest_time_s"] = s.rest_time ? json(*s.rest_time) : json();
    double opening = 0.0;  // when the last removed wall (the gates) went
    for (const Wall& w : scene.walls) {
      if (std::isfinite(w.removed_at)) opening = std::max(opening, w.removed_at);
    }
    j["rest_after_opening_s"] = s.rest_time ? json(*s.rest_time - opening) : json();
    j.update(analyse(scene, dir / "run.h5"));
    if (!options.keep_run) std::filesystem::remove(dir / "run.h5");
    j["status"] = "ok";
    write_atomically(dir / "result.json", j.dump(1) + "\n");
  } catch (const std::exception& e) {
    j["status"] = "failed";
    j["error"] = e.what();
    write_atomically(dir / "result.json", j.dump(1) + "\n");
    throw;
  }
}

}  // namespace sandpile
