#pragma once
// Small wrappers over HDF5's C API for the snapshot writer: groups, attributes, and datasets that
// grow along their first dimension (H5MD time series). Included only by snapshot_writer.cpp, so
// HDF5's headers stay out of the rest of the simulator.
#include <hdf5.h>

#include <algorithm>
#include <stdexcept>
#include <string>
#include <vector>

namespace sandpile::hdf5 {


inline void check(herr_t status, const std::string& what) {
  if (status < 0) throw std::runtime_error("HDF5: " + what + " failed");
}
inline hid_t checked(hid_t id, const std::string& what) {
  if (id < 0) throw std::runtime_error("HDF5: " + what + " failed");
  return id;
}

inline hid_t make_group(hid_t parent, const std::string& name) {
  return checked(H5Gcreate2(parent, name.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                 "creating group " + name);
}

inline void string_attribute(hid_t object, const std::string& name, const std::string& value) {
  const hid_t type = H5Tcopy(H5T_C_S1);
  H5Tset_size(type, std::max<std::size_t>(value.size(), 1));
  H5Tset_strpad(type, H5T_STR_NULLPAD);
  const hid_t space = H5Screate(H5S_SCALAR);
  const hid_t attribute = checked(H5Acreate2(object, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT),
                                  "creating attribute " + name);
  check(H5Awrite(attribute, type, value.empty() ? "" : value.c_str()), "writing attribute " + name);
  H5Aclose(attribute);
  H5Sclose(space);
  H5Tclose(type);
}

template <class T>
void numeric_attribute(hid_t object, const std::string& name, hid_t type, const std::vector<T>& values) {
  const hsize_t n = values.size();
  const hid_t space = n == 1 ? H5Screate(H5S_SCALAR) : H5Screate_simple(1, &n, nullptr);
  const hid_t attribute = checked(H5Acreate2(object, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT),
                                  "creating attribute " + name);
  check(H5Awrite(attribute, type, values.data()), "writing attribute " + name);
  H5Aclose(attribute);
  H5Sclose(space);
}

inline void string_list_attribute(hid_t object, const std::string& name, const std::vector<std::string>& values) {
  std::size_t width = 1;
  for (const auto& v : values) width = std::max(width, v.size());
  std::vector<char> packed(width * values.size(), '\0');
  for (std::size_t k = 0; k < values.size(); ++k) values[k].copy(&packed[k * width], width);
  const hid_t type = H5Tcopy(H5T_C_S1);
  H5Tset_size(type, width);
  H5Tset_strpad(type, H5T_STR_NULLPAD);
  const hsize_t n = values.size();
  const hid_t space = H5Screate_simple(1, &n, nullptr);
  const hid_t attribute = H5Acreate2(object, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT);
  check(H5Awrite(attribute, type, packed.data()), "writing attribute " + name);
  H5Aclose(attribute);
  H5Sclose(space);
  H5Tclose(type);
}

// A dataset that grows along its first dimension: each append adds `rows` rows of `row_shape`.
class Extendible {
 public:
  Extendible() = default;
  Extendible(hid_t parent, const std::string& name, hid_t type, std::vector<hsize_t> row_shape,
             hsize_t chunk_rows, const void* fill_value)
      : type_(type), row_shape_(std::move(row_shape)) {
    std::vector<hsize_t> dims{0}, max_dims{H5S_UNLIMITED}, chunk{chunk_rows};
    for (hsize_t d : row_shape_) {
      dims.push_back(d);
      max_dims.push_back(d);
      chunk.push_back(d);
    }
    const hid_t space = H5Screate_simple(int(dims.size()), dims.data(), max_dims.data());
    const hid_t properties = H5Pcreate(H5P_DATASET_CREATE);
    H5Pset_chunk(properties, int(chunk.size()), chunk.data());
    if (fill_value) H5Pset_fill_value(properties, type, fill_value);
    dataset_ = checked(H5Dcreate2(parent, name.c_str(), type, space, H5P_DEFAULT, properties, H5P_DEFAULT),
                       "creating dataset " + name);
    H5Pclose(properties);
    H5Sclose(space);
  }
  void append(const void* data, hsize_t rows) {
    if (rows == 0) return;
    std::vector<hsize_t> size{rows_ + rows}, start{rows_}, count{rows};
    for (hsize_t d : row_shape_) {
      size.push_back(d);
      start.push_back(0);
      count.push_back(d);
    }
    check(H5Dset_extent(dataset_, size.data()), "extending a dataset");
    const hid_t file_space = H5Dget_space(dataset_);
    H5Sselect_hyperslab(file_space, H5S_SELECT_SET, start.data(), nullptr, count.data(), nullptr);
    const hid_t memory_space = H5Screate_simple(int(count.size()), count.data(), nullptr);
    check(H5Dwrite(dataset_, type_, memory_space, file_space, H5P_DEFAULT, data), "writing a dataset");
    H5Sclose(memory_space);
    H5Sclose(file_space);
    rows_ += rows;
  }
  hid_t id() const { return dataset_; }
  hsize_t rows() const { return rows_; }
  void close() {
    if (dataset_ >= 0) H5Dclose(dataset_);
    dataset_ = -1;
  }

 private:
  hid_t dataset_ = -1, type_ = -1;
  std::vector<hsize_t> row_shape_;
  hsize_t rows_ = 0;
};

// An H5MD time-dependent element: {step, time, value}.
struct TimeSeries {
  Extendible step, time, value;
  TimeSeries() = default;
  TimeSeries(hid_t parent, const std::string& name, hid_t type, std::vector<hsize_t> row_shape,
             const void* fill_value) {
    const hid_t group = make_group(parent, name);
    step = Extendible(group, "step", H5T_NATIVE_INT64, {}, 256, nullptr);
    time = Extendible(group, "time", H5T_NATIVE_DOUBLE, {}, 256, nullptr);
    value = Extendible(group, "value", type, std::move(row_shape), 1, fill_value);
    H5Gclose(group);
  }
  void append(std::int64_t s, double t, const void* data) {
    step.append(&s, 1);
    time.append(&t, 1);
    value.append(data, 1);
  }
  void close() {
    step.close();
    time.close();
    value.close();
  }
};

}  // namespace sandpile::hdf5
