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
#include "sim/simulation.hpp"

namespace sandpile {
namespace {

using namespace hdf5;

struct ContactDatasets {
  Extendible first, count, id_a, id_b, normal_force, tangential_force, rolling_a, rolling_b,
      rolling_resistance, overlap, contact_point;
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

}  // namespace

struct SnapshotWriter::Impl {
  hid_t file = -1;
  std::size_t rows = 0;  // one row per initial particle id
  bool contacts = true;
  std::size_t frames = 0;
  TimeSeries position, velocity, angular_velocity, force, torque, radius, id;
  TimeSeries kinetic, rotational, above_plate, mean_speed, count;
  Extendible contact_step, contact_time;
  ContactDatasets pairs, walls;

  ~Impl() {
    for (TimeSeries* t : {&position, &velocity, &angular_velocity, &force, &torque, &radius, &id,
                          &kinetic, &rotational, &above_plate, &mean_speed, &count}) {
      t->close();
    }
    contact_step.close();
    contact_time.close();
    pairs.close();
    walls.close();
    if (file >= 0) H5Fclose(file);
  }

  void create_contact_group(hid_t parent, const std::string& name, ContactDatasets& d, bool pair) {
    const hid_t g = make_group(parent, name);
    d.first = Extendible(g, "first", H5T_NATIVE_INT64, {}, 256, nullptr);
    d.count = Extendible(g, "count", H5T_NATIVE_INT64, {}, 256, nullptr);
    d.id_a = Extendible(g, pair ? "id_a" : "id", H5T_NATIVE_INT64, {}, 4096, nullptr);
    d.id_b = Extendible(g, pair ? "id_b" : "wall", H5T_NATIVE_INT64, {}, 4096, nullptr);
    d.normal_force = Extendible(g, "normal_force", H5T_NATIVE_DOUBLE, {3}, 4096, nullptr);
    d.tangential_force = Extendible(g, "tangential_force", H5T_NATIVE_DOUBLE, {3}, 4096, nullptr);
    d.rolling_a = Extendible(g, pair ? "rolling_torque_a" : "rolling_torque", H5T_NATIVE_DOUBLE, {3}, 4096, nullptr);
    if (pair) d.rolling_b = Extendible(g, "rolling_torque_b", H5T_NATIVE_DOUBLE, {3}, 4096, nullptr);
    d.rolling_resistance = Extendible(g, "rolling_resistance", H5T_NATIVE_DOUBLE, {}, 4096, nullptr);
    d.overlap = Extendible(g, "overlap", H5T_NATIVE_DOUBLE, {}, 4096, nullptr);
    d.contact_point = Extendible(g, "contact_point", H5T_NATIVE_DOUBLE, {3}, 4096, nullptr);
    string_attribute(g, "description",
                     pair ? "touching particle pairs per frame: rows first[k] .. first[k]+count[k]-1 "
                            "belong to frame k; forces are those on particle id_a"
                          : "touching particle-wall contacts per frame: rows first[k] .. "
                            "first[k]+count[k]-1 belong to frame k; forces are those on the particle");
    H5Gclose(g);
  }

