#include "cli/sweep/sweep_file.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <toml++/toml.h>

#include "sim/scene/scene_error.hpp"
#include "sim/scene/random_fill.hpp"
#include "sim/scene/scene_parser.hpp"
#include "sim/scene/toml_table_reader.hpp"

namespace sandpile {
namespace {

std::string read_text(const std::filesystem::path& path, const std::string& what) {
  std::ifstream in(path);
  if (!in) throw SceneError(path.string() + ": cannot open the " + what);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// True when the base scene itself gives the key this value (a number, or a word such as a model
// name). A key the scene leaves at its default is not at the base: the default is not written.
bool at_base_value(const toml::table& scene, const SceneOverride& o) {
  const toml::node_view<const toml::node> n = scene.at_path(o.key);
  if (!n) return false;
  if (n.is_string()) return *n.value<std::string>() == o.value;
  const std::optional<double> at_base = n.value<double>();
  char* end = nullptr;
  const double value = std::strtod(o.value.c_str(), &end);
  return end != o.value.c_str() && at_base && std::abs(*at_base - value) <= 1e-12 * std::max(1.0, std::abs(value));
}

SweepVariable read_variable(TableReader t, bool quick) {
  SweepVariable v;
  v.key = t.string("key", "a scene key, e.g. \"contact.particle_particle.rolling_friction\"");
  v.name = t.has("name") ? t.string("name", "a column name") : v.key;
  if (t.is_array_of_strings("values")) {
    const std::string expected = "a non-empty array of numbers, or of words (a model name)";
    v.words = t.strings("values", expected);
    const std::vector<std::string> quick_words = t.strings("quick_values", "a non-empty array of words");
    if (quick && !quick_words.empty()) v.words = quick_words;
    for (std::size_t k = 0; k < v.words.size(); ++k) v.values.push_back(double(k));
    if (t.has("follow")) t.fail("follow", "nothing: a variable of words has no followers");
    t.finish();
    return v;
  }
  v.values = t.numbers("values", "a non-empty array of numbers");
  if (v.values.empty()) t.fail("values", "missing: a non-empty array of numbers");
  const std::vector<double> quick_values = t.numbers("quick_values", "a non-empty array of numbers");
  if (quick && !quick_values.empty()) v.values = quick_values;
  if (const toml::array* follow = t.array_of_tables("follow")) {
    for (std::size_t k = 0; k < follow->size(); ++k) {
      TableReader f(*follow->get(k)->as_table(), t.name() + ".follow." + std::to_string(k), t.file());
      SweepFollower follower;
      follower.key = f.string("key", "a scene key");
      follower.factor = f.number("factor", "a number: the follower is factor x the variable");
      if (f.has("quick_factor")) {
        const double q = f.number("quick_factor", "a number, the factor of the --quick profile");
        if (quick) follower.factor = q;
      }
      f.finish();
      v.followers.push_back(follower);
    }
  }
  t.finish();
  return v;
}

}  // namespace

std::string override_value(double v) {
  // 12 significant digits: 1.5 x 0.4 is the 0.6 the file means, not 0.6000000000000001.
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.12g", v);
  v = std::strtod(buffer, nullptr);
  if (std::abs(v) < 1e15 && v == std::round(v)) return std::to_string((long long)std::llround(v));
  const auto r = std::to_chars(buffer, buffer + sizeof buffer, v);
  return std::string(buffer, r.ptr);
}

std::string SweepVariable::text(double value) const {
  return words.empty() ? override_value(value) : words.at(std::size_t(value));
}

std::string SweepPoint::signature() const {
  std::string s;
  for (const SceneOverride& o : overrides) s += (s.empty() ? "" : " ") + o.key + "=" + o.value;
  return s;
}

Sweep load_sweep(const std::filesystem::path& file, bool quick) {
  Sweep sweep;
  sweep.file = file;
  sweep.quick = quick;
  const std::string text = read_text(file, "sweep file");
  const toml::table root_table = parse_toml(text, file.string());
  TableReader root(root_table, TableReader::kTopLevel, file.string());
  sweep.name = root.has("name") ? root.string("name", "a string") : file.stem().string();
  sweep.description = root.has("description") ? root.string("description", "a string") : "";
  sweep.scene = file.parent_path() / root.string("scene", "the base scene file, relative to the sweep file");
  auto seed_count = [&](TableReader& t, const std::string& key, int fallback, int at_least) {
    if (!t.has(key)) return fallback;
    const std::int64_t n = t.integer(key, "an integer >= " + std::to_string(at_least));
    if (n < at_least || n > 1000) t.fail(key, "an integer from " + std::to_string(at_least) + " to 1000");
    return int(n);
  };
  // A study point needs a spread: at least 3 seeds, 5 at the base condition (the --quick
  // profile, which checks the pipeline rather than the physics, may use fewer).
  sweep.seeds = seed_count(root, "seeds", 3, 3);
  sweep.base_seeds = seed_count(root, "base_seeds", 5, 5);
  if (const toml::table* set = root.subtable("set")) {
    for (const auto& [k, v] : *set) {
      std::ostringstream value;
      if (v.is_number()) value << override_value(*v.value<double>());
      else v.visit([&](auto&& x) { value << x; });
      sweep.fixed.push_back({std::string(k.str()), value.str()});
    }
  }
  if (const toml::array* vary = root.array_of_tables("vary")) {
    if (vary->size() > 2) root.fail("vary", "one [[vary]] table or two (their product)");
    for (std::size_t k = 0; k < vary->size(); ++k) {
      sweep.variables.push_back(read_variable(
          TableReader(*vary->get(k)->as_table(), "vary." + std::to_string(k), file.string()), quick));
    }
  }
  if (const toml::table* q = root.subtable("quick")) {
    TableReader quick_table(*q, "quick", file.string());
    if (quick_table.has("scene")) {
      const std::string scene = quick_table.string("scene", "a scene file, relative to the sweep file");
      if (quick) sweep.scene = file.parent_path() / scene;
    }
    const int seeds = seed_count(quick_table, "seeds", 1, 1);
    const int base_seeds = seed_count(quick_table, "base_seeds", seeds, 1);
    if (quick) sweep.seeds = seeds, sweep.base_seeds = base_seeds;
    quick_table.finish();
  } else if (quick) {
    throw SceneError(file.string() + ": no [quick] table, so there is no --quick profile of this sweep");
  }
  root.finish();

  const toml::table scene = parse_toml(read_text(sweep.scene, "base scene of " + file.string()), sweep.scene.string());
  // The product of the variables (the first one outermost), then the seeds.
  std::vector<std::vector<double>> combinations{{}};
  for (const SweepVariable& v : sweep.variables) {
    std::vector<std::vector<double>> next;
    for (const auto& c : combinations) {
      for (double x : v.values) {
        next.push_back(c);
        next.back().push_back(x);
      }
    }
    combinations = next;
  }
  for (const auto& values : combinations) {
    SweepPoint point;
    point.values = values;
    point.base = true;
    std::vector<SceneOverride> varied;
    for (std::size_t k = 0; k < values.size(); ++k) {
      const SweepVariable& v = sweep.variables[k];
      varied.push_back({v.key, v.text(values[k])});
      for (const SweepFollower& f : v.followers) varied.push_back({f.key, override_value(f.factor * values[k])});
    }
    // Base: every key the sweep sets (fixed or varied) at the base scene's own value.
    std::vector<SceneOverride> all = sweep.fixed;
    all.insert(all.end(), varied.begin(), varied.end());
    for (const SceneOverride& o : all) point.base = point.base && at_base_value(scene, o);
    const int seeds = point.base ? sweep.base_seeds : sweep.seeds;
    for (int s = 1; s <= seeds; ++s) {
      SweepPoint p = point;
      p.index = sweep.points.size();
      p.seed = std::uint64_t(s);
      p.overrides = sweep.fixed;
      p.overrides.insert(p.overrides.end(), varied.begin(), varied.end());
      p.overrides.push_back({"run.seed", std::to_string(s)});
      sweep.points.push_back(p);
    }
  }
  return sweep;
}

void validate_sweep(const Sweep& sweep) {
  for (const SweepPoint& p : sweep.points) {
    try {
      const Scene s = load_scene_with_overrides(sweep.scene, p.overrides);
      if (!s.fill || (!s.heap_region && !s.heap_base && !s.drum)) {
        throw SceneError(sweep.scene.string() + ": a sweep needs a random fill in a container whose angle it can "
                         "measure (the discharge box, the lifted cylinder or the rotating drum)");
      }
      // The fill too (milliseconds): a count the container cannot hold is refused now, not mid-sweep.
      initial_particles(s);
    } catch (const SceneError& e) {
      throw SceneError(sweep.file.string() + ": point " + std::to_string(p.index) + " (" + p.signature() +
                       "): " + e.what());
    }
  }
}

}  // namespace sandpile
