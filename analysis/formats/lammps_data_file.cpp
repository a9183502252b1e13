#include "analysis/formats/lammps_data_file.hpp"

#include <cctype>
#include <charconv>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <unordered_map>
#include <vector>

#include "analysis/formats/line_source.hpp"

namespace sandpile {
namespace {

std::vector<std::string> words_of(const std::string& line) {
  std::istringstream s(line.substr(0, line.find('#')));  // '#' starts a comment
  std::vector<std::string> out;
  for (std::string w; s >> w;) out.push_back(w);
  return out;
}

class DataReader {
 public:
  explicit DataReader(const std::filesystem::path& path) : path_(path), in_(path, "data file") {}
  bool next(std::string& line) {
    if (!in_.next(line)) return false;
    ++number_;
    return true;
  }
  [[noreturn]] void fail(const std::string& problem) const {
    throw std::runtime_error(path_.string() + ":" + std::to_string(number_) + ": " + problem);
  }
  double number(const std::string& word, const char* what) const {
    double v = 0.0;
    const auto [end, error] = std::from_chars(word.data(), word.data() + word.size(), v);
    if (error != std::errc() || end != word.data() + word.size()) fail(std::string(what) + ": \"" + word + "\" is not a number");
    return v;
  }
  long long integer(const std::string& word, const char* what) const {
    long long v = 0;
    const auto [end, error] = std::from_chars(word.data(), word.data() + word.size(), v);
    if (error != std::errc() || end != word.data() + word.size()) fail(std::string(what) + ": \"" + word + "\" is not an integer");
    return v;
  }

 private:
  std::filesystem::path path_;
  LineSource in_;
  std::size_t number_ = 0;
};

void put(std::ostream& out, const Vec3& v) { out << " " << v.x() << " " << v.y() << " " << v.z(); }

}  // namespace

void write_lammps_data(std::ostream& out, const Frame& frame, double density, const DumpBox& box,
                       const std::string& title, int atom_types) {
  out.precision(std::numeric_limits<double>::max_digits10);
  out << title << "\n\n" << frame.size() << " atoms\n" << atom_types << " atom types\n\n";
  const char* axis[3] = {"x", "y", "z"};
  for (int k = 0; k < 3; ++k) out << box.lo[k] << " " << box.hi[k] << " " << axis[k] << "lo " << axis[k] << "hi\n";
  out << "\nAtoms # sphere\n\n";
  for (std::size_t i = 0; i < frame.size(); ++i) {
    out << frame.id[i] << " 1 " << 2.0 * frame.radius[i] << " " << density;
    put(out, frame.position[i]);
    out << "\n";
  }
  out << "\nVelocities\n\n";
  for (std::size_t i = 0; i < frame.size(); ++i) {
    out << frame.id[i];
    put(out, frame.velocity[i]);
    put(out, frame.angular_velocity[i]);
    out << "\n";
  }
}

Frame read_lammps_data(const std::filesystem::path& path) {
  DataReader reader(path);
  Frame frame;
  frame.source = path.string();
  std::string line;
  if (!reader.next(line)) reader.fail("an empty file (a data file starts with a title line)");
  long long atoms = -1;
  // The header: counts and box lines up to the first section name.
  std::string section;
  while (reader.next(line)) {
    const auto w = words_of(line);
    if (w.empty()) continue;
    if (w.size() == 2 && w[1] == "atoms") {
      atoms = reader.integer(w[0], "number of atoms");
      if (atoms < 0) reader.fail("number of atoms: expected a non-negative integer");
    } else if (std::isalpha(static_cast<unsigned char>(w[0][0]))) {
      section = w[0];
      break;
    }
  }
  if (atoms < 0) reader.fail("the header has no \"N atoms\" line");
  std::unordered_map<long long, std::size_t> row;
  bool saw_atoms = false;
  while (!section.empty()) {
    const std::string current = section;
    section.clear();
    // Rows follow the section name after a blank line; a new name (a word starting with a
    // letter) ends the section.
    while (reader.next(line)) {
      const auto w = words_of(line);
      if (w.empty()) continue;
      if (std::isalpha(static_cast<unsigned char>(w[0][0]))) {
        section = w[0];
        break;
      }
      if (current == "Atoms") {
        // atom_style sphere: id type diameter density x y z, optionally image flags ix iy iz.
        if (w.size() != 7 && w.size() != 10) {
          reader.fail("Atoms: expected 7 columns (id type diameter density x y z, atom_style sphere) "
                      "or 10 with image flags, got " + std::to_string(w.size()));
        }
        const long long id = reader.integer(w[0], "atom id");
        const double diameter = reader.number(w[2], "diameter");
        if (!(diameter > 0.0)) reader.fail("diameter must be positive (a point particle cannot be a sphere)");
        if (!row.emplace(id, frame.size()).second) reader.fail("atom id " + w[0] + " appears twice");
        frame.id.push_back(id);
        frame.radius.push_back(0.5 * diameter);
        frame.position.emplace_back(reader.number(w[4], "x"), reader.number(w[5], "y"), reader.number(w[6], "z"));
        frame.velocity.push_back(Vec3::Zero());
        frame.angular_velocity.push_back(Vec3::Zero());
        saw_atoms = true;
      } else if (current == "Velocities") {
        if (w.size() != 7) reader.fail("Velocities: expected 7 columns (id vx vy vz omegax omegay omegaz), got " + std::to_string(w.size()));
        const auto at = row.find(reader.integer(w[0], "atom id"));
        if (at == row.end()) reader.fail("Velocities: atom id " + w[0] + " is not in the Atoms section (which must come first)");
        frame.velocity[at->second] = Vec3(reader.number(w[1], "vx"), reader.number(w[2], "vy"), reader.number(w[3], "vz"));
        frame.angular_velocity[at->second] = Vec3(reader.number(w[4], "omegax"), reader.number(w[5], "omegay"), reader.number(w[6], "omegaz"));
      }
      // Other sections (Masses, Pair Coeffs, Bonds ...) carry nothing a sphere needs.
    }
  }
  if (!saw_atoms && atoms > 0) reader.fail("no Atoms section");
  if ((long long)frame.size() != atoms) {
    reader.fail("the header says " + std::to_string(atoms) + " atoms but the Atoms section has " +
                std::to_string(frame.size()));
  }
  return frame;
}

bool looks_like_lammps_data(const std::filesystem::path& path) {
  LineSource in(path, "file");
  std::string line;
  return in.next(line) && line.rfind("ITEM:", 0) != 0;
}

}  // namespace sandpile