  void write_walls(const std::vector<Wall>& wall_list) {
    const hid_t g = make_group(file, "walls");
    std::vector<std::string> names, shapes;
    std::vector<double> point, normal, edge_a, edge_b, removed;
    for (const Wall& w : wall_list) {
      names.push_back(w.name);
      shapes.push_back(w.shape == WallShape::plane ? "plane" : "rectangle");
      for (int k = 0; k < 3; ++k) {
        point.push_back(w.point[k]);
        normal.push_back(w.normal[k]);
        edge_a.push_back(w.edge_a[k]);
        edge_b.push_back(w.edge_b[k]);
      }
      removed.push_back(w.removed_at);
    }
    if (!wall_list.empty()) {
      string_list_attribute(g, "name", names);
      string_list_attribute(g, "shape", shapes);
      auto vectors = [&](const std::string& name, const std::vector<double>& data) {
        const hsize_t dims[2] = {wall_list.size(), 3};
        const hid_t space = H5Screate_simple(2, dims, nullptr);
        const hid_t set = H5Dcreate2(g, name.c_str(), H5T_NATIVE_DOUBLE, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
        check(H5Dwrite(set, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, data.data()), "writing walls");
        H5Dclose(set);
        H5Sclose(space);
      };
      vectors("point", point);
      vectors("normal", normal);
      vectors("edge_a", edge_a);
      vectors("edge_b", edge_b);
      const hsize_t n = wall_list.size();
      const hid_t space = H5Screate_simple(1, &n, nullptr);
      const hid_t set = H5Dcreate2(g, "removed_at", H5T_NATIVE_DOUBLE, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
      check(H5Dwrite(set, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, removed.data()), "writing walls");
      H5Dclose(set);
      H5Sclose(space);
    }
    H5Gclose(g);
  }
};

SnapshotWriter::SnapshotWriter(const std::filesystem::path& path, const Simulation& sim,
                               const std::string& time_step_explanation, bool write_contacts)
    : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.rows = sim.initial_count();
  m.contacts = write_contacts;
  // SWMR needs the latest file format (HDF5 >= 1.10).
  const hid_t access = H5Pcreate(H5P_FILE_ACCESS);
  H5Pset_libver_bounds(access, H5F_LIBVER_LATEST, H5F_LIBVER_LATEST);
  m.file = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, access);
  H5Pclose(access);
  if (m.file < 0) throw std::runtime_error(path.string() + ": cannot create the snapshot file");

  const hid_t h5md = make_group(m.file, "h5md");
  numeric_attribute<int>(h5md, "version", H5T_NATIVE_INT, {1, 1});
  const hid_t author = make_group(h5md, "author");
  string_attribute(author, "name", "sandpile user");
  H5Gclose(author);
  const hid_t creator = make_group(h5md, "creator");
  string_attribute(creator, "name", "sandpile");
  string_attribute(creator, "version", "0.1.0");
  H5Gclose(creator);
  H5Gclose(h5md);

  const hid_t particles = make_group(m.file, "particles");
  const hid_t all = make_group(particles, "all");
  const hid_t box = make_group(all, "box");
  numeric_attribute<int>(box, "dimension", H5T_NATIVE_INT, {3});
  string_list_attribute(box, "boundary", {"none", "none", "none"});
  H5Gclose(box);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::int64_t no_id = -1;
  const hsize_t n = m.rows;
  m.position = TimeSeries(all, "position", H5T_NATIVE_DOUBLE, {n, 3}, &nan);
  m.velocity = TimeSeries(all, "velocity", H5T_NATIVE_DOUBLE, {n, 3}, &nan);
  m.angular_velocity = TimeSeries(all, "angular_velocity", H5T_NATIVE_DOUBLE, {n, 3}, &nan);
  m.force = TimeSeries(all, "force", H5T_NATIVE_DOUBLE, {n, 3}, &nan);
  m.torque = TimeSeries(all, "torque", H5T_NATIVE_DOUBLE, {n, 3}, &nan);
  m.radius = TimeSeries(all, "radius", H5T_NATIVE_DOUBLE, {n}, &nan);
  m.id = TimeSeries(all, "id", H5T_NATIVE_INT64, {n}, &no_id);
  H5Gclose(all);
  H5Gclose(particles);

  const hid_t observables = make_group(m.file, "observables");
  m.kinetic = TimeSeries(observables, "kinetic_energy", H5T_NATIVE_DOUBLE, {}, nullptr);
  m.rotational = TimeSeries(observables, "rotational_kinetic_energy", H5T_NATIVE_DOUBLE, {}, nullptr);
  m.above_plate = TimeSeries(observables, "particles_above_plate", H5T_NATIVE_INT64, {}, nullptr);
  m.mean_speed = TimeSeries(observables, "mean_speed", H5T_NATIVE_DOUBLE, {}, nullptr);
  m.count = TimeSeries(observables, "particle_count", H5T_NATIVE_INT64, {}, nullptr);
  H5Gclose(observables);

