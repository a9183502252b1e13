#include "sim/scene/scene_overrides.hpp"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <sstream>
#include <toml++/toml.h>

#include "sim/scene/scene_error.hpp"
#include "sim/scene/scene_parser.hpp"
#include "sim/scene/toml_table_reader.hpp"

namespace sandpile {
namespace {

std::vector<std::string> split_path(const std::string& key) {
  std::vector<std::string> parts;
  std::string part;
  std::istringstream in(key);
  while (std::getline(in, part, '.')) parts.push_back(part);
  if (!key.empty() && key.back() == '.') parts.push_back("");
  return parts;
}

bool is_index(const std::string& s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](unsigned char c) { return std::isdigit(c); });
}

// The key with array indices written as '*', the form known_scene_keys() lists.
std::string pattern_of(const std::vector<std::string>& parts) {
  std::string out;
  for (const std::string& p : parts) out += (out.empty() ? "" : ".") + (is_index(p) ? std::string("*") : p);
  return out;
}

std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

// The known keys closest to a mistyped one: small edit distance over the whole path, or the
// same last name in another table (a table left out or misplaced).
std::string did_you_mean(const std::string& pattern) {
  const std::vector<std::string> parts = split_path(pattern);
  std::vector<std::pair<std::size_t, std::string>> scored;
  for (const std::string& known : known_scene_keys()) {
    std::size_t score = edit_distance(pattern, known);
    const std::vector<std::string> known_parts = split_path(known);
    if (!parts.empty() && known_parts.back() == parts.back()) score = std::min<std::size_t>(score, 1);
    if (score <= std::max<std::size_t>(3, pattern.size() / 4)) scored.emplace_back(score, known);
  }
  std::sort(scored.begin(), scored.end());
  if (scored.empty()) return "";
  std::string out = "; did you mean ";
  for (std::size_t k = 0; k < std::min<std::size_t>(3, scored.size()); ++k) {
    out += (k ? " or " : "") + scored[k].second;
  }
  return out + "?";
}

// The value text to write: the user's text when it is a TOML value, a quoted string for a bare
// word (so --set run.time_step=auto works), an error otherwise.
std::string value_text(const SceneOverride& o) {
  try {
    (void)parse_toml("v = " + o.value, "--set");  // guarded like every TOML text we read
    return o.value;
  } catch (const SceneError&) {
  }
  const bool bare_word = !o.value.empty() && std::all_of(o.value.begin(), o.value.end(), [](unsigned char c) {
    return std::isalnum(c) || c == '_' || c == '-' || c == '.';
  });
  if (!bare_word) throw SceneError("--set " + o.key + "=" + o.value + ": the value is not a TOML value (a number, "
                                   "true/false, \"text\" or [an, array])");
  return "\"" + o.value + "\"";
}

// Offset in `text` of a toml++ source position (1-based line and column).
std::size_t offset_of(const std::string& text, const toml::source_position& at) {
  std::size_t offset = 0;
  for (toml::source_index line = 1; line < at.line; ++line) {
    offset = text.find('\n', offset);
    if (offset == std::string::npos) return text.size();
    ++offset;
  }
  return std::min(text.size(), offset + at.column - 1);
}

std::size_t start_of_next_line(const std::string& text, toml::source_index line) {
  return offset_of(text, toml::source_position{line + 1, 1});
}

// The file with "[table]\nkey = value" added at its end.
std::string with_table_appended(std::string text, const std::string& table, const std::string& key,
                                const std::string& value) {
  if (!text.empty() && text.back() != '\n') text += "\n";
  return text + "\n[" + table + "]\n" + key + " = " + value + "\n";
}

// The file with "key = value" added as the last entry of an inline table ({ a = 1 } becomes
// { a = 1, key = value }): toml++ places the table's end just past its closing brace.
std::string with_key_in_inline_table(const std::string& text, const toml::table& table, const std::string& key,
                                     const std::string& value) {
  const std::size_t end = offset_of(text, table.source().end);
  const std::size_t brace = text.rfind('}', end == 0 ? 0 : end - 1);
  const std::size_t begin = offset_of(text, table.source().begin);
  if (brace == std::string::npos || brace < begin) {
    throw SceneError("--set: cannot find the closing brace of the inline table to add " + key + " to; add it by hand");
  }
  const std::string entry = (table.empty() ? " " : ", ") + key + " = " + value + " ";
  // Before the spaces that precede the brace, so "{ a = 1 }" gets ", key = value " after the 1.
  std::size_t at = brace;
  while (at > begin + 1 && (text[at - 1] == ' ' || text[at - 1] == '\t')) --at;
  return text.substr(0, at) + entry + text.substr(brace);
}

