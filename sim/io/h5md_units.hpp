#pragma once
// H5MD `unit` attributes (https://nongnu.org/h5md/modules/units.html) on every dataset of run.h5
// that has a physical dimension: SI strings ("m", "m s-1", "N", "N m", "J", "s"), so third-party
// H5MD readers know what the numbers are. Dimensionless data (ids, counts, steps) carry none.
// Included only by snapshot_writer.cpp, which calls add_h5md_units() once, before SWMR writing.
#include <hdf5.h>

#include <string>
#include <utility>
#include <vector>

#include "sim/io/hdf5_output.hpp"

namespace sandpile::hdf5 {

inline void add_h5md_units(hid_t file) {
  const std::vector<std::pair<std::string, std::string>> units{
      {"particles/all/position/value", "m"},          {"particles/all/velocity/value", "m s-1"},
      {"particles/all/angular_velocity/value", "rad s-1"}, {"particles/all/force/value", "N"},
      {"particles/all/torque/value", "N m"},          {"particles/all/radius/value", "m"},
      {"observables/kinetic_energy/value", "J"},      {"observables/rotational_kinetic_energy/value", "J"},
      {"observables/mean_speed/value", "m s-1"},      {"contacts/time", "s"},
      {"contacts/particle_particle/normal_force", "N"}, {"contacts/particle_particle/tangential_force", "N"},
      {"contacts/particle_particle/rolling_torque_a", "N m"}, {"contacts/particle_particle/rolling_torque_b", "N m"},
      {"contacts/particle_particle/rolling_resistance", "N m"}, {"contacts/particle_particle/overlap", "m"},
      {"contacts/particle_particle/contact_point", "m"}, {"contacts/particle_wall/normal_force", "N"},
      {"contacts/particle_wall/tangential_force", "N"}, {"contacts/particle_wall/rolling_torque", "N m"},
      {"contacts/particle_wall/rolling_resistance", "N m"}, {"contacts/particle_wall/overlap", "m"},
      {"contacts/particle_wall/contact_point", "m"},   {"walls/point", "m"},
      {"walls/edge_a", "m"},                            {"walls/edge_b", "m"},
      {"walls/removed_at", "s"},                         {"walls/radius", "m"},
      {"walls/length", "m"}};
  // Variable-length UTF-8, as h5py writes strings: readers get "m", not the bytes b"m" that a
  // fixed-length attribute reads as (MDAnalysis compares with str and would not recognise it).
  const Type type(H5Tcopy(H5T_C_S1), "copying the string type");
  check(H5Tset_size(type, H5T_VARIABLE), "making the unit type variable-length");
  check(H5Tset_cset(type, H5T_CSET_UTF8), "making the unit type UTF-8");
  const Space space(H5Screate(H5S_SCALAR), "creating a scalar dataspace");
  auto label = [&](const std::string& path, const std::string& unit) {
    // Checked level by level: H5Lexists fails (loudly) on a path whose parent is missing, as
    // contacts/particle_particle is when contacts are not written.
    for (std::size_t slash = path.find('/'); ; slash = path.find('/', slash + 1)) {
      const std::string prefix = path.substr(0, slash);
      if (!check_tri(H5Lexists(file, prefix.c_str(), H5P_DEFAULT), "looking for " + prefix)) return;
      if (slash == std::string::npos) break;
    }
    const Dataset set(H5Dopen2(file, path.c_str(), H5P_DEFAULT), "opening " + path);
    const Attribute attribute(H5Acreate2(set, "unit", type, space, H5P_DEFAULT, H5P_DEFAULT), "unit of " + path);
    const char* text = unit.c_str();
    check(H5Awrite(attribute, type, &text), "writing the unit of " + path);
  };
  for (const auto& [path, unit] : units) label(path, unit);
  // Every time series' time axis is in seconds.
  for (const char* group : {"particles/all/position", "particles/all/velocity", "particles/all/angular_velocity",
                            "particles/all/force", "particles/all/torque", "particles/all/radius", "particles/all/id",
                            "observables/kinetic_energy", "observables/rotational_kinetic_energy",
                            "observables/mean_speed", "observables/particles_above_plate", "observables/particle_count"}) {
    label(std::string(group) + "/time", "s");
  }
}

}  // namespace sandpile::hdf5
