#include "sim/io/snapshot_writer.hpp"

#include "sim/io/h5md_units.hpp"
#include "sim/io/hdf5_output.hpp"

#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "sim/observables.hpp"
#include "sim/scene/size_distribution.hpp"
#include "sim/simulation.hpp"

namespace sandpile {
namespace {

using namespace hdf5;

struct ContactDatasets {
  Extendible first, count, id_a, id_b, normal_force, tangential_force, rolling_a, rolling_b,
      rolling_resistance, overlap, contact_point;

  void create(hid_t parent, const std::string& name, bool pair) {
    const Group g = make_group(parent, name);
    first = Extendible(g, "first", H5T_NATIVE_INT64, {}, 256, nullptr);
    count = Extendible(g, "count", H5T_NATIVE_INT64, {}, 256, nullptr);
    id_a = Extendible(g, pair ? "id_a" : "id", H5T_NATIVE_INT64, {}, 4096, nullptr);
    id_b = Extendible(g, pair ? "id_b" : "wall", H5T_NATIVE_INT64, {}, 4096, nullptr);
    normal_force = Extendible(g, "normal_force", H5T_NATIVE_DOUBLE, {3}, 4096, nullptr);
    tangential_force = Extendible(g, "tangential_force", H5T_NATIVE_DOUBLE, {3}, 4096, nullptr);
    rolling_a = Extendible(g, pair ? "rolling_torque_a" : "rolling_torque", H5T_NATIVE_DOUBLE, {3}, 4096, nullptr);
    if (pair) rolling_b = Extendible(g, "rolling_torque_b", H5T_NATIVE_DOUBLE, {3}, 4096, nullptr);
    rolling_resistance = Extendible(g, "rolling_resistance", H5T_NATIVE_DOUBLE, {}, 4096, nullptr);
    overlap = Extendible(g, "overlap", H5T_NATIVE_DOUBLE, {}, 4096, nullptr);
    contact_point = Extendible(g, "contact_point", H5T_NATIVE_DOUBLE, {3}, 4096, nullptr);
    string_attribute(g, "description",
                     pair ? "touching particle pairs per frame: rows first[k] .. first[k]+count[k]-1 "
                            "belong to frame k; forces are those on particle id_a"
                          : "touching particle-wall contacts per frame: rows first[k] .. "
                            "first[k]+count[k]-1 belong to frame k; forces are those on the particle");
  }
  void reopen(hid_t parent, const std::string& name, bool pair, hsize_t frames, hsize_t rows) {
    const Group g = open_group(parent, name);
    first = Extendible::reopen(g, "first", H5T_NATIVE_INT64, frames);
    count = Extendible::reopen(g, "count", H5T_NATIVE_INT64, frames);
    id_a = Extendible::reopen(g, pair ? "id_a" : "id", H5T_NATIVE_INT64, rows);
    id_b = Extendible::reopen(g, pair ? "id_b" : "wall", H5T_NATIVE_INT64, rows);
    normal_force = Extendible::reopen(g, "normal_force", H5T_NATIVE_DOUBLE, rows);
    tangential_force = Extendible::reopen(g, "tangential_force", H5T_NATIVE_DOUBLE, rows);
    rolling_a = Extendible::reopen(g, pair ? "rolling_torque_a" : "rolling_torque", H5T_NATIVE_DOUBLE, rows);
    if (pair) rolling_b = Extendible::reopen(g, "rolling_torque_b", H5T_NATIVE_DOUBLE, rows);
    rolling_resistance = Extendible::reopen(g, "rolling_resistance", H5T_NATIVE_DOUBLE, rows);
    overlap = Extendible::reopen(g, "overlap", H5T_NATIVE_DOUBLE, rows);
    contact_point = Extendible::reopen(g, "contact_point", H5T_NATIVE_DOUBLE, rows);
  }
  void close() {
    for (Extendible* e : {&first, &count, &id_a, &id_b, &normal_force, &tangential_force,
                          &rolling_a, &rolling_b, &rolling_resistance, &overlap, &contact_point}) {
      e->close();
    }
  }
};

Vec3 rolling_torque(const Vec3& spin, double resistance) {
  const double s = spin.norm();
  return s > 0.0 ? Vec3(-resistance / s * spin) : Vec3::Zero();
}

Properties latest_format_access() {
  Properties access(H5Pcreate(H5P_FILE_ACCESS), "file access properties");
  // SWMR needs the latest file format (HDF5 >= 1.10); it also checksums all metadata.
  check(H5Pset_libver_bounds(access, H5F_LIBVER_LATEST, H5F_LIBVER_LATEST), "choosing the file format");
  return access;
}

}  // namespace

struct SnapshotWriter::Impl {
  std::filesystem::path path;
  File file;
  std::size_t rows = 0;  // one row per initial particle id
  bool contacts = true;
  TimeSeries position, velocity, angular_velocity, force, torque, radius, id;
  TimeSeries kinetic, rotational, above_plate, mean_speed, count;
  Extendible contact_step, contact_time;
  ContactDatasets pairs, walls;

