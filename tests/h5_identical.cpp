// Test tool: exits 0 when two HDF5 files hold the same objects with bit-identical data and
// attributes (the kill-and-resume test compares a resumed run with an uninterrupted one).
#include <hdf5.h>

#include <cstring>
#include <iostream>
#include <set>
#include <string>
#include <vector>

namespace {

std::vector<std::string> objects(hid_t file) {
  std::vector<std::string> names;
  H5Ovisit2(file, H5_INDEX_NAME, H5_ITER_INC,
           [](hid_t, const char* name, const H5O_info_t*, void* data) -> herr_t {
             static_cast<std::vector<std::string>*>(data)->push_back(name);
             return 0;
           },
           &names, H5O_INFO_BASIC);
  return names;
}

std::vector<char> dataset_bytes(hid_t file, const std::string& name, std::string& shape) {
  const hid_t set = H5Dopen2(file, name.c_str(), H5P_DEFAULT);
  const hid_t space = H5Dget_space(set);
  const hid_t type = H5Dget_type(set);
  std::vector<hsize_t> dims(H5Sget_simple_extent_ndims(space));
  H5Sget_simple_extent_dims(space, dims.data(), nullptr);
  for (hsize_t d : dims) shape += std::to_string(d) + " ";
  std::vector<char> bytes(std::size_t(H5Sget_simple_extent_npoints(space)) * H5Tget_size(type));
  if (!bytes.empty() && H5Dread(set, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, bytes.data()) < 0) {
    std::cerr << name << ": unreadable\n";
    bytes.assign(1, '\xff');
  }
  H5Tclose(type);
  H5Sclose(space);
  H5Dclose(set);
  return bytes;
}

std::vector<std::pair<std::string, std::vector<char>>> attributes(hid_t file, const std::string& object) {
  std::vector<std::pair<std::string, std::vector<char>>> out;
  const hid_t o = H5Oopen(file, object.c_str(), H5P_DEFAULT);
  H5O_info_t info;
  H5Oget_info2(o, &info, H5O_INFO_NUM_ATTRS);
  for (hsize_t k = 0; k < info.num_attrs; ++k) {
    const hid_t a = H5Aopen_by_idx(o, ".", H5_INDEX_NAME, H5_ITER_INC, k, H5P_DEFAULT, H5P_DEFAULT);
    char name[256] = {0};
    H5Aget_name(a, sizeof name - 1, name);
    const hid_t type = H5Aget_type(a), space = H5Aget_space(a);
    const std::size_t count = std::size_t(H5Sget_simple_extent_npoints(space));
    std::vector<char> bytes;
    if (H5Tis_variable_str(type) > 0) {
      // Variable-length strings read as pointers: compare what they point to.
      std::vector<char*> strings(count, nullptr);
      H5Aread(a, type, strings.data());
      for (const char* text : strings) bytes.insert(bytes.end(), text, text + std::strlen(text) + 1);
      H5Dvlen_reclaim(type, space, H5P_DEFAULT, strings.data());  // HDF5 1.10: no H5Treclaim
    } else {
      bytes.resize(count * H5Tget_size(type));
      H5Aread(a, type, bytes.data());
    }
    out.emplace_back(name, bytes);
    H5Sclose(space);
    H5Tclose(type);
    H5Aclose(a);
  }
  H5Oclose(o);
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::cerr << "usage: h5_identical A.h5 B.h5\n";
    return 2;
  }
  const hid_t a = H5Fopen(argv[1], H5F_ACC_RDONLY, H5P_DEFAULT);
  const hid_t b = H5Fopen(argv[2], H5F_ACC_RDONLY, H5P_DEFAULT);
  if (a < 0 || b < 0) {
    std::cerr << "cannot open " << (a < 0 ? argv[1] : argv[2]) << "\n";
    return 2;
  }
  const auto names = objects(a);
  if (names != objects(b)) {
    std::cerr << "the files hold different objects\n";
    return 1;
  }
  int differences = 0, datasets = 0;
  for (const std::string& name : names) {
    if (attributes(a, name) != attributes(b, name)) {
      std::cerr << name << ": attributes differ\n";
      ++differences;
    }
    H5O_info_t info;
    H5Oget_info_by_name2(a, name.c_str(), &info, H5O_INFO_BASIC, H5P_DEFAULT);
    if (info.type != H5O_TYPE_DATASET) continue;
    ++datasets;
    std::string shape_a, shape_b;
    const auto x = dataset_bytes(a, name, shape_a), y = dataset_bytes(b, name, shape_b);
    if (shape_a != shape_b) {
      std::cerr << name << ": shapes differ (" << shape_a << "vs " << shape_b << ")\n";
      ++differences;
    } else if (x != y) {
      std::cerr << name << ": values differ\n";
      ++differences;
    }
  }
  if (attributes(a, ".") != attributes(b, ".")) {
    std::cerr << "root attributes differ\n";
    ++differences;
  }
  std::cout << datasets << " datasets compared, " << differences << " differ\n";
  return differences == 0 ? 0 : 1;
}
