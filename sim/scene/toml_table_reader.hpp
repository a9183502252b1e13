#pragma once
// Reading one TOML table of a scene file with the checks every key needs: types, ranges, unknown
// keys, and errors worded "file:line: [table] key: expected ..., got ...". Included by the readers
// of TOML files (scenes, --set overrides, sweep files), the only files that see toml++.
#include <cmath>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <vector>
#include <toml++/toml.h>

#include "sim/scene/scene_error.hpp"
#include "sim/scene/toml_ascii_guard.hpp"
#include "sim/physics/vector.hpp"

namespace sandpile {

// Parses TOML text; a syntax error becomes a SceneError worded "NAME:LINE: not valid TOML: ...".
inline toml::table parse_toml(const std::string& text, const std::string& source_name) {
  if (const auto bad = unreadable_non_ascii(text)) {
    throw SceneError(source_name + ":" + std::to_string(bad->line) + ": not valid TOML: a non-ASCII character " +
                     bad->where);
  }
  try {
    return toml::parse(text, source_name);
  } catch (const toml::parse_error& e) {
    std::ostringstream s;
    s << source_name << ":" << e.source().begin.line << ": not valid TOML: " << e.description();
    throw SceneError(s.str());
  }
}

// One TOML table being read: remembers which keys were used so unknown ones are reported,
// and words every error as "file:line: [table] key: expected ..., got ...".
class TableReader {
 public:
  // The name of a file's root table, as errors print it ("[top level] seeds: ...").
  static constexpr const char* kTopLevel = "top level";

  TableReader(const toml::table& table, std::string name, std::string file)
      : table_(table), name_(std::move(name)), file_(std::move(file)) {}

  [[noreturn]] void fail(const std::string& key, const std::string& expected,
                         const toml::node* node = nullptr) const {
    std::ostringstream s;
    const toml::node* at = node ? node : (key.empty() ? nullptr : table_.get(key));
    s << file_;
    if (at && at->source().begin.line > 0) s << ":" << at->source().begin.line;
    else if (table_.source().begin.line > 0) s << ":" << table_.source().begin.line;
    s << ": [" << name_ << "]" << (key.empty() ? "" : " " + key) << ": " << expected;
    if (at) s << ", got " << describe(*at);
    throw SceneError(s.str());
  }

  bool has(const std::string& key) const { return table_.contains(key); }
  bool is_string(const std::string& key) const {
    const toml::node* n = table_.get(key);
    return n && n->is_string();
  }