  std::vector<TimeSeries*> particle_series() {
    return {&position, &velocity, &angular_velocity, &force, &torque, &radius, &id};
  }
  std::vector<TimeSeries*> observable_series() { return {&kinetic, &rotational, &above_plate, &mean_speed, &count}; }

  // Datasets before the file: a file closes only once nothing in it is open.
  void close_datasets() {
    for (TimeSeries* t : particle_series()) t->close();
    for (TimeSeries* t : observable_series()) t->close();
    contact_step.close();
    contact_time.close();
    pairs.close();
    walls.close();
  }
  ~Impl() { close_datasets(); }

  // A failed HDF5 call as one line naming the file and what was being written.
  [[noreturn]] void fail(const Error& e, const std::string& what) const {
    throw std::runtime_error(path.string() + ": " + e.what() + " while " + what + "; the " +
                             std::to_string(position.rows()) + " frames written before are kept");
  }

  void write_walls(const std::vector<Wall>& wall_list) {
    const Group g = make_group(file, "walls");
    if (wall_list.empty()) return;
    std::vector<std::string> names, shapes;
    std::vector<double> point, normal, edge_a, edge_b, removed, radius, length;
    for (const Wall& w : wall_list) {
      names.push_back(w.name);
      shapes.push_back(wall_shape_name(w.shape));
      radius.push_back(w.radius);
      length.push_back(w.length);
      for (int k = 0; k < 3; ++k) {
        point.push_back(w.rest_point[k]);
        normal.push_back(w.normal[k]);
        edge_a.push_back(w.edge_a[k]);
        edge_b.push_back(w.edge_b[k]);
      }
      removed.push_back(w.removed_at);
    }
    string_list_attribute(g, "name", names);
    string_list_attribute(g, "shape", shapes);
    const hsize_t n = wall_list.size();
    fixed_dataset(g, "point", H5T_NATIVE_DOUBLE, {n, 3}, point.data());
    fixed_dataset(g, "normal", H5T_NATIVE_DOUBLE, {n, 3}, normal.data());
    fixed_dataset(g, "edge_a", H5T_NATIVE_DOUBLE, {n, 3}, edge_a.data());
    fixed_dataset(g, "edge_b", H5T_NATIVE_DOUBLE, {n, 3}, edge_b.data());
    fixed_dataset(g, "removed_at", H5T_NATIVE_DOUBLE, {n}, removed.data());
    // Discs and cylinders; 0 for planes and rectangles. A moving wall's point is where it starts:
    // its motion is in the scene (/parameters), so any frame's walls follow from the time.
    fixed_dataset(g, "radius", H5T_NATIVE_DOUBLE, {n}, radius.data());
    fixed_dataset(g, "length", H5T_NATIVE_DOUBLE, {n}, length.data());
  }

  void create(const Simulation& sim, const std::string& time_step_explanation) {
    file = File(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, latest_format_access()), "creating the file");