// True when line `line` (1-based) of `text` is the header [table] itself (spaces and a comment allowed).
bool is_header_of(const std::string& text, toml::source_index line, const std::string& table) {
  std::size_t begin = 0;
  for (toml::source_index k = 1; k < line && begin != std::string::npos; ++k) {
    begin = text.find('\n', begin);
    if (begin != std::string::npos) ++begin;
  }
  if (begin == std::string::npos) return false;
  std::string header = text.substr(begin, text.find('\n', begin) - begin);
  header = header.substr(0, header.find('#'));
  header.erase(std::remove_if(header.begin(), header.end(), [](char c) { return c == ' ' || c == '\t' || c == '\r'; }),
               header.end());
  return header == "[" + table + "]";
}

std::string apply_one(const std::string& text, const std::string& source_name, const SceneOverride& o) {
  const std::vector<std::string> parts = split_path(o.key);
  const std::string pattern = pattern_of(parts);
  const auto& known = known_scene_keys();
  if (std::find(known.begin(), known.end(), pattern) == known.end()) {
    throw SceneError("--set " + o.key + ": no scene has this key" + did_you_mean(pattern) +
                     " (the keys are listed in docs/SCENE.md)");
  }
  const std::string value = value_text(o);
  toml::table root = parse_toml(text, source_name);
  toml::node* node = &root;
  std::string walked;
  for (std::size_t k = 0; k + 1 < parts.size(); ++k) {
    const std::string& part = parts[k];
    toml::node* next = nullptr;
    if (toml::array* array = node->as_array()) {
      const std::size_t index = std::stoul(part);
      if (index >= array->size()) {
        throw SceneError("--set " + o.key + ": " + source_name + " has " + std::to_string(array->size()) +
                         " entries in [[" + walked + "]] (indices from 0)");
      }
      next = array->get(index);
    } else if (toml::table* table = node->as_table()) {
      next = table->get(part);
    }
    walked += (walked.empty() ? "" : ".") + part;
    if (!next) {
      if (is_index(parts[k + 1]) || k + 2 != parts.size()) {
        throw SceneError("--set " + o.key + ": " + source_name + " has no [" + walked + "] to set it in");
      }
      // A table the file leaves out (an optional one such as [stop]): added at the end.
      return with_table_appended(text, walked, parts.back(), value);
    }
    node = next;
  }
  toml::table* parent = node->as_table();
  if (!parent) throw SceneError("--set " + o.key + ": [" + walked + "] in " + source_name + " is not a table");
  if (toml::node* existing = parent->get(parts.back())) {
    // Replace the value where it stands: line numbers and comments stay as in the file.
    const std::size_t begin = offset_of(text, existing->source().begin);
    const std::size_t end = offset_of(text, existing->source().end);
    return text.substr(0, begin) + value + text.substr(end);
  }
  if (parent->is_inline()) return with_key_in_inline_table(text, *parent, parts.back(), value);
  const toml::source_index header = parent->source().begin.line;
  if (header == 0) {
    throw SceneError("--set " + o.key + ": " + source_name + " defines [" + walked +
                     "] implicitly; give it a [" + walked + "] header to add keys to");
  }
  if (!is_header_of(text, header, walked)) {
    // [contact] made only by [contact.particle_particle]: toml++ places it at that sub-table's
    // header, so a key added there would land in the sub-table. TOML lets the table be defined
    // after its sub-tables, so it gets its own header at the end.
    return with_table_appended(text, walked, parts.back(), value);
  }
  const std::size_t at = start_of_next_line(text, header);
  std::string line = parts.back() + " = " + value + "\n";
  if (at == text.size() && !text.empty() && text.back() != '\n') line = "\n" + line;
  return text.substr(0, at) + line + text.substr(at);
}

}  // namespace

SceneOverride parse_override(const std::string& assignment) {
  const std::size_t eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0 || eq + 1 == assignment.size()) {
    throw SceneError("--set " + assignment + ": expected table.key=value, e.g. --set contact.particle_wall.rolling_friction=2e-4");
  }
  auto trim = [](std::string s) {
    const auto first = s.find_first_not_of(" \t"), last = s.find_last_not_of(" \t");
    return first == std::string::npos ? std::string() : s.substr(first, last - first + 1);
  };
  return {trim(assignment.substr(0, eq)), trim(assignment.substr(eq + 1))};
}

