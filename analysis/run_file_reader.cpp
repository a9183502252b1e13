#include "analysis/run_file_reader.hpp"

#include <hdf5.h>

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "sim/scene/scene_parser.hpp"

namespace sandpile {
namespace {

[[noreturn]] void fail(const std::filesystem::path& file, const std::string& what) {
  throw std::runtime_error(file.string() + ": " + what);
}

// An open run file, closed on every path out.
class RunFile {
 public:
  explicit RunFile(const std::filesystem::path& path) : path_(path) {
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);  // errors are reported as exceptions instead
    if (!std::filesystem::exists(path)) fail(path, "no such file");
    id_ = H5Fopen(path.c_str(), H5F_ACC_RDONLY | H5F_ACC_SWMR_READ, H5P_DEFAULT);
    if (id_ < 0) id_ = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    if (id_ < 0) fail(path, "not an HDF5 file (or not readable)");
    if (H5Lexists(id_, "particles", H5P_DEFAULT) <= 0) fail(path, "no /particles group: not a sandpile run file");
  }
  ~RunFile() { H5Fclose(id_); }
  RunFile(const RunFile&) = delete;
  RunFile& operator=(const RunFile&) = delete;

  bool has(const std::string& dataset) const {
    // Walk the path one link at a time: H5Lexists needs every parent to exist.
    std::string prefix;
    std::size_t start = 0;
    while (true) {
      const std::size_t slash = dataset.find('/', start);
      prefix = dataset.substr(0, slash);
      if (H5Lexists(id_, prefix.c_str(), H5P_DEFAULT) <= 0) return false;
      if (slash == std::string::npos) return true;
      start = slash + 1;
    }
  }
  std::vector<hsize_t> dims(const std::string& dataset) const {
    const hid_t set = open(dataset);
    const hid_t space = H5Dget_space(set);
    std::vector<hsize_t> d(H5Sget_simple_extent_ndims(space));
    H5Sget_simple_extent_dims(space, d.data(), nullptr);
    H5Sclose(space);
    H5Dclose(set);
    return d;
  }
  // Rows [first, first + count) of a dataset whose rows have `row_size` values.
  template <class T>
  std::vector<T> rows(const std::string& dataset, hid_t type, hsize_t first, hsize_t count) const {
    const hid_t set = open(dataset);
    const hid_t space = H5Dget_space(set);
    const int rank = H5Sget_simple_extent_ndims(space);
    std::vector<hsize_t> d(rank), start(rank, 0), extent;
    H5Sget_simple_extent_dims(space, d.data(), nullptr);
    if (first + count > d[0]) fail(path_, dataset + ": rows " + std::to_string(first) + "+" + std::to_string(count) +
                                              " beyond its " + std::to_string(d[0]));
    extent = d;
    start[0] = first;
    extent[0] = count;
    hsize_t values = 1;
    for (hsize_t e : extent) values *= e;
    std::vector<T> out(values);
    if (values > 0) {
      H5Sselect_hyperslab(space, H5S_SELECT_SET, start.data(), nullptr, extent.data(), nullptr);
      const hid_t memory = H5Screate_simple(rank, extent.data(), nullptr);
      if (H5Dread(set, type, memory, space, H5P_DEFAULT, out.data()) < 0) fail(path_, "cannot read " + dataset);
      H5Sclose(memory);
    }
    H5Sclose(space);
    H5Dclose(set);
    return out;
  }
  std::string string_attribute(const std::string& object, const std::string& name) const {
    if (H5Aexists_by_name(id_, object.c_str(), name.c_str(), H5P_DEFAULT) <= 0) return "";
    const hid_t attribute = H5Aopen_by_name(id_, object.c_str(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT);
    const hid_t type = H5Aget_type(attribute);
    std::string value(H5Tget_size(type), '\0');
    H5Aread(attribute, type, value.data());
    H5Tclose(type);
    H5Aclose(attribute);
    value.resize(value.find('\0') == std::string::npos ? value.size() : value.find('\0'));
    return value;
  }

 private:
  hid_t open(const std::string& dataset) const {
    const hid_t set = H5Dopen2(id_, dataset.c_str(), H5P_DEFAULT);
    if (set < 0) fail(path_, "missing dataset /" + dataset);
    return set;
  }
  std::filesystem::path path_;
  hid_t id_ = -1;
};

Vec3 vec3_at(const std::vector<double>& values, std::size_t row) {
  return Vec3(values[3 * row], values[3 * row + 1], values[3 * row + 2]);
}

void read_contacts(const RunFile& file, const std::string& group, hsize_t frame, bool walls, Frame& out) {
  if (!file.has(group + "/first")) return;
  const auto first = file.rows<std::int64_t>(group + "/first", H5T_NATIVE_INT64, frame, 1)[0];
  const auto count = file.rows<std::int64_t>(group + "/count", H5T_NATIVE_INT64, frame, 1)[0];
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

}  // namespace

std::size_t count_run_frames(const std::filesystem::path& path) {
  RunFile file(path);
  return file.dims("particles/all/position/value")[0];
}

long frame_index_at_time(const std::filesystem::path& path, double time) {
  RunFile file(path);
  const auto n = file.dims("particles/all/position/time")[0];
  const auto times = file.rows<double>("particles/all/position/time", H5T_NATIVE_DOUBLE, 0, n);
  if (times.empty()) fail(path, "no frames");
  long best = 0;
  for (long k = 1; k < long(times.size()); ++k) {
    if (std::abs(times[k] - time) < std::abs(times[best] - time)) best = k;
  }
  return best;
}

Frame read_run_frame(const std::filesystem::path& path, long index, bool with_contacts) {
  RunFile file(path);
  const auto dims = file.dims("particles/all/position/value");
  const long frames = long(dims[0]);
  const long k = index < 0 ? frames + index : index;
  if (k < 0 || k >= frames) {
    fail(path, "frame " + std::to_string(index) + " does not exist (the file has " + std::to_string(frames) + " frames)");
  }
  const hsize_t f = hsize_t(k), rows = dims[1];
  Frame out;
  out.source = path.string();
  out.step = file.rows<std::int64_t>("particles/all/position/step", H5T_NATIVE_INT64, f, 1)[0];
  out.time = file.rows<double>("particles/all/position/time", H5T_NATIVE_DOUBLE, f, 1)[0];
  const auto x = file.rows<double>("particles/all/position/value", H5T_NATIVE_DOUBLE, f, 1);
  const auto v = file.rows<double>("particles/all/velocity/value", H5T_NATIVE_DOUBLE, f, 1);
  const auto w = file.rows<double>("particles/all/angular_velocity/value", H5T_NATIVE_DOUBLE, f, 1);
  const auto r = file.rows<double>("particles/all/radius/value", H5T_NATIVE_DOUBLE, f, 1);
  const auto ids = file.rows<std::int64_t>("particles/all/id/value", H5T_NATIVE_INT64, f, 1);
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

std::optional<Scene> read_run_scene(const std::filesystem::path& path) {
  const std::string text = RunFile(path).string_attribute("parameters", "scene_toml");
  if (text.empty()) return std::nullopt;
  return parse_scene(text, path.string() + " (stored scene)");
}

}  // namespace sandpile