    {
      const Group h5md = make_group(file, "h5md");
      numeric_attribute<int>(h5md, "version", H5T_NATIVE_INT, {1, 1});
      const Group author = make_group(h5md, "author");
      string_attribute(author, "name", "sandpile user");
      const Group creator = make_group(h5md, "creator");
      string_attribute(creator, "name", "sandpile");
      string_attribute(creator, "version", "0.1.0");
    }
    {
      const Group particles = make_group(file, "particles");
      const Group all = make_group(particles, "all");
      const Group box = make_group(all, "box");
      numeric_attribute<int>(box, "dimension", H5T_NATIVE_INT, {3});
      string_list_attribute(box, "boundary", {"none", "none", "none"});
      const double nan = std::numeric_limits<double>::quiet_NaN();
      const std::int64_t no_id = -1;
      const hsize_t n = rows;
      position = TimeSeries(all, "position", H5T_NATIVE_DOUBLE, {n, 3}, &nan);
      velocity = TimeSeries(all, "velocity", H5T_NATIVE_DOUBLE, {n, 3}, &nan);
      angular_velocity = TimeSeries(all, "angular_velocity", H5T_NATIVE_DOUBLE, {n, 3}, &nan);
      force = TimeSeries(all, "force", H5T_NATIVE_DOUBLE, {n, 3}, &nan);
      torque = TimeSeries(all, "torque", H5T_NATIVE_DOUBLE, {n, 3}, &nan);
      radius = TimeSeries(all, "radius", H5T_NATIVE_DOUBLE, {n}, &nan);
      id = TimeSeries(all, "id", H5T_NATIVE_INT64, {n}, &no_id);
    }
    {
      const Group observables = make_group(file, "observables");
      kinetic = TimeSeries(observables, "kinetic_energy", H5T_NATIVE_DOUBLE, {}, nullptr);
      rotational = TimeSeries(observables, "rotational_kinetic_energy", H5T_NATIVE_DOUBLE, {}, nullptr);
      above_plate = TimeSeries(observables, "particles_above_plate", H5T_NATIVE_INT64, {}, nullptr);
      mean_speed = TimeSeries(observables, "mean_speed", H5T_NATIVE_DOUBLE, {}, nullptr);
      count = TimeSeries(observables, "particle_count", H5T_NATIVE_INT64, {}, nullptr);
    }
    {
      const Group group = make_group(file, "contacts");
      contact_step = Extendible(group, "step", H5T_NATIVE_INT64, {}, 256, nullptr);
      contact_time = Extendible(group, "time", H5T_NATIVE_DOUBLE, {}, 256, nullptr);
      if (contacts) {
        pairs.create(group, "particle_particle", true);
        walls.create(group, "particle_wall", false);
      }
    }
    write_walls(sim.walls());
    {
      const Group parameters = make_group(file, "parameters");
      string_attribute(parameters, "scene_toml", sim.scene().source_text);
      string_attribute(parameters, "scene_path", sim.scene().source_path);
      string_attribute(parameters, "effects", sim.effects().describe());
      string_attribute(parameters, "time_step_choice", time_step_explanation);
      numeric_attribute<double>(parameters, "time_step", H5T_NATIVE_DOUBLE, {sim.time_step()});
      if (const auto& fill = sim.scene().fill) {
        // The scene's d, that analysis gives bins and windows in: d50 with a size distribution.
        numeric_attribute<double>(parameters, "diameter", H5T_NATIVE_DOUBLE, {fill->diameter});
        if (fill->size_distribution) {
          string_attribute(parameters, "size_distribution", describe(*fill->size_distribution));
        }
      }
    }
    add_h5md_units(file);  // before SWMR: attributes cannot be added after it starts
    check(H5Fstart_swmr_write(file), "starting SWMR write");
  }

  void reopen(const SnapshotCounts& keep) {
    const Properties access = latest_format_access();
    hid_t id_or_error = H5Fopen(path.c_str(), H5F_ACC_RDWR, access);
    const bool killed = id_or_error < 0;
    if (killed) {
      // A killed writer leaves the file marked open for writing; a checkpoint vouches for its
      // frames, so clear the mark as h5clear -s would.
      H5Eclear2(H5E_DEFAULT);
      hbool_t clear = true;
      check(H5Pset(access, "clear_status_flags", &clear), "asking to clear the file's open-for-write mark");
      id_or_error = H5Fopen(path.c_str(), H5F_ACC_RDWR, access);
    }
    file = File(id_or_error, "opening the file to continue it");
    if (killed) {
      // Killed in the middle of a flush, a SWMR writer can leave the superblock's end of
      // allocation short of what its metadata already uses, and the next write then fails
      // ("addr overflow"). As h5clear --increment does: the end of allocation moved to the
      // larger of it and the file's end, plus h5clear's default margin of 1 MiB.
      check(H5Fincrement_filesize(file, hsize_t(1) << 20), "moving the end of allocation of a killed writer's file");
    }
    {
      const Group all = open_group(file, "particles/all");
      position = TimeSeries::reopen(all, "position", H5T_NATIVE_DOUBLE, keep.frames);
      velocity = TimeSeries::reopen(all, "velocity", H5T_NATIVE_DOUBLE, keep.frames);
      angular_velocity = TimeSeries::reopen(all, "angular_velocity", H5T_NATIVE_DOUBLE, keep.frames);
      force = TimeSeries::reopen(all, "force", H5T_NATIVE_DOUBLE, keep.frames);
      torque = TimeSeries::reopen(all, "torque", H5T_NATIVE_DOUBLE, keep.frames);
      radius = TimeSeries::reopen(all, "radius", H5T_NATIVE_DOUBLE, keep.frames);
      id = TimeSeries::reopen(all, "id", H5T_NATIVE_INT64, keep.frames);
      rows = id.value.row_shape().empty() ? 0 : id.value.row_shape()[0];
    }
    {
      const Group observables = open_group(file, "observables");
      kinetic = TimeSeries::reopen(observables, "kinetic_energy", H5T_NATIVE_DOUBLE, keep.observations);
      rotational = TimeSeries::reopen(observables, "rotational_kinetic_energy", H5T_NATIVE_DOUBLE, keep.observations);
      above_plate = TimeSeries::reopen(observables, "particles_above_plate", H5T_NATIVE_INT64, keep.observations);
      mean_speed = TimeSeries::reopen(observables, "mean_speed", H5T_NATIVE_DOUBLE, keep.observations);
      count = TimeSeries::reopen(observables, "particle_count", H5T_NATIVE_INT64, keep.observations);
    }
    {
      const Group group = open_group(file, "contacts");
      contact_step = Extendible::reopen(group, "step", H5T_NATIVE_INT64, keep.frames);
      contact_time = Extendible::reopen(group, "time", H5T_NATIVE_DOUBLE, keep.frames);
      if (contacts) {
        pairs.reopen(group, "particle_particle", true, keep.frames, keep.pair_rows);
        walls.reopen(group, "particle_wall", false, keep.frames, keep.wall_rows);
      }
    }
    check(H5Fflush(file, H5F_SCOPE_GLOBAL), "flushing the truncated file");
    check(H5Fstart_swmr_write(file), "starting SWMR write");
  }