  double number(const std::string& key, const std::string& expected = "a number") {
    const toml::node* n = take(key, expected);
    if (auto v = as_double(*n)) {
      if (!std::isfinite(*v)) fail(key, expected + " (finite)");
      return *v;
    }
    fail(key, expected);
  }
  double positive(const std::string& key, const std::string& unit) {
    const double v = number(key, "a positive number (" + unit + ")");
    if (!(v > 0.0)) fail(key, "a positive number (" + unit + ")");
    return v;
  }
  double non_negative(const std::string& key, const std::string& unit) {
    const double v = number(key, "a number >= 0 (" + unit + ")");
    if (v < 0.0) fail(key, "a number >= 0 (" + unit + ")");
    return v;
  }
  std::optional<double> optional_positive(const std::string& key, const std::string& unit) {
    if (!has(key)) return std::nullopt;
    return positive(key, unit);
  }
  std::int64_t integer(const std::string& key, const std::string& expected) {
    const toml::node* n = take(key, expected);
    if (!n->is_integer()) fail(key, expected);
    return *n->value<std::int64_t>();
  }
  bool boolean(const std::string& key, bool fallback) {
    if (!has(key)) return fallback;
    const toml::node* n = take(key, "true or false");
    if (!n->is_boolean()) fail(key, "true or false");
    return *n->value<bool>();
  }
  std::string string(const std::string& key, const std::string& expected) {
    const toml::node* n = take(key, expected);
    if (!n->is_string()) fail(key, expected);
    return *n->value<std::string>();
  }
  Vec3 vector(const std::string& key, const std::string& unit) {
    const std::string expected = "an array of three numbers (" + unit + ")";
    const toml::node* n = take(key, expected);
    const toml::array* a = n->as_array();
    if (!a || a->size() != 3) fail(key, expected);
    Vec3 v;
    for (int k = 0; k < 3; ++k) {
      const toml::node& e = *a->get(k);
      const auto x = as_double(e);
      // Name the element: "got an array of 3" would hide which of the three is wrong.
      const std::string element = "element " + std::to_string(k + 1) + " of 3";
      if (!x) {
        fail(key, expected + "; " + element + " is not a number", &e);
      }
      if (!std::isfinite(*x)) fail(key, expected + "; " + element + " is not finite", &e);
      v[k] = *x;
    }
    return v;
  }
  Vec3 vector_or(const std::string& key, const std::string& unit, const Vec3& fallback) {
    return has(key) ? vector(key, unit) : fallback;
  }
  Vec3 unit_vector(const std::string& key) {
    const Vec3 v = vector(key, "a direction");
    if (v.norm() < 1e-300) fail(key, "a non-zero direction");
    return v.normalized();
  }
  const toml::table* subtable(const std::string& key) {
    const toml::node* n = table_.get(key);
    if (!n) return nullptr;
    used_.insert(key);
    if (!n->is_table()) fail(key, "a table");
    return n->as_table();
  }
  const toml::array* array_of_tables(const std::string& key) {
    const toml::node* n = table_.get(key);
    if (!n) return nullptr;
    used_.insert(key);
    // The file's own top level has no table name to prefix: [[vary]], not [[top level.vary]].
    const std::string header = name_ == kTopLevel ? key : name_ + "." + key;
    if (!n->is_array_of_tables()) fail(key, "an array of tables ([[" + header + "]])");
    return n->as_array();
  }
  // A required array, for a caller that checks its elements (and names them with fail's node).
  const toml::array& array(const std::string& key, const std::string& expected) {
    const toml::array* a = take(key, expected)->as_array();
    if (!a) fail(key, expected);
    return *a;
  }
  // An array of numbers (sweep values); empty when the key is absent.
  std::vector<double> numbers(const std::string& key, const std::string& expected) {
    if (!has(key)) return {};
    const toml::array* a = take(key, expected)->as_array();
    if (!a || a->empty()) fail(key, expected);
    std::vector<double> out;
    for (const toml::node& e : *a) {
      auto x = e.value<double>();
      if (!x || !(e.is_floating_point() || e.is_integer()) || !std::isfinite(*x)) fail(key, expected, &e);
      out.push_back(*x);
    }
    return out;
  }
  // An array of strings; empty when the key is absent.
  std::vector<std::string> strings(const std::string& key, const std::string& expected) {
    if (!has(key)) return {};
    const toml::array* a = take(key, expected)->as_array();
    if (!a || a->empty()) fail(key, expected);
    std::vector<std::string> out;
    for (const toml::node& e : *a) {
      if (!e.is_string()) fail(key, expected, &e);
      out.push_back(*e.value<std::string>());
    }
    return out;
  }
  // True when the key holds an array whose first element is a string.
  bool is_array_of_strings(const std::string& key) const {
    const toml::node* n = table_.get(key);
    return n && n->is_array() && !n->as_array()->empty() && n->as_array()->front().is_string();
  }
  // Call when every key has been read: any left over is unknown.
  void finish() const {
    for (const auto& [k, v] : table_) {
      if (!used_.count(std::string(k.str()))) {
        fail(std::string(k.str()), "unknown key (see docs/SCENE.md for the keys of this table)", &v);
      }
    }
  }
  const std::string& name() const { return name_; }
  const std::string& file() const { return file_; }

 private:
  const toml::node* take(const std::string& key, const std::string& expected) {
    const toml::node* n = table_.get(key);
    if (!n) fail(key, "missing: " + expected);
    used_.insert(key);
    return n;
  }
  // toml++'s value<double>() is empty for an integer beyond 2^53, so integers are read as such.
  static std::optional<double> as_double(const toml::node& n) {
    if (n.is_integer()) return double(n.as_integer()->get());
    if (n.is_floating_point()) return n.as_floating_point()->get();
    return std::nullopt;
  }
  static std::string describe(const toml::node& n) {
    std::ostringstream s;
    if (n.is_table()) s << "a table";
    else if (n.is_array()) s << "an array of " << n.as_array()->size();
    else if (n.is_string()) s << "\"" << *n.value<std::string>() << "\"";
    else if (n.is_integer()) s << n.as_integer()->get();
    else if (n.is_floating_point()) s << n.as_floating_point()->get();
    else n.visit([&](auto&& v) { s << v; });
    return s.str();
  }

  const toml::table& table_;
  std::string name_;
  // Held by value: callers pass temporaries such as path.string(), which a reference would outlive.
  std::string file_;
  std::set<std::string> used_;
};

}  // namespace sandpile