const std::vector<std::string>& known_scene_keys() {
  // The keys scene_parser.cpp reads (docs/SCENE.md); a key added there is added here.
  static const std::vector<std::string> keys = {
      "run.end_time", "run.time_step", "run.time_step_fraction", "run.seed", "run.neighbor_skin",
      "run.max_impact_speed",
      "material.density", "material.youngs_modulus", "material.poisson_ratio",
      "contact.particle_particle.sliding_friction", "contact.particle_particle.rolling_friction",
      "contact.particle_particle.damping", "contact.particle_particle.restitution",
      "contact.particle_wall.sliding_friction", "contact.particle_wall.rolling_friction",
      "contact.particle_wall.damping", "contact.particle_wall.restitution", "contact.tangential_model",
      "contact.rolling_model", "contact.rolling_damping",
      "gravity.acceleration",
      "particles.count", "particles.diameter", "particles.from", "particles.frame", "particles.region_min", "particles.region_max",
      "particles.list.*.position", "particles.list.*.velocity", "particles.list.*.angular_velocity",
      "particles.list.*.diameter",
      "particles.size_distribution.law", "particles.size_distribution.d50", "particles.size_distribution.sigma",
      "particles.size_distribution.mean", "particles.size_distribution.sd", "particles.size_distribution.min",
      "particles.size_distribution.max", "particles.size_distribution.by", "particles.size_distribution.sieve",
      "container.kind", "container.width", "container.thickness", "container.height",
      "container.plate_width", "container.plate_height", "container.gates_open_at",
      "container.fill_clearance", "container.sink_below", "container.diameter", "container.lift_at",
      "container.lift_speed", "container.lift_height", "container.lift_ramp", "container.base_diameter",
      "container.length", "container.rpm", "container.spin_from", "container.spin_ramp",
      "container.drop_height", "container.outlet_diameter", "container.outlet_speed", "container.pour_rate",
      "container.mass_rate", "container.pour_from",
      "insertion.region.type", "insertion.region.min", "insertion.region.max", "insertion.region.base_centre",
      "insertion.region.radius", "insertion.region.height", "insertion.region.axis", "insertion.velocity",
      "insertion.rate", "insertion.mass_rate", "insertion.count", "insertion.until", "insertion.start",
      "insertion.every",
      "walls.*.type", "walls.*.name", "walls.*.point", "walls.*.normal", "walls.*.corner",
      "walls.*.edge_a", "walls.*.edge_b", "walls.*.remove_at", "walls.*.centre", "walls.*.radius",
      "walls.*.base_centre", "walls.*.axis", "walls.*.length", "walls.*.side", "walls.*.bottom", "walls.*.top",
      "walls.*.velocity", "walls.*.spin", "walls.*.moves_from", "walls.*.ramp", "walls.*.moves_until",
      "stop.at_rest_speed", "stop.at_rest_duration", "stop.check_from",
      "sink.below_height",
      "output.interval", "output.contacts", "output.observables_interval", "output.checkpoint_interval",
      "start.tolerated_overlap", "start.overlaps", "guard.max_overlap", "guard.max_speed", "guard.check_every",
  };
  return keys;
}

std::string apply_overrides(const std::string& text, const std::string& source_name,
                            const std::vector<SceneOverride>& overrides) {
  if (overrides.empty()) return text;
  std::string out = text;
  // One at a time, re-reading the text each time, so a later override sees the earlier ones.
  for (const SceneOverride& o : overrides) out = apply_one(out, source_name, o);
  if (!out.empty() && out.back() != '\n') out += "\n";
  out += "\n# Effective scene: " + source_name + " with";
  for (const SceneOverride& o : overrides) out += " --set " + o.key + "=" + o.value;
  return out + "\n";
}

Scene load_scene_with_overrides(const std::filesystem::path& path, const std::vector<SceneOverride>& overrides) {
  if (overrides.empty()) return load_scene(path);
  std::ifstream in(path);
  if (!in) throw SceneError(path.string() + ": cannot open the scene file");
  std::stringstream buffer;
  buffer << in.rdbuf();
  return parse_scene(apply_overrides(buffer.str(), path.string(), overrides), path.string());
}

}  // namespace sandpile
