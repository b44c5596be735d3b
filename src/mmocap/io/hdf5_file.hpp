#pragma once
// The HDF5 pieces that the project's HDF5 readers and writers share (io/broad_hdf5.hpp, io/recording_hdf5.hpp):
// identifiers closed by their owner, HDF5's own error printing silenced, datasets' shapes checked against the
// file's size before anything is allocated for them (docs/RELIABILITY.md), numbers read and written as doubles.
// Internal to io (it needs <hdf5.h>): no public header includes it.

#include <hdf5.h>

#include <fmt/format.h>

#include <cstdint>
#include <string>
#include <vector>

#include "mmocap/core/error.hpp"

namespace mmocap::hdf5 {

// Owns one HDF5 identifier.
class Handle {
 public:
  Handle(hid_t id, herr_t (*close)(hid_t)) : id_(id), close_(close) {}
  ~Handle() {
    if (id_ >= 0) close_(id_);
  }
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  hid_t get() const { return id_; }
  bool ok() const { return id_ >= 0; }

 private:
  hid_t id_;
  herr_t (*close_)(hid_t);
};

// Silences HDF5's own error printing while a file is read (its errors become InputErrors here).
class QuietHdf5 {
 public:
  QuietHdf5() { H5Eget_auto2(H5E_DEFAULT, &func_, &data_); H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr); }
  ~QuietHdf5() { H5Eset_auto2(H5E_DEFAULT, func_, data_); }
  QuietHdf5(const QuietHdf5&) = delete;
  QuietHdf5& operator=(const QuietHdf5&) = delete;

 private:
  H5E_auto2_t func_ = nullptr;
  void* data_ = nullptr;
};

struct Shape {
  std::size_t rows = 0, cols = 0;
};

// A dataset may be compressed, so its shape can promise more values than its bytes in the file (the shared BROAD
// trials keep their 53,240 movement flags in 80 bytes); more than this many times the whole file is not sensor
// data but an allocation bomb.
constexpr double kMaxExpansion = 64.0;

// The dataset's shape, checked before anything is allocated for it: the values it declares (as doubles) may
// not exceed kMaxExpansion times the file's size.
inline Shape dataset_shape(const std::string& path, const std::string& name, hid_t dset, std::uint64_t file_bytes) {
  Handle space(H5Dget_space(dset), H5Sclose);
  const int rank = space.ok() ? H5Sget_simple_extent_ndims(space.get()) : -1;
  if (rank < 1 || rank > 2) fail_input(path, 0, "dataset '" + name + "': expected a 1- or 2-dimensional array");
  hsize_t dims[2] = {0, 1};
  H5Sget_simple_extent_dims(space.get(), dims, nullptr);
  const double declared = static_cast<double>(dims[0]) * static_cast<double>(dims[1]) * sizeof(double);
  const auto stored = static_cast<double>(H5Dget_storage_size(dset));
  if (declared > kMaxExpansion * static_cast<double>(file_bytes)) {
    fail_input(path, 0,
               fmt::format("dataset '{}': its shape {} x {} declares {:.0f} bytes of values, but the file stores "
                           "{:.0f} bytes of it ({} bytes in all, at most {:.0f} times that can be real): not a real trial",
                           name, dims[0], dims[1], declared, stored, file_bytes, kMaxExpansion));
  }
  return {static_cast<std::size_t>(dims[0]), rank == 2 ? static_cast<std::size_t>(dims[1]) : 1};
}

// Checks an opened dataset (dset < 0: the file has none of that name) of numbers in `cols` columns: its shape
// against the file's size (dataset_shape), its columns and its type; `expected` says what the file should hold.
inline Shape numeric_shape(const std::string& path, hid_t dset, const std::string& name, std::uint64_t file_bytes,
                           std::size_t cols, const char* expected) {
  if (dset < 0) fail_input(path, 0, "no dataset '" + name + "' (" + expected + ")");
  const Shape shape = dataset_shape(path, name, dset, file_bytes);
  if (shape.cols != cols) {
    fail_input(path, 0, "dataset '" + name + "': expected " + std::to_string(cols) + " columns, found " +
                            std::to_string(shape.cols));
  }
  Handle type(H5Dget_type(dset), H5Tclose);
  const H5T_class_t cls = H5Tget_class(type.get());
  if (cls != H5T_FLOAT && cls != H5T_INTEGER) fail_input(path, 0, "dataset '" + name + "': expected numbers");
  return shape;
}

inline std::vector<double> read_doubles(const std::string& path, hid_t file, std::uint64_t file_bytes, const std::string& name,
                                 std::size_t cols, std::size_t& rows, const char* expected) {
  Handle dset(H5Dopen2(file, name.c_str(), H5P_DEFAULT), H5Dclose);
  const Shape shape = numeric_shape(path, dset.get(), name, file_bytes, cols, expected);
  std::vector<double> values(shape.rows * shape.cols);
  if (!values.empty() &&
      H5Dread(dset.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()) < 0) {
    fail_input(path, 0, "dataset '" + name + "': could not be read");
  }
  rows = shape.rows;
  return values;
}

// A dataset of rows x cols values (1-dimensional when cols is 1): doubles as IEEE float64, else bytes as uint8.
inline void write_dataset(const std::string& path, hid_t file, const char* name, hid_t mem_type, std::size_t rows,
                   std::size_t cols, const void* data) {
  const hsize_t dims[2] = {rows, cols};
  Handle space(H5Screate_simple(cols == 1 ? 1 : 2, dims, nullptr), H5Sclose);
  Handle dset(H5Dcreate2(file, name, mem_type == H5T_NATIVE_UINT8 ? H5T_STD_U8LE : H5T_IEEE_F64LE, space.get(),
                         H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
              H5Dclose);
  if (!dset.ok() || (rows > 0 && H5Dwrite(dset.get(), mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data) < 0)) {
    fail_input(path, 0, std::string("cannot write dataset '") + name + "'");
  }
}

}  // namespace mmocap::hdf5
