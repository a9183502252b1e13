#include "analysis/formats/run_file_reader.hpp"

#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "sim/io/hdf5_handle.hpp"
#include "sim/scene/scene_parser.hpp"

namespace sandpile {
namespace {

using namespace hdf5;

[[noreturn]] void fail(const std::filesystem::path& file, const std::string& what) {
  throw std::runtime_error(file.string() + ": " + what);
}

// A live or killed run is read in SWMR mode, where HDF5 retries a metadata read whose checksum
// fails, sleeping twice as long each time: with its default of 100 attempts a damaged file
// sleeps for ever. 24 attempts wait about 17 ms in all, enough for a read torn by a writer.
constexpr unsigned kSwmrReadAttempts = 24;

// An open run file, closed on every path out.
class RunFile {
 public:
  explicit RunFile(const std::filesystem::path& path) : path_(path) {
    silence_error_printing();
    std::error_code error;
    if (!std::filesystem::exists(path, error)) fail(path, "no such file");
    if (std::filesystem::is_directory(path, error)) fail(path, "is a directory, not a run.h5 file");
    // A finished file opens plainly (no retries at all); one still marked open for writing
    // (a run going on, or killed) needs SWMR read.
    hid_t id = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    if (id < 0) {
      H5Eclear2(H5E_DEFAULT);
      Properties access(H5Pcreate(H5P_FILE_ACCESS), "file access properties");
      check(H5Pset_metadata_read_attempts(access, kSwmrReadAttempts), "bounding SWMR read attempts");
      id = H5Fopen(path.c_str(), H5F_ACC_RDONLY | H5F_ACC_SWMR_READ, access);
    }
    if (id < 0) {
      const Error e = error_for("opening");
      fail(path, e.damaged() ? std::string("damaged: its superblock or root group fails its checksum")
                             : "not an HDF5 file (or not readable)");
    }
    file_ = File(id, "opening");
    if (!has("particles")) fail(path, "no /particles group: not a sandpile run file");
  }

  const std::filesystem::path& path() const { return path_; }