  const hid_t contacts = make_group(m.file, "contacts");
  m.contact_step = Extendible(contacts, "step", H5T_NATIVE_INT64, {}, 256, nullptr);
  m.contact_time = Extendible(contacts, "time", H5T_NATIVE_DOUBLE, {}, 256, nullptr);
  if (write_contacts) {
    m.create_contact_group(contacts, "particle_particle", m.pairs, true);
    m.create_contact_group(contacts, "particle_wall", m.walls, false);
  }
  H5Gclose(contacts);
  m.write_walls(sim.walls());

  const hid_t parameters = make_group(m.file, "parameters");
  string_attribute(parameters, "scene_toml", sim.scene().source_text);
  string_attribute(parameters, "scene_path", sim.scene().source_path);
  string_attribute(parameters, "effects", sim.effects().describe());
  string_attribute(parameters, "time_step_choice", time_step_explanation);
  numeric_attribute<double>(parameters, "time_step", H5T_NATIVE_DOUBLE, {sim.time_step()});
  H5Gclose(parameters);

  add_h5md_units(m.file);  // before SWMR: attributes cannot be added after it starts
  check(H5Fstart_swmr_write(m.file), "starting SWMR write");
}

SnapshotWriter::~SnapshotWriter() = default;

std::size_t SnapshotWriter::frames() const { return impl_->frames; }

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
  m.position.append(step, time, x.data());
  m.velocity.append(step, time, v.data());
  m.angular_velocity.append(step, time, w.data());
  m.force.append(step, time, f.data());
  m.torque.append(step, time, t.data());
  m.radius.append(step, time, r.data());
  m.id.append(step, time, ids.data());

  m.contact_step.append(&step, 1);
  m.contact_time.append(&time, 1);
  if (m.contacts) {
    auto write = [&](const ContactList& list, ContactDatasets& d, bool pair) {
      std::vector<std::int64_t> a, b;
      std::vector<double> fn, ft, ra, rb, resistance, overlap, point;
      auto push3 = [](std::vector<double>& out, const Vec3& value) {
        out.insert(out.end(), value.data(), value.data() + 3);
      };
      for (std::size_t c = 0; c < list.size(); ++c) {
        if (list.overlap[c] <= 0.0) continue;
        const std::uint32_t i = list.particle[c];
        a.push_back(p.id[i]);
        push3(fn, list.normal_force[c]);
        push3(ft, list.tangential_force[c]);
        push3(ra, rolling_torque(p.angular_velocity[i], list.rolling_resistance[c]));
        resistance.push_back(list.rolling_resistance[c]);
        overlap.push_back(list.overlap[c]);
        if (pair) {
          const std::uint32_t j = list.other[c];
          b.push_back(p.id[j]);
          push3(rb, rolling_torque(p.angular_velocity[j], list.rolling_resistance[c]));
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
    };
    write(sim.pair_contacts(), m.pairs, true);
    write(sim.wall_contacts(), m.walls, false);
  }
  ++m.frames;
  check(H5Fflush(m.file, H5F_SCOPE_GLOBAL), "flushing a frame");
}

void SnapshotWriter::write_observables(const Simulation& sim, const Observables& o) {
  Impl& m = *impl_;
  const std::int64_t step = std::int64_t(sim.step());
  const double time = sim.time();
  const double kinetic = o.kinetic_energy(), rotational = o.rotational_energy, mean = o.mean_speed;
  const std::int64_t above = std::int64_t(o.particles_above_plate), count = std::int64_t(o.particle_count);
  m.kinetic.append(step, time, &kinetic);
  m.rotational.append(step, time, &rotational);
  m.above_plate.append(step, time, &above);
  m.mean_speed.append(step, time, &mean);
  m.count.append(step, time, &count);
  check(H5Fflush(m.file, H5F_SCOPE_GLOBAL), "flushing observables");
}

}  // namespace sandpile
