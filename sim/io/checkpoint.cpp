#include "sim/io/checkpoint.hpp"

#include "sim/io/hdf5_output.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <vector>

namespace sandpile {
namespace {

using namespace hdf5;

constexpr int kFormatVersion = 4;  // 2: EPSD rolling springs, twists and torques; 3: the last rebuild's time; 4: the insertion's progress

template <class T> hid_t native_type();
template <> hid_t native_type<double>() { return H5T_NATIVE_DOUBLE; }
template <> hid_t native_type<std::uint32_t>() { return H5T_NATIVE_UINT32; }
template <> hid_t native_type<std::uint8_t>() { return H5T_NATIVE_UINT8; }
template <> hid_t native_type<std::uint64_t>() { return H5T_NATIVE_UINT64; }
template <> hid_t native_type<std::int32_t>() { return H5T_NATIVE_INT32; }
template <> hid_t native_type<std::int64_t>() { return H5T_NATIVE_INT64; }

template <class T, class Allocator>
void write_array(hid_t group, const std::string& name, const std::vector<T, Allocator>& values) {
  fixed_dataset(group, name, native_type<T>(), {hsize_t(values.size())}, values.data());
}
template <class Allocator>
void write_array(hid_t group, const std::string& name, const std::vector<Vec3, Allocator>& values) {
  std::vector<double> flat;
  flat.reserve(3 * values.size());
  for (const Vec3& v : values) flat.insert(flat.end(), {v.x(), v.y(), v.z()});
  fixed_dataset(group, name, H5T_NATIVE_DOUBLE, {hsize_t(values.size()), 3}, flat.data());
}
template <class T>
void scalar(hid_t object, const std::string& name, T value) {
  numeric_attribute<T>(object, name, native_type<T>(), {value});
}

void write_contacts(hid_t file, const std::string& name, const ContactList& c) {
  const Group g = make_group(file, name);
  write_array(g, "particle", c.particle);
  write_array(g, "other", c.other);
  write_array(g, "tangential_displacement", c.tangential_displacement);
  write_array(g, "rolling_spring", c.rolling_spring);
  write_array(g, "rolling_torque", c.rolling_torque);
  write_array(g, "rolling_twist", c.rolling_twist);
  write_array(g, "normal_force", c.normal_force);
  write_array(g, "tangential_force", c.tangential_force);
  write_array(g, "tangential_moment", c.tangential_moment);
  write_array(g, "overlap", c.overlap);
  write_array(g, "rolling_resistance", c.rolling_resistance);
  write_array(g, "by_particle", c.by_particle);
  write_array(g, "by_other", c.by_other);
  write_array(g, "by_other_entries", c.by_other_entries);
}

void write_file(const std::filesystem::path& path, const Checkpoint& k) {
  Properties access(H5Pcreate(H5P_FILE_ACCESS), "file access properties");
  check(H5Pset_libver_bounds(access, H5F_LIBVER_LATEST, H5F_LIBVER_LATEST), "choosing the file format");
  File file(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, access), "creating the checkpoint");
  const SimulationState& s = k.simulation;
  const RunLoopState& loop = k.loop;
  string_attribute(file, "format", "sandpile checkpoint");
  scalar<std::int32_t>(file, "version", kFormatVersion);
  string_attribute(file, "scene_toml", k.scene_toml);
  string_attribute(file, "scene_path", k.scene_path);
  scalar(file, "time", s.time);
  scalar(file, "time_step", s.time_step);
  scalar<std::uint64_t>(file, "step", s.step);
  scalar<std::uint64_t>(file, "rebuilds", s.rebuilds);
  scalar<std::uint64_t>(file, "initial_count", s.initial_count);
  scalar<std::uint8_t>(file, "rebuild_requested", s.rebuild_requested ? 1 : 0);
  scalar(file, "last_rebuild_time", s.last_rebuild_time);
  scalar<std::uint64_t>(file, "inserted", s.insertion.inserted);
  scalar<std::int64_t>(file, "last_insertion_event", s.insertion.last_event);
  scalar(file, "rest_since", loop.rest_since.value_or(std::numeric_limits<double>::quiet_NaN()));
  scalar<std::uint64_t>(file, "particle_steps", loop.particle_steps);
  scalar(file, "wall_seconds", loop.wall_seconds);
  scalar<std::uint64_t>(file, "first_step", loop.first_step);
  scalar<std::uint64_t>(file, "frames_written", loop.written.frames);
  scalar<std::uint64_t>(file, "observations_written", loop.written.observations);
  scalar<std::uint64_t>(file, "pair_contact_rows_written", loop.written.pair_rows);
  scalar<std::uint64_t>(file, "wall_contact_rows_written", loop.written.wall_rows);
  string_attribute(file, "time_step_choice", loop.time_step_choice);
  scalar<std::int32_t>(file, "threads", loop.threads);
  scalar(file, "impact_speed", loop.impact_speed);
  {
    const Group g = make_group(file, "particles");
    const ParticleArrays& p = s.particles;
    write_array(g, "id", p.id);
    write_array(g, "position", p.position);
    write_array(g, "velocity", p.velocity);
    write_array(g, "angular_velocity", p.angular_velocity);
    write_array(g, "force", p.force);
    write_array(g, "torque", p.torque);
    write_array(g, "rolling_resistance", p.rolling_resistance);
    write_array(g, "radius", p.radius);
    write_array(g, "mass", p.mass);
    write_array(g, "inertia", p.inertia);
    write_array(g, "position_at_rebuild", s.positions_at_rebuild);
  }
  write_contacts(file, "pair_contacts", s.pairs);
  write_contacts(file, "wall_contacts", s.wall_contacts);
  {
    const Group g = make_group(file, "walls");
    write_array(g, "removed", s.wall_removed);
  }
  file.close("closing the checkpoint");
}

void sync(const std::filesystem::path& path, bool directory) {
  const int fd = ::open(path.c_str(), directory ? O_RDONLY | O_DIRECTORY : O_RDONLY);
  if (fd < 0) throw std::runtime_error(path.string() + ": cannot open to sync: " + std::strerror(errno));
  const int status = ::fsync(fd);
  const int saved = errno;
  ::close(fd);
  if (status != 0) {
    throw std::runtime_error(path.string() + ": " + (saved == ENOSPC ? std::string("disk full") : std::strerror(saved)) +
                             " (syncing the checkpoint)");
  }
}

// ---- reading -------------------------------------------------------------------------------

class Reader {
 public:
  explicit Reader(const std::filesystem::path& path) : path_(path) {
    std::error_code error;
    if (!std::filesystem::exists(path, error)) fail("no checkpoint here");
    const hid_t id = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    if (id < 0) {
      const Error e = error_for("opening");
      fail(e.damaged() ? "damaged (a checksum fails)" : "not a readable HDF5 checkpoint");
    }
    file_ = File(id, "opening");
  }
  [[noreturn]] void fail(const std::string& what) const {
    throw std::runtime_error(path_.string() + ": " + what);
  }
  hid_t file() const { return file_; }

