#include "sim/scene/scene_parser.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <tuple>
#include <toml++/toml.h>

#include "sim/physics/contact/restitution.hpp"
#include "sim/scene/discharge_box.hpp"
#include "sim/scene/insertion_reader.hpp"
#include "sim/scene/lifted_cylinder.hpp"
#include "sim/scene/poured_cone.hpp"
#include "sim/scene/rotating_drum.hpp"
#include "sim/scene/scene_limits.hpp"
#include "sim/scene/size_distribution.hpp"
#include "sim/scene/toml_table_reader.hpp"
#include "sim/scene/wall_reader.hpp"
#include "sim/scene/scene_error.hpp"

namespace sandpile {
namespace {

TableReader required_table(TableReader& root, const std::string& key) {
  const toml::table* t = root.subtable(key);
  if (!t) root.fail("", "missing table [" + key + "]");
  const std::string name = root.name() == TableReader::kTopLevel ? key : root.name() + "." + key;
  return TableReader(*t, name, root.file());
}

void read_run(TableReader t, Scene& scene) {
  scene.end_time = t.positive("end_time", "s");
  if (t.has("time_step")) {
    const std::string expected = "\"auto\" or a positive number (s)";
    if (t.is_string("time_step")) {
      if (t.string("time_step", expected) != "auto") t.fail("time_step", expected);
    } else {
      scene.time_step = t.positive("time_step", "s, or \"auto\"");
    }
  }
  if (t.has("time_step_fraction")) {
    scene.time_step_fraction = t.positive("time_step_fraction", "a fraction of min(T_R, t_c)");
    if (scene.time_step_fraction > 0.3183) {
      t.fail("time_step_fraction", "at most 1/pi = 0.318 (larger steps are not stable)");
    }
  }
  if (t.has("seed")) {
    const std::int64_t seed = t.integer("seed", "a non-negative integer");
    if (seed < 0) t.fail("seed", "a non-negative integer");
    scene.seed = std::uint64_t(seed);
  }
  scene.neighbor_skin_diameters = t.has("neighbor_skin") ? t.positive("neighbor_skin", "units of the largest diameter") : 0.3;
  scene.max_impact_speed = t.optional_positive("max_impact_speed", "m/s");
  t.finish();
}

void read_material(TableReader t, Scene& scene) {
  scene.material.density = t.positive("density", "kg/m^3");
  scene.material.youngs_modulus = t.positive("youngs_modulus", "Pa");
  const double nu = t.number("poisson_ratio", "a number in (-1, 1)");
  if (!(nu > -1.0 && nu < 1.0)) t.fail("poisson_ratio", "a number in (-1, 1)");
  if (nu >= 0.5) {
    scene.warnings.push_back(t.file() + ": [material] poisson_ratio = " + std::to_string(nu) +
                             " is not below 0.5, the bound for an isotropic elastic solid "
                             "(the paper's range goes to 0.7); the run goes on with it");
  }
  scene.material.poisson_ratio = nu;
  t.finish();
}

// `damping = c` as the paper gives it, or `restitution = e`, turned into the c of our own law.
void read_damping_or_restitution(TableReader& t, ContactCoefficients& c) {
  if (t.has("damping") && t.has("restitution")) {
    t.fail("restitution", "either damping or restitution, not both (restitution sets the damping)");
  }
  if (!t.has("restitution")) {
    c.damping = t.non_negative("damping", "dimensionless; or give restitution instead");
    return;
  }
  const std::string expected = "a restitution coefficient in [" +
                               std::to_string(restitution::smallest_reachable()) + ", 1]";
  const double e = t.number("restitution", expected);
  if (!(e >= restitution::smallest_reachable() && e <= 1.0)) t.fail("restitution", expected);
  c.restitution = e;
  c.damping = restitution::damping_for(e);
}

ContactCoefficients read_contact(TableReader t) {
  ContactCoefficients c;
  c.sliding_friction = t.non_negative("sliding_friction", "dimensionless");
  c.rolling_friction = t.non_negative("rolling_friction", "a length in m");
  read_damping_or_restitution(t, c);
  t.finish();
  return c;
}

ParticleSpec read_listed_particle(TableReader t) {
  ParticleSpec p;
  p.position = t.vector("position", "m");
  p.velocity = t.vector_or("velocity", "m/s", Vec3::Zero());
  p.angular_velocity = t.vector_or("angular_velocity", "rad/s", Vec3::Zero());
  p.diameter = t.positive("diameter", "m");
  t.finish();
  return p;
}

// A number in a TOML array (toml++'s value<double>() is empty for an integer beyond 2^53).
std::optional<double> number_in_array(const toml::node& n) {
  if (n.is_integer()) return double(n.as_integer()->get());
  if (n.is_floating_point() && std::isfinite(n.as_floating_point()->get())) return n.as_floating_point()->get();
  return std::nullopt;
}

// `sieve = [[size_m, fraction_passing], ...]`: a cumulative mass-passing table as labs report it.
// It must start at 0 passing: the mass below the smallest sieve would have no size to be drawn at.
void read_sieve(TableReader& t, SizeDistributionSpec& s) {
  const std::string expected = "an array of rows [size_m, fraction_passing], sizes increasing, passing from 0 to 1";
  const toml::array& rows = t.array("sieve", expected);
  if (rows.size() < 2) t.fail("sieve", "at least two rows [size_m, fraction_passing], from 0 passing to 1");
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const std::string row = "row " + std::to_string(k + 1) + " of " + std::to_string(rows.size());
    const toml::array* pair = rows[k].as_array();
    if (!pair || pair->size() != 2) t.fail("sieve", row + ": expected [size_m, fraction_passing]", &rows[k]);
    const auto size = number_in_array(*pair->get(0)), passing = number_in_array(*pair->get(1));
    if (!size || !(*size > 0.0)) t.fail("sieve", row + ": a positive size in m", pair->get(0));
    if (!passing || !(*passing >= 0.0 && *passing <= 1.0)) {
      t.fail("sieve", row + ": a fraction passing in [0, 1]", pair->get(1));
    }
    if (k > 0 && !(*size > s.sieve.back().size)) {
      std::ostringstream e;
      e << row << ": sizes increasing (row " << k << " has " << s.sieve.back().size << " m)";
      t.fail("sieve", e.str(), pair->get(0));
    }
    if (k > 0 && *passing < s.sieve.back().passing) {
      std::ostringstream e;
      e << row << ": fractions passing that do not decrease (row " << k << " passes " << s.sieve.back().passing << ")";
      t.fail("sieve", e.str(), pair->get(1));
    }
    s.sieve.push_back({*size, *passing});
  }
  if (s.sieve.front().passing != 0.0) {
    t.fail("sieve", "row 1: a fraction passing of 0 at the smallest size (the mass below it would have no size to be "
                    "drawn at; add a row [smaller size, 0] for the fines)", rows[0].as_array()->get(1));
  }
  if (s.sieve.back().passing != 1.0) {
    t.fail("sieve", "row " + std::to_string(rows.size()) + ": a fraction passing of 1 at the largest size (all the mass passes it)",
           rows[rows.size() - 1].as_array()->get(1));
  }
}

// `[particles] size_distribution = { law = ..., ... }` (or a [particles.size_distribution] table):
// the keys into a plain spec; sim/scene/size_distribution.cpp knows the laws.
SizeDistributionSpec read_size_distribution(TableReader t) {
  SizeDistributionSpec s;
  std::vector<std::string> keys;  // the law's own keys, for a key of another law
  if (t.has("sieve")) {
    if (t.has("law")) t.fail("law", "no law with a sieve table (the table is the distribution)");
    s.law = SizeLaw::sieve;
    read_sieve(t, s);
    keys = {"sieve", "min", "max", "by"};
  } else {
    const std::string expected = "\"lognormal\" (keys d50, sigma), \"normal\" (mean, sd) or \"uniform\" (min, max); "
                                 "or a sieve table instead of a law";
    const std::string law = t.string("law", expected);
    if (law == "lognormal") {
      s.law = SizeLaw::lognormal;
      s.d50 = t.positive("d50", "m, the median diameter of the stated measure");
      s.sigma = t.positive("sigma", "the standard deviation of ln d");
      keys = {"law", "d50", "sigma", "min", "max", "by"};
    } else if (law == "normal") {
      s.law = SizeLaw::normal;
      s.mean = t.positive("mean", "m, the mean (and median) diameter of the stated measure");
      s.sd = t.positive("sd", "m, the standard deviation of d");
      keys = {"law", "mean", "sd", "min", "max", "by"};
    } else if (law == "uniform") {
      s.law = SizeLaw::uniform;
      keys = {"law", "min", "max", "by"};
    } else {
      t.fail("law", expected);
    }
  }
  if (t.has("by")) {
    const std::string expected = s.law == SizeLaw::sieve
                                     ? "\"mass\" or left out: a sieve table gives the mass passing"
                                     : "\"number\" (the default: the law is the share of the spheres) or \"mass\" "
                                       "(the share of their mass)";
    const std::string by = t.string("by", expected);
    if (by == "mass") s.by = SizeMeasure::mass;
    else if (by != "number" || s.law == SizeLaw::sieve) t.fail("by", expected);
  }
  if (s.law == SizeLaw::sieve) s.by = SizeMeasure::mass;
  const bool bounds_required = s.law == SizeLaw::uniform;
  const std::string bound = bounds_required ? "m, a bound of the uniform law" : "m, a truncation of the law";
  if (bounds_required || t.has("min")) s.min = t.positive("min", bound);
  if (bounds_required || t.has("max")) s.max = t.positive("max", bound);
  if (s.min && s.max && !(*s.max > *s.min)) {
    std::ostringstream e;
    e << "more than min (" << *s.min << " m)";
    t.fail("max", e.str());
  }
  for (const char* other : {"law", "d50", "sigma", "mean", "sd", "sieve"}) {
    if (t.has(other) && std::find(keys.begin(), keys.end(), other) == keys.end()) {
      std::string own;
      for (const std::string& k : keys) own += (own.empty() ? "" : ", ") + k;
      t.fail(other, std::string("not a key of ") + (s.law == SizeLaw::sieve ? "a sieve table" : "the " + std::string(law_name(s.law)) + " law") +
                        " (its keys: " + own + ")");
    }
  }
  t.finish();
  if (const auto problem = find_problem(s)) t.fail(problem->key, problem->expected);
  // Every drawn diameter lies in the truncation: it must be within the diameters a scene may have
  // (sim/scene/scene_limits.hpp), blamed on the key that set each end.
  const SizeRange range = truncation(s);
  const char* spread = s.law == SizeLaw::lognormal ? "sigma" : s.law == SizeLaw::normal ? "sd" : "sieve";
  for (const auto& [end, given, value] : {std::tuple{"smallest", s.min.has_value(), range.min},
                                          std::tuple{"largest", s.max.has_value(), range.max}}) {
    if (value >= SceneLimits::min_diameter && value <= SceneLimits::max_diameter) continue;
    std::ostringstream e;
    e << "a truncation within the diameters a scene may have, [" << SceneLimits::min_diameter << ", "
      << SceneLimits::max_diameter << "] m; the " << end << " diameter would be " << value << " m";
    t.fail(given ? (std::string(end) == "smallest" ? "min" : "max") : spread, e.str());
  }
  return s;
}

// `from = "file"` (and `frame`): resolved against the scene file's folder.
void read_particle_import(TableReader& t, Scene& scene, bool has_container) {
  if (t.has("count")) t.fail("count", "no count with from: the spheres come from the file");
  if (t.has("size_distribution")) {
    t.fail("size_distribution", "no size_distribution with from: the spheres' sizes come from the file");
  }
  ParticleImport import;
  const std::filesystem::path given = t.string("from", "a file name (LIGGGHTS/LAMMPS dump or LAMMPS data file)");
  import.path = given.is_absolute() ? given.string()
                                    : (std::filesystem::path(t.file()).parent_path() / given).lexically_normal().string();
  if (t.has("frame")) import.frame = long(t.integer("frame", "a dump frame index (negative from the end)"));
  scene.particles_from = import;
  if (has_container) {
    // The container is sized in units of d: say which d.
    RandomFill none;
    none.diameter = t.positive("diameter", "m, the d the [container] sizes are given in");
    scene.fill = none;
  }
}

void read_particles(TableReader t, Scene& scene, bool has_container) {
  if (t.has("from")) {
    read_particle_import(t, scene, has_container);
  } else if (t.has("count")) {
    const std::int64_t count = t.integer("count", "a non-negative integer");
    if (count < 0 || count > 100'000'000) t.fail("count", "a non-negative integer (at most 1e8)");
    RandomFill fill;
    fill.count = std::size_t(count);
    if (const toml::table* sizes = t.subtable("size_distribution")) {
      if (t.has("diameter")) {
        t.fail("diameter", "no diameter with size_distribution (the scene's d is the distribution's d50)");
      }
      fill.size_distribution = read_size_distribution(TableReader(*sizes, t.name() + ".size_distribution", t.file()));
      fill.diameter = stated_diameter(*fill.size_distribution);
    } else {
      fill.diameter = t.positive("diameter", "m");
    }
    if (!has_container && count > 0) {
      fill.region_min = t.vector("region_min", "m, the lower corner of the fill box");
      fill.region_max = t.vector("region_max", "m, the upper corner of the fill box");
      const double r = 0.5 * fill.diameter;
      fill.region_min.array() += r;  // the region bounds the spheres, not their centres
      fill.region_max.array() -= r;
    }
    scene.fill = fill;
  } else if (has_container) {
    t.fail("count", "missing: the number of spheres to generate in the container (or from = \"file\")");
  } else if (t.has("size_distribution")) {
    t.fail("size_distribution", "a count too: the distribution gives the sizes of a random fill of count spheres");
  }
  if (const toml::array* list = t.array_of_tables("list")) {
    for (std::size_t k = 0; k < list->size(); ++k) {
      scene.particles.push_back(read_listed_particle(
          TableReader(*list->get(k)->as_table(), "particles.list." + std::to_string(k), t.file())));
    }
  }
  t.finish();
}

// The scene's d, that [container] sizes are given in: with a size distribution, its d50.
double container_diameter(const TableReader& t, const Scene& scene) {
  if (!scene.fill) {
    throw SceneError(t.file() + ": [particles] count and diameter (or size_distribution) are needed with a [container]");
  }
  return scene.fill->diameter;
}

void read_lifted_cylinder(TableReader& t, Scene& scene) {
  LiftedCylinder test;
  test.diameter = t.positive("diameter", "units of d, the tube's inner diameter");
  test.height = t.positive("height", "units of d, the tube's length");
  test.lift_at = t.non_negative("lift_at", "s, when the settled fill is lifted");
  test.lift_speed = t.positive("lift_speed", "m/s");
  test.lift_height = t.positive("lift_height", "units of d the tube rises before it is taken away");
  if (t.has("lift_ramp")) test.lift_ramp = t.non_negative("lift_ramp", "s from rest to the lift speed");
  if (t.has("fill_clearance")) test.fill_clearance = t.non_negative("fill_clearance", "units of d");
  if (t.has("base_diameter")) {
    test.base_diameter = t.positive("base_diameter", "units of d; leave it out for a floor without edge");
    if (*test.base_diameter < test.diameter) t.fail("base_diameter", "at least the tube's diameter (the tube stands on it)");
  }
  if (test.diameter < 2.0) t.fail("diameter", "at least 2 (units of d: a sphere must fit beside another)");
  if (test.fill_clearance + 1.0 >= test.height) t.fail("height", "more than fill_clearance + 1 (room for a fill)");
  const double d = container_diameter(t, scene);
  // A lift shorter than its ramps never reaches its speed and would rise more than lift_height.
  if (test.lift_ramp > test.lift_height * d / test.lift_speed) {
    t.fail("lift_ramp", "at most lift_height d / lift_speed = " + std::to_string(test.lift_height * d / test.lift_speed) +
                            " s (the lift must reach its speed)");
  }
  t.finish();
  build_lifted_cylinder(test, d, scene);
}

void read_rotating_drum(TableReader& t, Scene& scene) {
  RotatingDrum drum;
  drum.diameter = t.positive("diameter", "units of d, the drum's inside");
  drum.length = t.positive("length", "units of d, along its axis (y)");
  drum.rpm = t.positive("rpm", "turns per minute");
  if (t.has("spin_from")) drum.spin_from = t.non_negative("spin_from", "s, when the settled fill starts turning");
  if (t.has("spin_ramp")) drum.spin_ramp = t.non_negative("spin_ramp", "s from rest to full speed");
  if (drum.diameter < 3.0) t.fail("diameter", "at least 3 (units of d)");
  if (drum.length < 1.0) t.fail("length", "at least 1 (one sphere must fit)");
  t.finish();
  build_rotating_drum(drum, container_diameter(t, scene), scene);
}

// The container pours [particles] count spheres: none are filled in at the start.
void read_poured_cone(TableReader& t, Scene& scene) {
  PouredCone test;
  test.base_diameter = t.positive("base_diameter", "units of d, the disc the cone stands on");
  test.drop_height = t.positive("drop_height", "units of d, from the base up to the funnel's outlet");
  test.outlet_diameter = t.positive("outlet_diameter", "units of d, the stream's diameter at the outlet");
  test.outlet_speed = t.positive("outlet_speed", "m/s, the stream's speed leaving the outlet (downwards)");
  InsertionSpec rate;
  const std::string rate_key = read_stream_rate(t, "pour_rate", rate);
  if (t.has("pour_from")) test.pour_from = t.non_negative("pour_from", "s, when the first sphere leaves the outlet");
  if (test.outlet_diameter < 1.0) t.fail("outlet_diameter", "at least 1 (units of d: a sphere must pass)");
  if (test.drop_height < kOutletRegionLength) {
    t.fail("drop_height", "at least " + std::to_string(kOutletRegionLength) + " (the outlet's stream must clear the base)");
  }
  t.finish();
  const double d = container_diameter(t, scene);
  const std::uint64_t count = scene.fill->count;
  if (count == 0) t.fail("kind", "a [particles] count above 0: the number of spheres poured");
  scene.fill->count = 0;  // poured, not filled
  build_poured_cone(test, d, scene);
  StreamKeys keys;
  keys.region = "outlet_diameter";
  keys.rate = rate_key;
  keys.count = "kind";  // the count is [particles]'s
  keys.every = "outlet_speed";  // an event per 2 d of stream at the outlet speed
  scene.insertion = planned_insertion(t, poured_cone_stream(test, d, count, scene, rate), scene, keys);
  scene.rest_check_not_before = std::max(scene.rest_check_not_before, scene.insertion->last_event_time());
}

void read_container(TableReader t, Scene& scene) {
  const std::string expected = "\"discharge_box\" (the paper's slot), \"lifted_cylinder\", \"poured_cone\" or "
                               "\"rotating_drum\" (the lab's tests)";
  const std::string kind = t.string("kind", expected);
  if (kind == "lifted_cylinder") return read_lifted_cylinder(t, scene);
  if (kind == "poured_cone") return read_poured_cone(t, scene);
  if (kind == "rotating_drum") return read_rotating_drum(t, scene);
  if (kind != "discharge_box") t.fail("kind", expected);
  DischargeBox box;
  box.width = t.positive("width", "units of d");
  box.thickness = t.positive("thickness", "units of d");
  box.height = t.positive("height", "units of d");
  box.plate_width = t.positive("plate_width", "units of d");
  box.plate_height = t.positive("plate_height", "units of d");
  box.gates_open_at = t.non_negative("gates_open_at", "s");
  if (t.has("fill_clearance")) box.fill_clearance = t.non_negative("fill_clearance", "units of d");
  if (box.plate_width >= box.width) t.fail("plate_width", "less than width, leaving room for the outlets");
  if (box.plate_height + box.fill_clearance + 1.0 >= box.height) {
    t.fail("plate_height", "low enough to leave a fill region above the plate (below height - clearance - 1)");
  }
  if (box.thickness < 1.0) t.fail("thickness", "at least 1 (one sphere must fit)");
  std::optional<double> sink;
  if (t.has("sink_below")) sink = t.non_negative("sink_below", "units of d");
  t.finish();
  const double d = container_diameter(t, scene);
  build_discharge_box(box, d, scene);
  if (sink) scene.sink_below_height = *sink * d;
}

void read_stop(TableReader t, Scene& scene) {
  scene.at_rest_speed = t.non_negative("at_rest_speed", "m/s; 0 turns the check off");
  if (t.has("at_rest_duration")) scene.at_rest_duration = t.non_negative("at_rest_duration", "s");
  if (t.has("check_from")) scene.rest_check_from = t.non_negative("check_from", "s");
  t.finish();
}

void read_output(TableReader t, Scene& scene) {
  scene.output_interval = t.positive("interval", "s between snapshots");
  scene.output_contacts = t.boolean("contacts", true);
  scene.observables_interval = t.has("observables_interval")
                                   ? t.positive("observables_interval", "s")
                                   : scene.output_interval / 10.0;
  scene.checkpoint_interval = t.optional_positive("checkpoint_interval", "s of simulated time between checkpoints");
  t.finish();
}

// [start]: what to do with spheres that start overlapping (sim/scene/initial_geometry.hpp).
void read_start(TableReader t, Scene& scene) {
  if (t.has("tolerated_overlap")) {
    scene.start.tolerated_overlap = t.non_negative("tolerated_overlap", "a fraction of the smaller radius");
  }
  if (t.has("overlaps")) {
    const std::string expected = "\"refuse\" or \"separate\"";
    const std::string mode = t.string("overlaps", expected);
    if (mode != "refuse" && mode != "separate") t.fail("overlaps", expected);
    scene.start.separate_overlaps = mode == "separate";
  }
  t.finish();
}

// [guard]: the bounds at which a run stops at once (sim/run_guard.hpp).
void read_guard(TableReader t, Scene& scene) {
  if (t.has("max_overlap")) scene.guard.max_overlap = t.positive("max_overlap", "a fraction of the smaller radius");
  scene.guard.max_speed = t.optional_positive("max_speed", "m/s");
  if (t.has("check_every")) {
    const std::int64_t every = t.integer("check_every", "a positive number of steps");
    if (every < 1) t.fail("check_every", "a positive number of steps");
    scene.guard.check_every = std::uint64_t(every);
  }
  t.finish();
}

// [contact] rolling_model and rolling_damping: the same rolling law for both pairings.
void read_rolling_model(TableReader& contact, Scene& scene) {
  bool epsd = false, torsion = false;
  if (contact.has("rolling_model")) {
    const std::string expected =
        "\"constant\" (the torque mu_r F_cn against the spin, the paper's), \"epsd\" (Ai et al.'s "
        "elastic-plastic spring-dashpot) or \"epsd_torsion\" (the same, resisting twist too)";
    const std::string model = contact.string("rolling_model", expected);
    if (model != "constant" && model != "epsd" && model != "epsd_torsion") contact.fail("rolling_model", expected);
    epsd = model != "constant";
    torsion = model == "epsd_torsion";
  }
  double damping_ratio = kDefaultRollingDampingRatio;
  if (contact.has("rolling_damping")) {
    const std::string expected = "a damping ratio eta_r in [0, 1], with rolling_model = \"epsd\" or \"epsd_torsion\"";
    if (!epsd) contact.fail("rolling_damping", expected);
    damping_ratio = contact.number("rolling_damping", expected);
    if (!(damping_ratio >= 0.0 && damping_ratio <= 1.0)) contact.fail("rolling_damping", expected);
  }
  for (ContactCoefficients* c : {&scene.particle_particle, &scene.particle_wall}) {
    c->epsd_rolling = epsd;
    c->rolling_torsion = torsion;
    c->rolling_damping_ratio = epsd ? damping_ratio : 0.0;
  }
}

}  // namespace

