#pragma once
// Small wrappers over HDF5's C API for the snapshot and checkpoint writers: groups, attributes,
// and datasets that grow along their first dimension (H5MD time series). Every dataset is chunked
// with HDF5's Fletcher32 checksum, so a damaged file is detected on reading, never used. Included
// only by the writers' .cpp files, so HDF5's headers stay out of the rest of the simulator.
#include <algorithm>
#include <cstdint>
#include <string>
#include <vector>

#include "sim/io/hdf5_handle.hpp"

namespace sandpile::hdf5 {

inline Group make_group(hid_t parent, const std::string& name) {
  return Group(H5Gcreate2(parent, name.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), "creating group " + name);
}
inline Group open_group(hid_t parent, const std::string& name) {
  return Group(H5Gopen2(parent, name.c_str(), H5P_DEFAULT), "opening group " + name);
}

inline void string_attribute(hid_t object, const std::string& name, const std::string& value) {
  Type type(H5Tcopy(H5T_C_S1), "copying a string type");
  check(H5Tset_size(type, std::max<std::size_t>(value.size(), 1)), "sizing attribute " + name);
  check(H5Tset_strpad(type, H5T_STR_NULLPAD), "padding attribute " + name);
  Space space(H5Screate(H5S_SCALAR), "a scalar dataspace");
  Attribute attribute(H5Acreate2(object, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT),
                      "creating attribute " + name);
  check(H5Awrite(attribute, type, value.empty() ? "" : value.c_str()), "writing attribute " + name);
}

template <class T>
void numeric_attribute(hid_t object, const std::string& name, hid_t type, const std::vector<T>& values) {
  const hsize_t n = values.size();
  Space space(n == 1 ? H5Screate(H5S_SCALAR) : H5Screate_simple(1, &n, nullptr), "an attribute dataspace");
  Attribute attribute(H5Acreate2(object, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT),
                      "creating attribute " + name);
  check(H5Awrite(attribute, type, values.data()), "writing attribute " + name);
}

inline void string_list_attribute(hid_t object, const std::string& name, const std::vector<std::string>& values) {
  std::size_t width = 1;
  for (const auto& v : values) width = std::max(width, v.size());
  std::vector<char> packed(width * values.size(), '\0');
  for (std::size_t k = 0; k < values.size(); ++k) values[k].copy(&packed[k * width], width);
  Type type(H5Tcopy(H5T_C_S1), "copying a string type");
  check(H5Tset_size(type, width), "sizing attribute " + name);
  check(H5Tset_strpad(type, H5T_STR_NULLPAD), "padding attribute " + name);
  const hsize_t n = values.size();
  Space space(H5Screate_simple(1, &n, nullptr), "an attribute dataspace");
  Attribute attribute(H5Acreate2(object, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT),
                      "creating attribute " + name);
  check(H5Awrite(attribute, type, packed.data()), "writing attribute " + name);
}

// Chunked, checksummed dataset-creation properties.
inline Properties checksummed_chunks(const std::vector<hsize_t>& chunk) {
  Properties properties(H5Pcreate(H5P_DATASET_CREATE), "dataset properties");
  check(H5Pset_chunk(properties, int(chunk.size()), chunk.data()), "setting a chunk size");
  check(H5Pset_fletcher32(properties), "enabling the Fletcher32 checksum");
  return properties;
}

// A fixed-size dataset written once (walls, checkpoint arrays). An empty one has no chunks.
inline void fixed_dataset(hid_t parent, const std::string& name, hid_t type, const std::vector<hsize_t>& dims,
                          const void* data) {
  Space space(H5Screate_simple(int(dims.size()), dims.data(), nullptr), "dataspace of " + name);
  hsize_t values = 1;
  for (hsize_t d : dims) values *= d;
  std::vector<hsize_t> chunk = dims;
  for (hsize_t& c : chunk) c = std::max<hsize_t>(c, 1);
  Properties properties = values > 0 ? checksummed_chunks(chunk) : Properties(H5Pcreate(H5P_DATASET_CREATE), "dataset properties");
  Dataset set(H5Dcreate2(parent, name.c_str(), type, space, H5P_DEFAULT, properties, H5P_DEFAULT), "creating dataset " + name);
  if (values > 0) check(H5Dwrite(set, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data), "writing dataset " + name);
}

// A dataset that grows along its first dimension: each append adds `rows` rows of `row_shape`.
class Extendible {
 public:
  Extendible() = default;
  Extendible(hid_t parent, const std::string& name, hid_t type, std::vector<hsize_t> row_shape,
             hsize_t chunk_rows, const void* fill_value)
      : name_(name), type_(type), row_shape_(std::move(row_shape)) {
    std::vector<hsize_t> dims{0}, max_dims{H5S_UNLIMITED}, chunk{chunk_rows};
    for (hsize_t d : row_shape_) {
      dims.push_back(d);
      max_dims.push_back(d);
      chunk.push_back(d);
    }
    Space space(H5Screate_simple(int(dims.size()), dims.data(), max_dims.data()), "dataspace of " + name);
    Properties properties = checksummed_chunks(chunk);
    if (fill_value) check(H5Pset_fill_value(properties, type, fill_value), "setting the fill value of " + name);
    dataset_ = Dataset(H5Dcreate2(parent, name.c_str(), type, space, H5P_DEFAULT, properties, H5P_DEFAULT),
                       "creating dataset " + name);
  }
  // An existing dataset, cut back to its first `keep_rows` rows (what a checkpoint vouches for).
  static Extendible reopen(hid_t parent, const std::string& name, hid_t type, hsize_t keep_rows) {
    Extendible e;
    e.name_ = name;
    e.type_ = type;
    e.dataset_ = Dataset(H5Dopen2(parent, name.c_str(), H5P_DEFAULT), "opening dataset " + name);
    Space space(H5Dget_space(e.dataset_), "dataspace of " + name);
    const int rank = H5Sget_simple_extent_ndims(space);
    if (rank < 1) throw error_for("reading the shape of " + name);
    std::vector<hsize_t> dims(rank);
    check(H5Sget_simple_extent_dims(space, dims.data(), nullptr), "reading the shape of " + name);
    if (dims[0] < keep_rows) {
      throw Error(name + " has " + std::to_string(dims[0]) + " rows, fewer than the checkpoint's " +
                      std::to_string(keep_rows), false, true);
    }
    e.row_shape_.assign(dims.begin() + 1, dims.end());
    dims[0] = keep_rows;
    check(H5Dset_extent(e.dataset_, dims.data()), "truncating " + name);
    e.rows_ = keep_rows;
    return e;
  }
  void append(const void* data, hsize_t rows) {
    if (rows == 0) return;
    std::vector<hsize_t> size{rows_ + rows}, start{rows_}, count{rows};
    for (hsize_t d : row_shape_) {
      size.push_back(d);
      start.push_back(0);
      count.push_back(d);
    }
    check(H5Dset_extent(dataset_, size.data()), "extending " + name_);
    Space file_space(H5Dget_space(dataset_), "dataspace of " + name_);
    check(H5Sselect_hyperslab(file_space, H5S_SELECT_SET, start.data(), nullptr, count.data(), nullptr),
          "selecting rows of " + name_);
    Space memory_space(H5Screate_simple(int(count.size()), count.data(), nullptr), "memory dataspace");
    check(H5Dwrite(dataset_, type_, memory_space, file_space, H5P_DEFAULT, data), "writing " + name_);
    rows_ += rows;
  }
  hsize_t rows() const { return rows_; }
  const std::vector<hsize_t>& row_shape() const { return row_shape_; }
  void close() { dataset_.reset(); }