  std::string string_attribute(const std::string& name) const {
    const Attribute a = open_attribute(name);
    const Type type(H5Aget_type(a), "reading the type of " + name);
    if (H5Tget_class(type) != H5T_STRING || H5Tis_variable_str(type) != 0) fail("attribute " + name + " is not a string");
    std::string value(H5Tget_size(type), '\0');
    check(H5Aread(a, type, value.data()), "reading " + name);
    const auto end = value.find('\0');
    if (end != std::string::npos) value.resize(end);
    return value;
  }
  template <class T>
  T scalar(const std::string& name) const {
    const Attribute a = open_attribute(name);
    const Space space(H5Aget_space(a), "reading the shape of " + name);
    if (H5Sget_simple_extent_npoints(space) != 1) fail("attribute " + name + " is not a single number");
    T value{};
    check(H5Aread(a, native_type<T>(), &value), "reading " + name);
    return value;
  }
  // A dataset of shape (rows) or (rows, columns).
  template <class T>
  std::vector<T> array(const std::string& name, hsize_t columns) const {
    if (!check_tri(H5Lexists(file_, name.substr(0, name.find('/')).c_str(), H5P_DEFAULT), "looking up " + name) ||
        !check_tri(H5Lexists(file_, name.c_str(), H5P_DEFAULT), "looking up " + name)) {
      fail("missing dataset /" + name);
    }
    const Dataset set(H5Dopen2(file_, name.c_str(), H5P_DEFAULT), "opening /" + name);
    const Space space(H5Dget_space(set), "reading the shape of /" + name);
    const int rank = H5Sget_simple_extent_ndims(space);
    hsize_t dims[2] = {0, 0};
    if (rank != (columns > 1 ? 2 : 1)) fail("/" + name + " has the wrong shape");
    check(H5Sget_simple_extent_dims(space, dims, nullptr), "reading the shape of /" + name);
    if (columns > 1 && dims[1] != columns) fail("/" + name + " has the wrong shape");
    std::vector<T> out(dims[0] * columns);
    if (!out.empty()) check(H5Dread(set, native_type<T>(), H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()), "reading /" + name);
    return out;
  }
  std::vector<Vec3> vectors(const std::string& name) const {
    const std::vector<double> flat = array<double>(name, 3);
    std::vector<Vec3> out(flat.size() / 3);
    for (std::size_t i = 0; i < out.size(); ++i) out[i] = Vec3(flat[3 * i], flat[3 * i + 1], flat[3 * i + 2]);
    return out;
  }