Scene parse_scene(const std::string& text, const std::string& source_name) {
  const toml::table root_table = parse_toml(text, source_name);
  Scene scene;
  scene.source_path = source_name;
  scene.source_text = text;
  TableReader root(root_table, TableReader::kTopLevel, scene.source_path);

  read_run(required_table(root, "run"), scene);
  read_material(required_table(root, "material"), scene);
  {
    TableReader contact = required_table(root, "contact");
    scene.particle_particle = read_contact(required_table(contact, "particle_particle"));
    scene.particle_wall = read_contact(required_table(contact, "particle_wall"));
    if (contact.has("tangential_model")) {
      const std::string expected = "\"mindlin\" (Mindlin-Deresiewicz) or \"linear\" (a linear spring of the same initial stiffness)";
      const std::string model = contact.string("tangential_model", expected);
      if (model != "mindlin" && model != "linear") contact.fail("tangential_model", expected);
      scene.particle_particle.linear_tangential = scene.particle_wall.linear_tangential = model == "linear";
    }
    read_rolling_model(contact, scene);
    contact.finish();
  }
  {
    TableReader gravity = required_table(root, "gravity");
    scene.gravity = gravity.vector("acceleration", "m/s^2");
    gravity.finish();
  }
  const bool has_container = root.has("container");
  if (root.has("particles")) read_particles(required_table(root, "particles"), scene, has_container);
  if (has_container) read_container(required_table(root, "container"), scene);
  if (const toml::array* walls = root.array_of_tables("walls")) {
    for (std::size_t k = 0; k < walls->size(); ++k) {
      read_wall(TableReader(*walls->get(k)->as_table(), "walls." + std::to_string(k), scene.source_path),
                k, scene);
    }
  }
  if (root.has("insertion")) {
    if (scene.insertion) root.fail("insertion", "no [insertion] with a poured_cone container (the container pours)");
    read_insertion(required_table(root, "insertion"), scene);
  }
  if (root.has("stop")) {
    if (scene.drum) {
      root.fail("stop", "no [stop] with a rotating_drum container: the drum keeps its material moving, "
                        "so a run at rest would be one that never turned (end it with [run] end_time)");
    }
    read_stop(required_table(root, "stop"), scene);
  }
  // A container may need the check later still (the lifted cylinder's fill rests before the lift).
  scene.rest_check_from = std::max(scene.rest_check_from, scene.rest_check_not_before);
  if (root.has("sink")) {
    TableReader sink = required_table(root, "sink");
    scene.sink_below_height = sink.number("below_height", "a height in m");
    sink.finish();
  }
  if (scene.insertion && scene.sink_below_height) {
    const double lowest = scene.insertion->spec.region.lower_corner().z();
    if (lowest < *scene.sink_below_height) {
      std::ostringstream e;
      e << scene.source_path << ": [insertion] region reaches z = " << lowest << " m, below the sink at "
        << *scene.sink_below_height << " m, which would take its spheres away as they appear: expected a region above it";
      throw SceneError(e.str());
    }
  }
  if (scene.insertion && scene.insertion->last_event_time() > scene.end_time) {
    scene.warnings.push_back(scene.source_path + ": the [insertion] stream's last sphere is due after [run] end_time (" +
                             std::to_string(scene.insertion->last_event_time()) + " s > " +
                             std::to_string(scene.end_time) + " s): the run ends before it has poured everything");
  }
  read_output(required_table(root, "output"), scene);
  if (root.has("start")) read_start(required_table(root, "start"), scene);
  if (root.has("guard")) read_guard(required_table(root, "guard"), scene);
  root.finish();

  if (scene.particles.empty() && (!scene.fill || scene.fill->count == 0) && !scene.particles_from && !scene.insertion) {
    root.fail("", "no particles: give [particles] count (random fill), [[particles.list]] entries or an [insertion]");
  }
  // Imported spheres are not known yet: their reader sets the skin again once they are.
  scene.neighbor_skin = scene.neighbor_skin_diameters * scene.largest_diameter();
  check_scene_limits(scene);
  return scene;
}

Scene load_scene(const std::filesystem::path& path) {
  // An ifstream opens a directory and reads nothing, which would be reported as "missing table [run]".
  std::error_code error;
  if (std::filesystem::is_directory(path, error)) {
    throw SceneError(path.string() + ": is a directory; expected a scene file (TOML, see docs/SCENE.md)");
  }
  std::ifstream in(path);
  if (!in) throw SceneError(path.string() + ": cannot open the scene file");
  std::stringstream buffer;
  buffer << in.rdbuf();
  return parse_scene(buffer.str(), path.string());
}

}  // namespace sandpile
