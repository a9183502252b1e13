#include "analysis/formats/contact_dump_reader.hpp"

#include <charconv>
#include <cmath>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>
#include <limits>
#include <unordered_map>

#include "analysis/formats/line_source.hpp"

namespace sandpile {
namespace {

const std::set<std::string> kKnownColumns{"id1", "id2", "wall", "x1", "y1", "z1", "x2", "y2", "z2",
                                          "fx", "fy", "fz", "fnx", "fny", "fnz", "ftx", "fty", "ftz",
                                          "cpx", "cpy", "cpz", "delta", "skip"};

std::vector<std::string> words_of(const std::string& line) {
  std::istringstream s(line);
  std::vector<std::string> out;
  for (std::string w; s >> w;) out.push_back(w);
  return out;
}

}  // namespace

std::vector<std::string> liggghts_contact_columns(const std::vector<std::string>& keywords, bool walls) {
  // The compute writes its values in this fixed order whatever order the keywords were given in.
  const std::vector<std::pair<std::string, std::vector<std::string>>> layout{
      {"pos", {"x1", "y1", "z1", "x2", "y2", "z2"}},
      {"vel", {"skip", "skip", "skip", "skip", "skip", "skip"}},
      {"id", walls ? std::vector<std::string>{"wall", "skip", "id1"} : std::vector<std::string>{"id1", "id2", "skip"}},
      {"force", {"fx", "fy", "fz"}},
      {"force_normal", {"fnx", "fny", "fnz"}},
      {"force_tangential", {"ftx", "fty", "ftz"}},
      {"torque", {"skip", "skip", "skip"}},
      {"history", {}},
      {"contactArea", {"skip"}},
      {"contactPoint", {"cpx", "cpy", "cpz"}},
      {"delta", {"delta"}},
      {"heatFlux", {"skip"}},
      {"ms_id", {"skip", "skip"}}};
  std::map<std::string, std::size_t> history;
  std::set<std::string> asked;
  for (const std::string& k : keywords) {
    if (k.rfind("history=", 0) == 0) {
      const std::string n = k.substr(8);
      std::size_t count = 0;
      const auto [end, error] = std::from_chars(n.data(), n.data() + n.size(), count);
      if (n.empty() || error != std::errc() || end != n.data() + n.size() || count > 1000) {
        throw std::invalid_argument("pair/gran/local keyword \"" + k + "\": expected history=N with N a count of columns");
      }
      history["history"] = count;
      asked.insert("history");
      continue;
    }
    bool known = false;
    for (const auto& [name, columns] : layout) known = known || name == k;
    if (!known) throw std::invalid_argument("unknown pair/gran/local keyword \"" + k + "\"");
    asked.insert(k);
  }
  std::vector<std::string> out;
  for (const auto& [name, columns] : layout) {
    if (!asked.count(name)) continue;
    if (name == "history") out.insert(out.end(), history["history"], "skip");
    else out.insert(out.end(), columns.begin(), columns.end());
  }
  return out;
}

std::vector<ContactFrame> read_contact_dump(const std::filesystem::path& path,
                                            const std::vector<std::string>& columns, bool walls) {
  std::map<std::string, std::size_t> at;
  for (std::size_t k = 0; k < columns.size(); ++k) {
    if (!kKnownColumns.count(columns[k])) {
      throw std::invalid_argument("contact column \"" + columns[k] + "\" is not one of id1 id2 wall x1..z2 fx..ftz cpx..cpz delta skip");
    }
    if (columns[k] != "skip") at[columns[k]] = k;
  }
  if (!at.count("id1") || (!walls && !at.count("id2")) || (walls && !at.count("wall"))) {
    throw std::invalid_argument(walls ? "wall contact columns need wall and id1" : "contact columns need id1 and id2");
  }
  const bool split = at.count("fnx") && at.count("ftx");
  if (!split && !at.count("fx") && !at.count("fnx")) {
    throw std::invalid_argument("contact columns need a force: fx fy fz, or fnx.. (and ftx..)");
  }
  // The columns are checked before the file is opened: a wrong flag is reported as such.
  LineSource in(path, "contact dump");  // plain or .gz
  std::size_t number = 0;
  auto fail = [&](const std::string& problem) -> void {
    throw std::runtime_error(path.string() + ":" + std::to_string(number) + ": " + problem);
  };
  std::string line;
  auto next = [&](const std::string& what) {
    if (!in.next(line)) {
      ++number;
      fail("the file ends where " + what + " was expected (truncated frame?)");
    }
    ++number;
  };
  // One integer alone on its line (a timestep, a count); std::stoll would take "12abc" or throw "stoll".
  auto integer_line = [&](const std::string& what) {
    const auto w = words_of(line);
    long long v = 0;
    const auto [end, error] = w.size() == 1 ? std::from_chars(w[0].data(), w[0].data() + w[0].size(), v)
                                            : std::from_chars_result{nullptr, std::errc::invalid_argument};
    if (error != std::errc() || end != w[0].data() + w[0].size() || v < 0) {
      fail(what + ": expected a non-negative integer, got \"" + line + "\"");
    }
    return v;
  };
  std::vector<ContactFrame> frames;
  while (in.next(line)) {
    ++number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (words_of(line).empty()) continue;
    if (line.rfind("ITEM: TIMESTEP", 0) != 0) fail("expected \"ITEM: TIMESTEP\", got \"" + line + "\"");
    ContactFrame frame;
    frame.file = path.string();
    next("the timestep");
    frame.step = integer_line("timestep");
    next("ITEM: NUMBER OF ENTRIES");
    if (line.rfind("ITEM: NUMBER OF ENTRIES", 0) != 0) fail("expected \"ITEM: NUMBER OF ENTRIES\", got \"" + line + "\"");
    next("the number of entries");
    const long long count = integer_line("number of entries");
    next("ITEM: BOX BOUNDS");
    if (line.rfind("ITEM: BOX BOUNDS", 0) != 0) fail("expected \"ITEM: BOX BOUNDS\", got \"" + line + "\"");
    for (int k = 0; k < 3; ++k) next("a box bounds line");
    next("ITEM: ENTRIES");
    if (line.rfind("ITEM: ENTRIES", 0) != 0) fail("expected \"ITEM: ENTRIES ...\", got \"" + line + "\"");
    const std::size_t header_columns = words_of(line).size() - 2;  // "ITEM:" "ENTRIES" are always there
    if (header_columns != columns.size()) {
      fail("the header has " + std::to_string(header_columns) + " columns but " + std::to_string(columns.size()) +
           " column meanings were given");
    }
    for (long long e = 0; e < count; ++e) {
      next("entry " + std::to_string(e + 1) + " of " + std::to_string(count));
      if (line.rfind("ITEM:", 0) == 0) {
        fail("NUMBER OF ENTRIES says " + std::to_string(count) + " but only " + std::to_string(e) + " entry lines follow");
      }
      const auto w = words_of(line);
      if (w.size() != columns.size()) fail("expected " + std::to_string(columns.size()) + " columns, got " + std::to_string(w.size()));
      auto value = [&](const std::string& name) {
        double v = 0.0;
        const std::string& word = w[at.at(name)];
        const auto [end, error] = std::from_chars(word.data(), word.data() + word.size(), v);
        if (error != std::errc() || end != word.data() + word.size()) fail("column " + name + ": \"" + word + "\" is not a number");
        if (!std::isfinite(v)) fail("column " + name + ": \"" + word + "\" is not a finite number");
        return v;
      };
      // Ids are written as floats by dump local ("17" or "17.0"); anything else is not an id.
      auto id = [&](const std::string& name) {
        const double v = value(name);
        if (v != std::floor(v) || std::abs(v) > 9.0e15) fail("column " + name + ": \"" + w[at.at(name)] + "\" is not an integer id");
        return std::int64_t(v);
      };
      auto vector = [&](const char* x, const char* y, const char* z) { return Vec3(value(x), value(y), value(z)); };
      FrameContact c;
      c.with_wall = walls;
      c.a = id("id1");
      c.b = walls ? id("wall") : id("id2");
      if (!walls && c.a == c.b) fail("the contact joins atom " + std::to_string(c.a) + " to itself");
      if (split) {
        c.normal_force = vector("fnx", "fny", "fnz");
        c.tangential_force = vector("ftx", "fty", "ftz");
      } else if (at.count("fx")) {
        c.normal_force = vector("fx", "fy", "fz");  // total for now: split by attach_contacts
        c.tangential_force = Vec3::Constant(std::numeric_limits<double>::quiet_NaN());
      } else {
        c.normal_force = vector("fnx", "fny", "fnz");
      }
      if (at.count("cpx")) c.point = vector("cpx", "cpy", "cpz");
      else if (walls && at.count("x2")) c.point = vector("x2", "y2", "z2");
      if (at.count("delta")) c.overlap = value("delta");
      frame.contacts.push_back(c);
      frame.lines.push_back(number);
    }
    frames.push_back(std::move(frame));
  }
  return frames;
}

void attach_contacts(Frame& frame, const ContactFrame& contacts) {
  std::unordered_map<std::int64_t, std::size_t> row;
  for (std::size_t i = 0; i < frame.size(); ++i) row.emplace(frame.id[i], i);
  for (std::size_t k = 0; k < contacts.contacts.size(); ++k) {
    FrameContact c = contacts.contacts[k];
    // A contact whose sphere is not in the frame would be dropped by every analysis: say so instead.
    for (const std::int64_t body : c.with_wall ? std::vector<std::int64_t>{c.a} : std::vector<std::int64_t>{c.a, c.b}) {
      if (row.count(body)) continue;
      const std::string where = contacts.file.empty() ? std::string("contact dump")
                                : contacts.file + (k < contacts.lines.size() ? ":" + std::to_string(contacts.lines[k]) : "");
      throw std::runtime_error(where + ": the contact names atom " + std::to_string(body) +
                               ", which is not in the particle frame of timestep " + std::to_string(contacts.step) +
                               (frame.source.empty() ? "" : " (" + frame.source + ")"));
    }
    if (c.tangential_force.hasNaN()) {  // only the total force was dumped
      const auto a = row.find(c.a);
      Vec3 n = Vec3::Zero();
      if (a != row.end()) {
        if (!c.with_wall) {
          const auto b = row.find(c.b);
          if (b != row.end()) n = (frame.position[b->second] - frame.position[a->second]).normalized();
        } else {
          n = (c.point - frame.position[a->second]).normalized();
        }
      }
      const Vec3 total = c.normal_force;
      c.normal_force = total.dot(n) * n;
      c.tangential_force = total - c.normal_force;
    }
    frame.contacts.push_back(c);
  }
}

}  // namespace sandpile
