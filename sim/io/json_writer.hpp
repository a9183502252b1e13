#pragma once
// A small writer for the flat and nested JSON objects the CLI prints (summaries, analysis
// results). Numbers keep 10 significant digits; non-finite numbers become null, never NaN.
#include <cmath>
#include <iomanip>
#include <sstream>
#include <string>
#include <vector>

namespace sandpile {

class JsonObject {
 public:
  JsonObject& add(const std::string& key, double value) { return raw(key, number(value)); }
  JsonObject& add(const std::string& key, long long value) { return raw(key, std::to_string(value)); }
  JsonObject& add(const std::string& key, unsigned long long value) { return raw(key, std::to_string(value)); }
  JsonObject& add(const std::string& key, int value) { return raw(key, std::to_string(value)); }
  JsonObject& add(const std::string& key, std::size_t value) { return raw(key, std::to_string(value)); }
  JsonObject& add(const std::string& key, bool value) { return raw(key, value ? "true" : "false"); }
  JsonObject& add(const std::string& key, const std::string& value) { return raw(key, quoted(value)); }
  JsonObject& add(const std::string& key, const char* value) { return raw(key, quoted(value)); }
  JsonObject& add(const std::string& key, const JsonObject& value) { return raw(key, value.str()); }
  JsonObject& add(const std::string& key, const std::vector<JsonObject>& values) {
    std::string s = "[";
    for (std::size_t k = 0; k < values.size(); ++k) s += (k ? ", " : "") + values[k].str();
    return raw(key, s + "]");
  }
  JsonObject& add_null(const std::string& key) { return raw(key, "null"); }
  JsonObject& raw(const std::string& key, const std::string& json) {
    members_.emplace_back(key, json);
    return *this;
  }
  // Nested objects were written at indent 0; each of their lines is shifted to this depth.
  std::string str() const {
    std::string s = "{";
    for (std::size_t k = 0; k < members_.size(); ++k) {
      std::string value;
      for (char c : members_[k].second) value += c == '\n' ? std::string("\n  ") : std::string(1, c);
      s += (k ? ",\n  " : "\n  ") + quoted(members_[k].first) + ": " + value;
    }
    return s + "\n}";
  }

  static std::string number(double value) {
    if (!std::isfinite(value)) return "null";
    std::ostringstream s;
    s << std::setprecision(10) << value;
    return s.str();
  }
  static std::string quoted(const std::string& text) {
    std::string out = "\"";
    for (char c : text) {
      switch (c) {
        case '"': out += "\\\""; break;
        case '\\': out += "\\\\"; break;
        case '\n': out += "\\n"; break;
        case '\t': out += "\\t"; break;
        default: out += c;
      }
    }
    return out + "\"";
  }

 private:
  std::vector<std::pair<std::string, std::string>> members_;
};

}  // namespace sandpile