  void append_contacts(const Simulation& sim, const ContactList& list, ContactDatasets& d, bool pair) {
    const ParticleArrays& p = sim.particles();
    std::vector<std::int64_t> a, b;
    std::vector<double> fn, ft, ra, rb, resistance, overlap, point;
    auto push3 = [](std::vector<double>& out, const Vec3& value) { out.insert(out.end(), value.data(), value.data() + 3); };
    for (std::size_t c = 0; c < list.size(); ++c) {
      if (list.overlap[c] <= 0.0) continue;
      const std::uint32_t i = list.particle[c];
      a.push_back(p.id[i]);
      push3(fn, list.normal_force[c]);
      push3(ft, list.tangential_force[c]);
      // The EPSD spring's torque is its own vector; the constant torque opposes each body's spin.
      const bool spring = !list.rolling_torque.empty();
      push3(ra, spring ? list.rolling_torque[c] : rolling_torque(p.angular_velocity[i], list.rolling_resistance[c]));
      resistance.push_back(list.rolling_resistance[c]);
      overlap.push_back(list.overlap[c]);
      if (pair) {
        const std::uint32_t j = list.other[c];
        b.push_back(p.id[j]);
        push3(rb, spring ? Vec3(-list.rolling_torque[c])
                         : rolling_torque(p.angular_velocity[j], list.rolling_resistance[c]));
        const Vec3 n = (p.position[j] - p.position[i]).normalized();
        push3(point, p.position[i] + (p.radius[i] - 0.5 * list.overlap[c]) * n);
      } else {
        b.push_back(list.other[c]);
        const auto touch = closest_point(sim.walls()[list.other[c]], p.position[i], false);
        push3(point, touch ? touch->point : p.position[i]);
      }
    }
    const std::int64_t first = std::int64_t(d.id_a.rows()), count = std::int64_t(a.size());
    d.first.append(&first, 1);
    d.count.append(&count, 1);
    d.id_a.append(a.data(), a.size());
    d.id_b.append(b.data(), b.size());
    d.normal_force.append(fn.data(), a.size());
    d.tangential_force.append(ft.data(), a.size());
    d.rolling_a.append(ra.data(), a.size());
    if (pair) d.rolling_b.append(rb.data(), a.size());
    d.rolling_resistance.append(resistance.data(), a.size());
    d.overlap.append(overlap.data(), a.size());
    d.contact_point.append(point.data(), a.size());
  }
};

SnapshotWriter::SnapshotWriter(const std::filesystem::path& path, const Simulation& sim,
                               const std::string& time_step_explanation, bool write_contacts)
    : impl_(std::make_unique<Impl>()) {
  silence_error_printing();
  Impl& m = *impl_;
  m.path = path;
  m.rows = sim.id_count();  // the stream's spheres to come have their rows already
  m.contacts = write_contacts;
  try {
    m.create(sim, time_step_explanation);
  } catch (const Error& e) {
    throw std::runtime_error(path.string() + ": cannot create the snapshot file: " + e.what());
  }
}