 private:
  std::string name_;
  Dataset dataset_;
  hid_t type_ = -1;  // a predefined type: not owned
  std::vector<hsize_t> row_shape_;
  hsize_t rows_ = 0;
};

// An H5MD time-dependent element: {step, time, value}.
struct TimeSeries {
  Extendible step, time, value;
  TimeSeries() = default;
  TimeSeries(hid_t parent, const std::string& name, hid_t type, std::vector<hsize_t> row_shape,
             const void* fill_value) {
    const Group group = make_group(parent, name);
    step = Extendible(group, "step", H5T_NATIVE_INT64, {}, 256, nullptr);
    time = Extendible(group, "time", H5T_NATIVE_DOUBLE, {}, 256, nullptr);
    value = Extendible(group, "value", type, std::move(row_shape), 1, fill_value);
  }
  // An existing element cut back to `keep_rows` samples.
  static TimeSeries reopen(hid_t parent, const std::string& name, hid_t type, hsize_t keep_rows) {
    const Group group = open_group(parent, name);
    TimeSeries t;
    t.step = Extendible::reopen(group, "step", H5T_NATIVE_INT64, keep_rows);
    t.time = Extendible::reopen(group, "time", H5T_NATIVE_DOUBLE, keep_rows);
    t.value = Extendible::reopen(group, "value", type, keep_rows);
    return t;
  }
  void append(std::int64_t s, double t, const void* data) {
    step.append(&s, 1);
    time.append(&t, 1);
    value.append(data, 1);
  }
  hsize_t rows() const { return value.rows(); }
  void close() {
    step.close();
    time.close();
    value.close();
  }
};

}  // namespace sandpile::hdf5
