// The analysis of a Frame, as `sandpile angle` and `sandpile profile` compute it: the same
// functions (cli/angle_report.hpp), so the dict is the command's JSON, key for key.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "analysis/tail_criteria.hpp"
#include "cli/angle_report.hpp"
#include "cli/axisymmetric_angle_report.hpp"
#include "cli/drum_angle_report.hpp"
#include "cli/arches_report.hpp"
#include "cli/base_pressure_report.hpp"
#include "cli/chains_report.hpp"
#include "cli/history_report.hpp"
#include "cli/network_pool.hpp"
#include "cli/network_report.hpp"
#include "cli/stress_report.hpp"
#include "python/bindings.hpp"

namespace py = pybind11;

namespace sandpile::python {
namespace {

py::object angle(const PyFrame& f, const std::optional<std::string>& method, double bin,
                 const std::optional<std::vector<double>>& window_fraction,
                 const std::optional<std::vector<double>>& window_distance, double alpha_probe, int azimuths) {
  cli::AngleOptions o;
  o.method = method.value_or(method_name(kDefaultAngleMethod));
  o.bin = bin;
  o.alpha_probe = alpha_probe;
  for (const auto& [name, window] : {std::pair{"window_fraction", &window_fraction}, {"window_distance", &window_distance}}) {
    if (*window && (*window)->size() != 2) throw std::invalid_argument(std::string(name) + ": expected (lower, upper)");
  }
  o.window_fraction = window_fraction.value_or(std::vector<double>{});
  o.window_distance = window_distance.value_or(std::vector<double>{});
  // A rotating drum and a heap round an axis (the lifted cylinder) are measured as `sandpile
  // angle` measures them: the drum over its run's frames from one revolution after full speed.
  if (const std::optional<SceneDrum> drum = f.source.drum()) {
    std::string text;
    {
      py::gil_scoped_release unlocked;
      const std::vector<Frame> frames = f.source.load_series(false);
      const double d = frames.empty() ? 0.0 : cli::typical_diameter(frames.back());
      text = cli::drum_angle_report(frames, drum->axis, d, bin, drum->averaged_from(), f.input).dump();
    }
    return to_python(text);
  }
  const std::optional<HeapAxis> axis = f.source.heap_axis();
  std::string text;
  {
    py::gil_scoped_release unlocked;
    text = axis ? cli::axisymmetric_angle_report(*f.frame, *axis, cli::typical_diameter(*f.frame, *axis), o, azimuths,
                                                 f.input).dump()
                : cli::angle_report(*f.frame, f.require_plate(), o, f.input).dump();
  }
  return to_python(text);
}

py::dict side_arrays(const std::vector<ProfilePoint>& side) {
  py::array_t<double> s(py::ssize_t(side.size())), x(py::ssize_t(side.size())), h(py::ssize_t(side.size()));
  for (std::size_t k = 0; k < side.size(); ++k) {
    s.mutable_at(k) = side[k].distance_from_edge, x.mutable_at(k) = side[k].x, h.mutable_at(k) = side[k].height;
  }
  py::dict d;
  d["distance_from_edge_m"] = s, d["x_m"] = x, d["height_m"] = h;
  return d;
}

py::dict profile(const PyFrame& f, const std::string& method, double bin, double alpha_probe) {
  const SurfaceProfile p = cli::chosen_profile(*f.frame, f.require_plate(), method, bin, alpha_probe);
  py::dict d;
  d["left"] = side_arrays(p.left), d["right"] = side_arrays(p.right);
  d["bin_width_m"] = p.bin_width, d["heap_height_m"] = p.heap_height, d["heap_particles"] = p.heap_particles;
  return d;
}

// The columns of `sandpile history`'s CSV, one array each, over every frame of the source.
py::dict history(const Path& path, const Strings& contacts, const Strings& wall_contacts, const Strings& contact_columns,
                 const Strings& wall_contact_columns, const Strings& liggghts_contacts,
                 const Strings& liggghts_wall_contacts, const std::optional<std::vector<double>>& plate,
                 const std::optional<std::string>& scene, std::optional<double> density,
                 std::optional<double> rolling_friction, std::optional<double> wall_rolling_friction, double gravity) {
  const cli::FrameSource source = frame_source(path, -1L, std::nullopt, contacts, wall_contacts, contact_columns,
                                               wall_contact_columns, liggghts_contacts, liggghts_wall_contacts, plate,
                                               scene);
  std::vector<cli::HistoryRow> rows;
  {
    py::gil_scoped_release unlocked;
    rows = cli::heap_history(source, {density, rolling_friction, wall_rolling_friction, gravity});
  }
  const auto column = [&](auto value) {
    py::array_t<double> a(py::ssize_t(rows.size()));
    for (std::size_t k = 0; k < rows.size(); ++k) a.mutable_at(k) = double(value(rows[k]));
    return a;
  };
  py::dict d;
  d["time_s"] = column([](const cli::HistoryRow& r) { return r.forces.time; });
  py::array_t<std::int64_t> steps(py::ssize_t(rows.size()));
  py::array_t<std::int64_t> particles(py::ssize_t(rows.size()));
  for (std::size_t k = 0; k < rows.size(); ++k) {
    steps.mutable_at(k) = rows[k].step, particles.mutable_at(k) = std::int64_t(rows[k].forces.particles);
  }
  d["step"] = steps;
  d["particles_on_plate"] = particles;
  d["tangential_force_Ft"] = column([](const cli::HistoryRow& r) { return r.forces.tangential_force; });
  d["rolling_torque_M_per_s2"] = column([](const cli::HistoryRow& r) { return r.forces.rolling_torque; });
  d["rolling_torque_over_mgd"] = column([](const cli::HistoryRow& r) { return r.forces.rolling_torque_normalised; });
  d["kinetic_energy_J"] = column([](const cli::HistoryRow& r) { return r.forces.kinetic_energy; });
  return d;
}

// "heap", "all", or a box: ("box", x0, x1, y0, y1, z0, z1) or the six numbers alone (m).
std::vector<std::string> region_words(const py::object& region) {
  if (py::isinstance<py::str>(region)) return {region.cast<std::string>()};
  std::vector<std::string> words;
  for (const py::handle item : region) {
    words.push_back(py::isinstance<py::str>(item) ? item.cast<std::string>() : py::repr(py::cast(item.cast<double>())).cast<std::string>());
  }
  if (words.size() == 6) words.insert(words.begin(), "box");
  return words;
}

// One Frame, or a list of them (the seeds of one heap).
std::vector<PyFrame> frames_of(const py::object& frames) {
  std::vector<PyFrame> held;
  if (py::isinstance<PyFrame>(frames)) held.push_back(frames.cast<PyFrame>());
  else for (const py::handle f : frames) held.push_back(f.cast<PyFrame>());
  return held;
}

std::vector<cli::SourcedFrame> sourced(const std::vector<PyFrame>& held) {
  std::vector<cli::SourcedFrame> out;
  for (const PyFrame& f : held) out.push_back({&f.source, f.frame.get()});
  return out;
}

py::object network_stats(const py::object& frames, const py::object& region, std::optional<double> sliding_friction,
                         double sliding_tolerance, double force_threshold, std::optional<int> rattler_min_contacts,
                         int bins_per_decade, double tail_bin_width, double power_law_from, double surface_cell_reach, bool voronoi) {
  cli::NetworkOptions o;
  o.region = region_words(region);
  o.sliding_friction = sliding_friction;
  o.sliding_tolerance = sliding_tolerance;
  o.force_threshold = force_threshold;
  o.rattler_min_contacts = rattler_min_contacts;
  o.bins_per_decade = bins_per_decade;
  o.tail_bin_width = tail_bin_width;
  o.power_law_from = power_law_from;
  o.surface_cell_reach = surface_cell_reach;
  o.voronoi = voronoi;
  // One Frame: its report; a list (seeds of one heap): each one's and the pooled numbers.
  const bool one = py::isinstance<PyFrame>(frames);
  const std::vector<PyFrame> held = frames_of(frames);
  std::string text;
  {
    py::gil_scoped_release unlocked;
    text = one ? cli::network_report(held[0].source, *held[0].frame, o).json.dump()
               : cli::pooled_network_report(sourced(held), o).dump();
  }
  return to_python(text);
}

// A grid field as a numpy array indexed [k, j, i] (z, y, x), with `components` trailing axes.
template <class Value>
py::array_t<double> grid_array(const FieldGrid& g, const std::vector<Value>& values, const std::vector<py::ssize_t>& components,
                               void (*copy)(const Value&, double*)) {
  std::vector<py::ssize_t> shape{g.points[2], g.points[1], g.points[0]};
  shape.insert(shape.end(), components.begin(), components.end());
  py::array_t<double> a(shape);
  double* out = a.mutable_data();
  py::ssize_t per = 1;
  for (py::ssize_t c : components) per *= c;
  for (std::size_t n = 0; n < values.size(); ++n) copy(values[n], out + py::ssize_t(n) * per);  // x fastest, as the grid
  return a;
}

void copy_scalar(const double& v, double* out) { out[0] = v; }
void copy_vector(const Vec3& v, double* out) {
  for (int a = 0; a < 3; ++a) out[a] = v[a];
}
void copy_tensor(const Mat3& t, double* out) {
  for (int a = 0; a < 3; ++a) {
    for (int b = 0; b < 3; ++b) out[3 * a + b] = t(a, b);
  }
}

py::object stress_fields(const PyFrame& f, const py::object& region, const std::string& kernel, std::optional<double> width,
                         std::optional<double> spacing, std::optional<double> density, double material_share) {
  cli::StressOptions o;
  o.region = region_words(region);
  o.kernel = kernel;
  o.width = width;
  o.spacing = spacing;
  o.density = density;
  o.material_share = material_share;
  std::optional<cli::StressReport> report;
  {
    py::gil_scoped_release unlocked;
    report.emplace(cli::stress_report(f.source, *f.frame, o));
  }
  py::dict out = to_python(report->json.dump()).cast<py::dict>();
  const CoarseGrainedFields& c = report->fields;
  const FieldGrid& g = c.grid;
  py::dict fields;
  for (int a = 0; a < 3; ++a) {
    py::array_t<double> axis(g.points[a]);
    for (int n = 0; n < g.points[a]; ++n) axis.mutable_at(n) = g.origin[a] + n * g.spacing;
    fields[a == 0 ? "x" : a == 1 ? "y" : "z"] = axis;
  }
  std::vector<Vec3> velocity(g.size());
  std::vector<Mat3> stress(g.size());
  for (std::size_t n = 0; n < g.size(); ++n) velocity[n] = c.velocity(n), stress[n] = c.stress(n);
  fields["density"] = grid_array(g, c.density, {}, copy_scalar);
  fields["velocity"] = grid_array(g, velocity, {3}, copy_vector);
  fields["stress"] = grid_array(g, stress, {3, 3}, copy_tensor);
  fields["contact_stress"] = grid_array(g, c.contact_stress, {3, 3}, copy_tensor);
  fields["wall_stress"] = grid_array(g, c.wall_stress, {3, 3}, copy_tensor);
  fields["kinetic_stress"] = grid_array(g, c.kinetic_stress, {3, 3}, copy_tensor);
  fields["wall_force_density"] = grid_array(g, c.wall_force_density, {3}, copy_vector);
  fields["balance_residual"] = grid_array(g, report->balance.residual, {3}, copy_vector);
  out["fields"] = fields;
  return out;
}

py::object chains(const PyFrame& f, const py::object& region, double max_angle, std::size_t min_length) {
  cli::ChainsOptions o;
  o.region = region_words(region);
  o.chain.max_angle_degrees = max_angle;
  o.chain.min_length = min_length;
  std::string text;
  {
    py::gil_scoped_release unlocked;
    text = cli::chains_report(f.source, *f.frame, o).json.dump();
  }
  return to_python(text);
}

// One Frame, or several (seeds of one heap), as `sandpile base-pressure` pools its inputs.
py::object base_pressure(const py::object& frames, double bin, std::optional<double> centre,
                         std::optional<double> density, std::optional<double> gravity, bool field) {
  const std::vector<PyFrame> held = frames_of(frames);
  std::string text;
  {
    py::gil_scoped_release unlocked;
    text = cli::base_pressure_report(sourced(held), {bin, centre, density, gravity, field}).dump();
  }
  return to_python(text);
}

py::object arches(const PyFrame& f, int thickness_bins) {
  std::string text;
  {
    py::gil_scoped_release unlocked;
    text = cli::arches_report(f.source, *f.frame, thickness_bins).dump();
  }
  return to_python(text);
}

}  // namespace

py::object to_python(const std::string& json_text) { return py::module_::import("json").attr("loads")(json_text); }

void bind_analysis(py::module_& m) {
  m.def("angle", &angle, py::arg("frame"), py::arg("method") = py::none(), py::kw_only(), py::arg("bin") = 1.0,
        py::arg("window_fraction") = py::none(), py::arg("window_distance") = py::none(),
        py::arg("alpha_probe") = 1.0, py::arg("azimuths") = 4,
        "The repose angle of the heap on the frame's plate: the dict `sandpile angle` prints as JSON (every tail "
        "criterion on both surfaces, the chosen one as 'result', window sensitivity). method: foot_layer (default), "
        "slope_run, height_fraction or apex_distance; bin and alpha_probe in diameters; window_fraction or "
        "window_distance (lower, upper) for a fixed window. A heap round an axis (the lifted cylinder) gives the "
        "radial profile's angle as 'result' and the silhouettes from `azimuths` views; a rotating drum's run its "
        "dynamic angle over the frames from one revolution after full speed.");
  m.def("profile", &profile, py::arg("frame"), py::arg("method") = "bins", py::kw_only(), py::arg("bin") = 1.0,
        py::arg("alpha_probe") = 1.0,
        "The heap's surface points as `sandpile profile` lists them: {'left': {...}, 'right': {...}} with arrays "
        "distance_from_edge_m, x_m, height_m; method bins (highest top per bin) or alpha (exposed spheres).");
  m.def("history", &history, py::arg("path"), py::kw_only(), py::arg("contacts") = py::none(),
        py::arg("wall_contacts") = py::none(), py::arg("contact_columns") = py::none(),
        py::arg("wall_contact_columns") = py::none(), py::arg("liggghts_contacts") = py::none(),
        py::arg("liggghts_wall_contacts") = py::none(), py::arg("plate") = py::none(), py::arg("scene") = py::none(),
        py::arg("density") = py::none(), py::arg("rolling_friction") = py::none(),
        py::arg("wall_rolling_friction") = py::none(), py::arg("gravity") = 9.81,
        "F_t, M and the kinetic energy of the heap over every frame, as `sandpile history` computes them: a dict "
        "of arrays named as its CSV columns (time_s, step, particles_on_plate, tangential_force_Ft, "
        "rolling_torque_M_per_s2, rolling_torque_over_mgd, kinetic_energy_J). Dumps need contacts, density and "
        "rolling_friction (mu_r in m); rolling_friction, wall_rolling_friction and gravity are for dumps (a run "
        "file's scene and contacts give them).");
  const cli::NetworkOptions defaults;
  m.def("network_stats", &network_stats, py::arg("frames"), py::kw_only(), py::arg("region") = "heap",
        py::arg("sliding_friction") = py::none(), py::arg("sliding_tolerance") = defaults.sliding_tolerance,
        py::arg("force_threshold") = defaults.force_threshold,
        py::arg("rattler_min_contacts") = py::none(),
        py::arg("bins_per_decade") = defaults.bins_per_decade, py::arg("tail_bin_width") = defaults.tail_bin_width,
        py::arg("power_law_from") = defaults.power_law_from,
        py::arg("surface_cell_reach") = defaults.surface_cell_reach, py::arg("voronoi") = defaults.voronoi,
        "The contact-network measures of the frame (docs/NETWORK.md): the dict `sandpile network-stats` prints; for "
        "a list of frames (seeds of one heap), each one's and their pooled numbers, as for several run.h5. "
        "region: 'heap' (default), 'all', or a box ('box', x0, x1, y0, y1, z0, z1) in metres. voronoi=False is "
        "--no-voronoi.");
  const cli::StressOptions stress_defaults;
  m.def("stress_fields", &stress_fields, py::arg("frame"), py::kw_only(), py::arg("region") = "heap",
        py::arg("kernel") = stress_defaults.kernel, py::arg("width") = py::none(), py::arg("spacing") = py::none(),
        py::arg("density") = py::none(), py::arg("material_share") = stress_defaults.material_share,
        "Coarse-grained fields of the frame (docs/NETWORK.md): the frame's entry of `sandpile stress`'s "
        "stress.json, plus 'fields': the grid's axes x, y, z and numpy arrays indexed [z, y, x] (density; "
        "velocity, wall_force_density, balance_residual [..., 3]; stress, contact_stress, wall_stress, "
        "kinetic_stress [..., 3, 3], compression positive). width and spacing in metres.");
  const ForceChainOptions chain_defaults;
  m.def("chains", &chains, py::arg("frame"), py::kw_only(), py::arg("region") = "heap",
        py::arg("max_angle") = chain_defaults.max_angle_degrees, py::arg("min_length") = chain_defaults.min_length,
        "The force chains of the frame after Peters et al. 2005 (docs/NETWORK.md): the dict `sandpile chains` prints. "
        "max_angle in degrees.");
  m.def("arches", &arches, py::arg("frame"), py::kw_only(), py::arg("thickness_bins") = 8,
        "How the heap's weight reaches the plate and the walls: the dict `sandpile arches` prints (a run.h5's "
        "frame: only run files know their walls).");
  m.def("base_pressure", &base_pressure, py::arg("frames"), py::kw_only(), py::arg("bin") = 1.0,
        py::arg("centre") = py::none(), py::arg("density") = py::none(), py::arg("gravity") = py::none(),
        py::arg("field") = false,
        "The pressure on the plate under the heap against distance from its centre, and the centre-to-peak "
        "ratio: the dict `sandpile base-pressure` prints. frames: one Frame, or a list of them (seeds of one heap: "
        "means and standard errors). bin in diameters; centre (m) defaults to the plate's centre. field: also "
        "the coarse-grained field's pressure at the base (--field).");
}

}  // namespace sandpile::python