  bool has(const std::string& dataset) const {
    // Walk the path one link at a time: H5Lexists needs every parent to exist.
    std::size_t start = 0;
    while (true) {
      const std::size_t slash = dataset.find('/', start);
      const std::string prefix = dataset.substr(0, slash);
      const htri_t exists = H5Lexists(file_, prefix.c_str(), H5P_DEFAULT);
      if (exists < 0) throw error_for("looking up /" + prefix);
      if (exists == 0) return false;
      if (slash == std::string::npos) return true;
      start = slash + 1;
    }
  }
  std::vector<hsize_t> dims(const std::string& dataset) const {
    const Dataset set = open(dataset);
    const Space space(H5Dget_space(set), "reading the shape of /" + dataset);
    const int rank = H5Sget_simple_extent_ndims(space);
    if (rank < 1) throw error_for("reading the shape of /" + dataset);
    std::vector<hsize_t> d(rank);
    check(H5Sget_simple_extent_dims(space, d.data(), nullptr), "reading the shape of /" + dataset);
    return d;
  }
  // Rows [first, first + count) of a dataset (all of each row).
  template <class T>
  std::vector<T> rows(const std::string& dataset, hid_t type, hsize_t first, hsize_t count) const {
    const Dataset set = open(dataset);
    const Space space(H5Dget_space(set), "reading the shape of /" + dataset);
    const int rank = H5Sget_simple_extent_ndims(space);
    if (rank < 1) throw error_for("reading the shape of /" + dataset);
    std::vector<hsize_t> d(rank), start(rank, 0);
    check(H5Sget_simple_extent_dims(space, d.data(), nullptr), "reading the shape of /" + dataset);
    if (first + count > d[0]) {
      fail(path_, "/" + dataset + ": rows " + std::to_string(first) + "+" + std::to_string(count) + " beyond its " +
                      std::to_string(d[0]) + " (the file is inconsistent: damaged or cut short)");
    }
    std::vector<hsize_t> extent = d;
    start[0] = first;
    extent[0] = count;
    hsize_t values = 1;
    for (hsize_t e : extent) values *= e;
    std::vector<T> out(values);
    if (values > 0) {
      check(H5Sselect_hyperslab(space, H5S_SELECT_SET, start.data(), nullptr, extent.data(), nullptr),
            "selecting rows of /" + dataset);
      const Space memory(H5Screate_simple(rank, extent.data(), nullptr), "a memory dataspace");
      check(H5Dread(set, type, memory, space, H5P_DEFAULT, out.data()), "reading /" + dataset);
    }
    return out;
  }
  std::string string_attribute(const std::string& object, const std::string& name) const {
    if (!check_tri(H5Aexists_by_name(file_, object.c_str(), name.c_str(), H5P_DEFAULT),
                   "looking up attribute " + name + " of /" + object)) {
      return "";
    }
    const Attribute attribute(H5Aopen_by_name(file_, object.c_str(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT),
                              "opening attribute " + name + " of /" + object);
    const Type type(H5Aget_type(attribute), "reading the type of attribute " + name);
    if (H5Tget_class(type) != H5T_STRING || H5Tis_variable_str(type) != 0) {
      fail(path_, "attribute " + name + " of /" + object + " is not a fixed-length string");
    }
    std::string value(H5Tget_size(type), '\0');
    check(H5Aread(attribute, type, value.data()), "reading attribute " + name + " of /" + object);
    value.resize(value.find('\0') == std::string::npos ? value.size() : value.find('\0'));
    return value;
  }
  // A scalar double attribute; empty where the object or the attribute is missing.
  std::optional<double> double_attribute(const std::string& object, const std::string& name) const {
    if (!has(object) || !check_tri(H5Aexists_by_name(file_, object.c_str(), name.c_str(), H5P_DEFAULT),
                                   "looking up attribute " + name + " of /" + object)) {
      return std::nullopt;
    }
    const Attribute attribute(H5Aopen_by_name(file_, object.c_str(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT),
                              "opening attribute " + name + " of /" + object);
    const Space space(H5Aget_space(attribute), "reading the shape of attribute " + name);
    if (H5Sget_simple_extent_npoints(space) != 1) fail(path_, "attribute " + name + " of /" + object + " is not one number");
    double value = 0.0;
    check(H5Aread(attribute, H5T_NATIVE_DOUBLE, &value), "reading attribute " + name + " of /" + object);
    return value;
  }

 private:
  Dataset open(const std::string& dataset) const {
    if (!has(dataset)) fail(path_, "missing dataset /" + dataset);
    return Dataset(H5Dopen2(file_, dataset.c_str(), H5P_DEFAULT), "opening /" + dataset);
  }
  std::filesystem::path path_;
  File file_;
};

Vec3 vec3_at(const std::vector<double>& values, std::size_t row) {
  return Vec3(values[3 * row], values[3 * row + 1], values[3 * row + 2]);
}

void read_contacts(const RunFile& file, const std::string& group, hsize_t frame, bool walls, Frame& out) {
  if (!file.has(group + "/first")) return;
  const auto first = file.rows<std::int64_t>(group + "/first", H5T_NATIVE_INT64, frame, 1)[0];
  const auto count = file.rows<std::int64_t>(group + "/count", H5T_NATIVE_INT64, frame, 1)[0];
  if (first < 0 || count < 0) fail(file.path(), group + ": negative row range in frame " + std::to_string(frame));
  const hsize_t f = hsize_t(first), n = hsize_t(count);
  const auto a = file.rows<std::int64_t>(group + (walls ? "/id" : "/id_a"), H5T_NATIVE_INT64, f, n);
  const auto b = file.rows<std::int64_t>(group + (walls ? "/wall" : "/id_b"), H5T_NATIVE_INT64, f, n);
  const auto fn = file.rows<double>(group + "/normal_force", H5T_NATIVE_DOUBLE, f, n);
  const auto ft = file.rows<double>(group + "/tangential_force", H5T_NATIVE_DOUBLE, f, n);
  const auto ra = file.rows<double>(group + (walls ? "/rolling_torque" : "/rolling_torque_a"), H5T_NATIVE_DOUBLE, f, n);
  const auto rb = walls ? std::vector<double>(3 * n, 0.0)
                        : file.rows<double>(group + "/rolling_torque_b", H5T_NATIVE_DOUBLE, f, n);
  // Files written before rolling_resistance existed: the torque's size, which is zero at rest.
  std::vector<double> resistance(n);
  if (file.has(group + "/rolling_resistance")) {
    resistance = file.rows<double>(group + "/rolling_resistance", H5T_NATIVE_DOUBLE, f, n);
  } else {
    for (hsize_t k = 0; k < n; ++k) resistance[k] = vec3_at(ra, k).norm();
  }
  const auto overlap = file.rows<double>(group + "/overlap", H5T_NATIVE_DOUBLE, f, n);
  const auto point = file.rows<double>(group + "/contact_point", H5T_NATIVE_DOUBLE, f, n);
  for (hsize_t k = 0; k < n; ++k) {
    out.contacts.push_back(FrameContact{a[k], b[k], walls, vec3_at(fn, k), vec3_at(ft, k), vec3_at(ra, k),
                                        vec3_at(rb, k), resistance[k], overlap[k], vec3_at(point, k)});
  }
}

std::size_t frame_count(const RunFile& file) { return file.dims("particles/all/position/value")[0]; }

Frame read_frame(const RunFile& file, hsize_t f, bool with_contacts) {
  const hsize_t rows = file.dims("particles/all/position/value")[1];
  Frame out;
  out.source = file.path().string();
  out.stated_diameter = file.double_attribute("parameters", "diameter");
  out.step = file.rows<std::int64_t>("particles/all/position/step", H5T_NATIVE_INT64, f, 1)[0];
  out.time = file.rows<double>("particles/all/position/time", H5T_NATIVE_DOUBLE, f, 1)[0];
  const auto x = file.rows<double>("particles/all/position/value", H5T_NATIVE_DOUBLE, f, 1);
  const auto v = file.rows<double>("particles/all/velocity/value", H5T_NATIVE_DOUBLE, f, 1);
  const auto w = file.rows<double>("particles/all/angular_velocity/value", H5T_NATIVE_DOUBLE, f, 1);
  const auto r = file.rows<double>("particles/all/radius/value", H5T_NATIVE_DOUBLE, f, 1);
  const auto ids = file.rows<std::int64_t>("particles/all/id/value", H5T_NATIVE_INT64, f, 1);
  if (x.size() != 3 * rows || r.size() != rows || ids.size() != rows || v.size() != x.size() || w.size() != x.size()) {
    fail(file.path(), "particle arrays of frame " + std::to_string(f) + " disagree in size");
  }
  for (hsize_t row = 0; row < rows; ++row) {
    if (ids[row] < 0) continue;  // removed by a sink
    out.id.push_back(ids[row]);
    out.position.push_back(vec3_at(x, row));
    out.velocity.push_back(vec3_at(v, row));
    out.angular_velocity.push_back(vec3_at(w, row));
    out.radius.push_back(r[row]);
  }
  if (with_contacts) {
    read_contacts(file, "contacts/particle_particle", f, false, out);
    read_contacts(file, "contacts/particle_wall", f, true, out);
  }
  return out;
}

// After frame `bad` failed: the last frame before it that reads whole (every checksum good).
std::string last_good_frame(const RunFile& file, long bad) {
  for (long k = bad - 1; k >= 0; --k) {
    try {
      const Frame good = read_frame(file, hsize_t(k), true);
      return "the last good frame is " + std::to_string(k) + " (step " + std::to_string(good.step) +
             ", t = " + std::to_string(good.time) + " s)";
    } catch (const std::exception&) {
    }
  }
  return bad > 0 ? "no frame before it reads intact either" : "it is the first frame";
}

// Runs `read` on `file`, turning an HDF5 failure into one line that says the file is damaged
// and, for a frame, which is the last good one.
template <class Read>
auto guarded(const RunFile& file, long frame, Read read) {
  try {
    return read();
  } catch (const Error& e) {
    std::string message = (e.damaged() ? "damaged: " : "unreadable: ") + std::string(e.what());
    if (frame >= 0) message = "frame " + std::to_string(frame) + " is " + message + "; " + last_good_frame(file, frame);
    else message += " (the file's index of frames cannot be read, so no frame can be vouched for)";
    fail(file.path(), message);
  }
}

}  // namespace

std::size_t count_run_frames(const std::filesystem::path& path) {
  const RunFile file(path);
  return guarded(file, -1, [&] { return frame_count(file); });
}

long frame_index_at_time(const std::filesystem::path& path, double time) {
  if (!std::isfinite(time)) fail(path, "--time must be a finite number of seconds");
  const RunFile file(path);
  const auto times = guarded(file, -1, [&] {
    return file.rows<double>("particles/all/position/time", H5T_NATIVE_DOUBLE, 0, frame_count(file));
  });
  if (times.empty()) fail(path, "no frames");
  long best = 0;
  for (long k = 1; k < long(times.size()); ++k) {
    if (std::abs(times[k] - time) < std::abs(times[best] - time)) best = k;
  }
  return best;
}

Frame read_run_frame(const std::filesystem::path& path, long index, bool with_contacts) {
  const RunFile file(path);
  const long frames = long(guarded(file, -1, [&] { return frame_count(file); }));
  const long k = index < 0 ? frames + index : index;
  if (k < 0 || k >= frames) {
    fail(path, "frame " + std::to_string(index) + " does not exist (the file has " + std::to_string(frames) + " frames)");
  }
  return guarded(file, k, [&] { return read_frame(file, hsize_t(k), with_contacts); });
}

bool run_has_contacts(const std::filesystem::path& path) {
  const RunFile file(path);
  return guarded(file, -1, [&] { return file.has("contacts/particle_particle/first"); });
}

std::optional<Scene> read_run_scene(const std::filesystem::path& path) {
  const RunFile file(path);
  const std::string text = guarded(file, -1, [&] { return file.string_attribute("parameters", "scene_toml"); });
  if (text.empty()) return std::nullopt;
  return parse_scene(text, path.string() + " (stored scene)");
}

}  // namespace sandpile