SnapshotWriter::SnapshotWriter(const std::filesystem::path& path, const SnapshotCounts& keep, bool write_contacts)
    : impl_(std::make_unique<Impl>()) {
  silence_error_printing();
  Impl& m = *impl_;
  m.path = path;
  m.contacts = write_contacts;
  try {
    m.reopen(keep);
  } catch (const Error& e) {
    throw std::runtime_error(path.string() + ": cannot continue the snapshot file: " + e.what());
  }
}

SnapshotWriter::~SnapshotWriter() = default;

std::size_t SnapshotWriter::frames() const { return impl_->position.rows(); }

SnapshotCounts SnapshotWriter::counts() const {
  const Impl& m = *impl_;
  return SnapshotCounts{m.position.rows(), m.kinetic.rows(), m.contacts ? m.pairs.id_a.rows() : 0,
                        m.contacts ? m.walls.id_a.rows() : 0};
}

void SnapshotWriter::close() {
  Impl& m = *impl_;
  if (!m.file.valid()) return;
  m.close_datasets();
  try {
    m.file.close("closing the file");
  } catch (const Error& e) {
    m.fail(e, "closing the file");
  }
}

void SnapshotWriter::write_frame(const Simulation& sim) {
  Impl& m = *impl_;
  const ParticleArrays& p = sim.particles();
  const std::int64_t step = std::int64_t(sim.step());
  const double time = sim.time();
  const double nan = std::numeric_limits<double>::quiet_NaN();

  std::vector<double> x(3 * m.rows, nan), v(3 * m.rows, nan), w(3 * m.rows, nan),
      f(3 * m.rows, nan), t(3 * m.rows, nan), r(m.rows, nan);
  std::vector<std::int64_t> ids(m.rows, -1);
  for (std::size_t i = 0; i < p.size(); ++i) {
    const std::size_t row = p.id[i];
    if (row >= m.rows) {
      throw std::runtime_error(m.path.string() + ": particle id " + std::to_string(row) + " has no row in the file's " +
                               std::to_string(m.rows) + " (it belongs to another run)");
    }
    for (int k = 0; k < 3; ++k) {
      x[3 * row + k] = p.position[i][k];
      v[3 * row + k] = p.velocity[i][k];
      w[3 * row + k] = p.angular_velocity[i][k];
      f[3 * row + k] = p.force[i][k];
      t[3 * row + k] = p.torque[i][k];
    }
    r[row] = p.radius[i];
    ids[row] = p.id[i];
  }
  const std::string what = "writing frame " + std::to_string(m.position.rows()) + " (t = " + std::to_string(time) + " s)";
  try {
    // Contacts and the other series first, positions last: a frame counts once its positions are in.
    m.contact_step.append(&step, 1);
    m.contact_time.append(&time, 1);
    if (m.contacts) {
      m.append_contacts(sim, sim.pair_contacts(), m.pairs, true);
      m.append_contacts(sim, sim.wall_contacts(), m.walls, false);
    }
    m.velocity.append(step, time, v.data());
    m.angular_velocity.append(step, time, w.data());
    m.force.append(step, time, f.data());
    m.torque.append(step, time, t.data());
    m.radius.append(step, time, r.data());
    m.id.append(step, time, ids.data());
    m.position.append(step, time, x.data());
    check(H5Fflush(m.file, H5F_SCOPE_GLOBAL), "flushing a frame");
  } catch (const Error& e) {
    m.fail(e, what);
  }
}

void SnapshotWriter::write_observables(const Simulation& sim, const Observables& o) {
  Impl& m = *impl_;
  const std::int64_t step = std::int64_t(sim.step());
  const double time = sim.time();
  const double kinetic = o.kinetic_energy(), rotational = o.rotational_energy, mean = o.mean_speed;
  const std::int64_t above = std::int64_t(o.particles_above_plate), count = std::int64_t(o.particle_count);
  try {
    m.kinetic.append(step, time, &kinetic);
    m.rotational.append(step, time, &rotational);
    m.above_plate.append(step, time, &above);
    m.mean_speed.append(step, time, &mean);
    m.count.append(step, time, &count);
    check(H5Fflush(m.file, H5F_SCOPE_GLOBAL), "flushing observables");
  } catch (const Error& e) {
    m.fail(e, "writing observables at t = " + std::to_string(time) + " s");
  }
}

}  // namespace sandpile