 private:
  Attribute open_attribute(const std::string& name) const {
    if (!check_tri(H5Aexists(file_, name.c_str()), "looking up " + name)) fail("missing attribute " + name);
    return Attribute(H5Aopen(file_, name.c_str(), H5P_DEFAULT), "opening attribute " + name);
  }
  std::filesystem::path path_;
  File file_;
};

// A dataset read into an array of the state, whatever that array's allocator.
template <class T, class Allocator>
void read_into(std::vector<T, Allocator>& to, const std::vector<T>& from) {
  to.assign(from.begin(), from.end());
}

ContactList read_contacts(const Reader& r, const std::string& name) {
  ContactList c;
  read_into(c.particle, r.array<std::uint32_t>(name + "/particle", 1));
  read_into(c.other, r.array<std::uint32_t>(name + "/other", 1));
  read_into(c.tangential_displacement, r.vectors(name + "/tangential_displacement"));
  read_into(c.rolling_spring, r.vectors(name + "/rolling_spring"));
  read_into(c.rolling_torque, r.vectors(name + "/rolling_torque"));
  read_into(c.rolling_twist, r.array<double>(name + "/rolling_twist", 1));
  read_into(c.normal_force, r.vectors(name + "/normal_force"));
  read_into(c.tangential_force, r.vectors(name + "/tangential_force"));
  read_into(c.tangential_moment, r.vectors(name + "/tangential_moment"));
  read_into(c.overlap, r.array<double>(name + "/overlap", 1));
  read_into(c.rolling_resistance, r.array<double>(name + "/rolling_resistance", 1));
  read_into(c.by_particle, r.array<std::uint32_t>(name + "/by_particle", 1));
  read_into(c.by_other, r.array<std::uint32_t>(name + "/by_other", 1));
  read_into(c.by_other_entries, r.array<std::uint32_t>(name + "/by_other_entries", 1));
  const std::size_t n = c.size();
  if (c.other.size() != n || c.normal_force.size() != n || c.tangential_force.size() != n ||
      c.tangential_moment.size() != n || c.overlap.size() != n || c.rolling_resistance.size() != n ||
      (!c.tangential_displacement.empty() && c.tangential_displacement.size() != n) ||
      c.rolling_spring.size() != c.rolling_torque.size() ||
      (!c.rolling_spring.empty() && c.rolling_spring.size() != n) ||
      (!c.rolling_twist.empty() && c.rolling_twist.size() != n)) {
    r.fail("/" + name + ": its arrays disagree in length");
  }
  return c;
}

Checkpoint read_file(const Reader& r) {
  if (r.string_attribute("format") != "sandpile checkpoint") r.fail("not a sandpile checkpoint");
  const int version = r.scalar<std::int32_t>("version");
  if (version != kFormatVersion) {
    r.fail("checkpoint format version " + std::to_string(version) + ", this sandpile reads version " +
           std::to_string(kFormatVersion));
  }
  Checkpoint k;
  k.scene_toml = r.string_attribute("scene_toml");
  k.scene_path = r.string_attribute("scene_path");
  SimulationState& s = k.simulation;
  s.time = r.scalar<double>("time");
  s.time_step = r.scalar<double>("time_step");
  s.step = r.scalar<std::uint64_t>("step");
  s.rebuilds = r.scalar<std::uint64_t>("rebuilds");
  s.initial_count = r.scalar<std::uint64_t>("initial_count");
  s.rebuild_requested = r.scalar<std::uint8_t>("rebuild_requested") != 0;
  s.last_rebuild_time = r.scalar<double>("last_rebuild_time");
  s.insertion.inserted = r.scalar<std::uint64_t>("inserted");
  s.insertion.last_event = r.scalar<std::int64_t>("last_insertion_event");
  RunLoopState& loop = k.loop;
  const double rest = r.scalar<double>("rest_since");
  if (!std::isnan(rest)) loop.rest_since = rest;
  loop.particle_steps = r.scalar<std::uint64_t>("particle_steps");
  loop.wall_seconds = r.scalar<double>("wall_seconds");
  loop.first_step = r.scalar<std::uint64_t>("first_step");
  loop.written.frames = r.scalar<std::uint64_t>("frames_written");
  loop.written.observations = r.scalar<std::uint64_t>("observations_written");
  loop.written.pair_rows = r.scalar<std::uint64_t>("pair_contact_rows_written");
  loop.written.wall_rows = r.scalar<std::uint64_t>("wall_contact_rows_written");
  loop.time_step_choice = r.string_attribute("time_step_choice");
  loop.threads = r.scalar<std::int32_t>("threads");
  loop.impact_speed = r.scalar<double>("impact_speed");

  ParticleArrays& p = s.particles;
  read_into(p.id, r.array<std::uint32_t>("particles/id", 1));
  read_into(p.position, r.vectors("particles/position"));
  read_into(p.velocity, r.vectors("particles/velocity"));
  read_into(p.angular_velocity, r.vectors("particles/angular_velocity"));
  read_into(p.force, r.vectors("particles/force"));
  read_into(p.torque, r.vectors("particles/torque"));
  read_into(p.rolling_resistance, r.array<double>("particles/rolling_resistance", 1));
  read_into(p.radius, r.array<double>("particles/radius", 1));
  read_into(p.mass, r.array<double>("particles/mass", 1));
  read_into(p.inertia, r.array<double>("particles/inertia", 1));
  read_into(s.positions_at_rebuild, r.vectors("particles/position_at_rebuild"));
  const std::size_t n = p.size();
  for (std::size_t size : {p.position.size(), p.velocity.size(), p.angular_velocity.size(), p.force.size(),
                           p.torque.size(), p.rolling_resistance.size(), p.radius.size(), p.mass.size(),
                           p.inertia.size(), s.positions_at_rebuild.size()}) {
    if (size != n) r.fail("/particles: its arrays disagree in length");
  }
  for (std::uint32_t id : p.id) {
    if (id >= s.initial_count + s.insertion.inserted) {
      r.fail("/particles/id: an id beyond the initial count and the spheres inserted");
    }
  }
  s.pairs = read_contacts(r, "pair_contacts");
  s.wall_contacts = read_contacts(r, "wall_contacts");
  s.wall_removed = r.array<std::uint8_t>("walls/removed", 1);
  return k;
}

}  // namespace

void write_checkpoint(const std::filesystem::path& path, const Checkpoint& checkpoint) {
  silence_error_printing();
  const std::filesystem::path partial = path.string() + ".partial";
  try {
    write_file(partial, checkpoint);
  } catch (const Error& e) {
    std::error_code ignored;
    std::filesystem::remove(partial, ignored);
    throw std::runtime_error(partial.string() + ": " + e.what() + " (writing the checkpoint; the previous one is kept)");
  }
  sync(partial, false);
  std::error_code error;
  std::filesystem::rename(partial, path, error);
  if (error) throw std::runtime_error(path.string() + ": cannot replace the checkpoint: " + error.message());
  sync(path.parent_path().empty() ? std::filesystem::path(".") : path.parent_path(), true);
}

Checkpoint read_checkpoint(const std::filesystem::path& path) {
  silence_error_printing();
  const Reader reader(path);
  try {
    return read_file(reader);
  } catch (const Error& e) {
    throw std::runtime_error(path.string() + ": " + (e.damaged() ? "damaged: " : "unreadable: ") + e.what());
  }
}

}  // namespace sandpile
