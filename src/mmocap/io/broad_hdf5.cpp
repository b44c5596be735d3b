#include "mmocap/io/broad_hdf5.hpp"

#include <hdf5.h>

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <utility>

#include "mmocap/core/error.hpp"
#include "mmocap/io/hdf5_file.hpp"
#include "mmocap/io/input_limits.hpp"
#include "mmocap/io/output_file.hpp"

namespace mmocap {

using hdf5::Handle;
using hdf5::QuietHdf5;
using hdf5::Shape;
using hdf5::dataset_shape;
using hdf5::read_doubles;
using hdf5::write_dataset;

namespace {

constexpr const char* kBroadDatasets = "a BROAD trial has imu_gyr, imu_acc, imu_mag, opt_quat and movement";

std::vector<std::uint8_t> read_flags(const std::string& path, hid_t file, std::uint64_t file_bytes,
                                     const std::string& name, std::size_t& rows) {
  Handle dset(H5Dopen2(file, name.c_str(), H5P_DEFAULT), H5Dclose);
  if (!dset.ok()) fail_input(path, 0, "no dataset '" + name + "'");
  const Shape shape = dataset_shape(path, name, dset.get(), file_bytes);
  if (shape.cols != 1) fail_input(path, 0, "dataset '" + name + "': expected one column");
  rows = shape.rows;
  Handle type(H5Dget_type(dset.get()), H5Tclose);
  std::vector<std::uint8_t> out(rows, 0);
  if (rows == 0) return out;
  const H5T_class_t cls = H5Tget_class(type.get());
  if (cls == H5T_ENUM || cls == H5T_INTEGER) {
    // Booleans (h5py writes an int8 enum FALSE/TRUE) and integers: read them as their native type and keep
    // whether each is non-zero.
    Handle mem(H5Tget_native_type(type.get(), H5T_DIR_ASCEND), H5Tclose);
    const std::size_t size = H5Tget_size(mem.get());
    std::vector<unsigned char> raw(rows * size);
    if (H5Dread(dset.get(), mem.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, raw.data()) < 0) {
      fail_input(path, 0, "dataset '" + name + "': could not be read as flags");
    }
    for (std::size_t i = 0; i < rows; ++i) {
      bool nonzero = false;
      for (std::size_t b = 0; b < size; ++b) nonzero = nonzero || raw[i * size + b] != 0;
      out[i] = nonzero ? 1 : 0;
    }
    return out;
  }
  if (cls == H5T_FLOAT) {
    std::vector<double> values(rows);
    if (H5Dread(dset.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()) < 0) {
      fail_input(path, 0, "dataset '" + name + "': could not be read");
    }
    for (std::size_t i = 0; i < rows; ++i) out[i] = values[i] != 0.0 && !std::isnan(values[i]) ? 1 : 0;
    return out;
  }
  fail_input(path, 0, "dataset '" + name + "': expected booleans or integers");
}

double read_rate(const std::string& path, hid_t file) {
  if (H5Aexists(file, "sampling_rate") <= 0) fail_input(path, 0, "no attribute 'sampling_rate' (Hz) at the root");
  Handle attr(H5Aopen(file, "sampling_rate", H5P_DEFAULT), H5Aclose);
  Handle space(H5Aget_space(attr.get()), H5Sclose);
  if (H5Sget_simple_extent_npoints(space.get()) != 1) {
    fail_input(path, 0, "attribute 'sampling_rate': expected one number (Hz)");
  }
  double rate = kNaN;
  if (H5Aread(attr.get(), H5T_NATIVE_DOUBLE, &rate) < 0) {
    fail_input(path, 0, "attribute 'sampling_rate': expected a number (Hz)");
  }
  check_rate_hz(rate, path, 0, "attribute 'sampling_rate'");
  return rate;
}

}  // namespace

BroadTrial read_broad_hdf5(const std::string& path) {
  QuietHdf5 quiet;
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) fail_input(path, 0, "not a regular file (expected a BROAD trial)");
  if (H5Fis_hdf5(path.c_str()) <= 0) fail_input(path, 0, "not an HDF5 file (expected a BROAD trial)");
  const std::uint64_t file_bytes = std::filesystem::file_size(path, ec);
  Handle file(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose);
  if (!file.ok()) fail_input(path, 0, "cannot open the HDF5 file");

  BroadTrial trial;
  trial.source = path;
  trial.rate_hz = read_rate(path, file.get());
  std::size_t n = 0, rows = 0;
  const std::vector<double> gyr = read_doubles(path, file.get(), file_bytes, "imu_gyr", 3, n, kBroadDatasets);
  const std::vector<double> acc = read_doubles(path, file.get(), file_bytes, "imu_acc", 3, rows, kBroadDatasets);
  const auto require_rows = [&](const char* name, std::size_t r) {
    if (r != n) {
      fail_input(path, 0, std::string("dataset '") + name + "': expected " + std::to_string(n) +
                              " rows (as imu_gyr), found " + std::to_string(r));
    }
  };
  require_rows("imu_acc", rows);
  const std::vector<double> mag = read_doubles(path, file.get(), file_bytes, "imu_mag", 3, rows, kBroadDatasets);
  require_rows("imu_mag", rows);
  const std::vector<double> quat = read_doubles(path, file.get(), file_bytes, "opt_quat", 4, rows, kBroadDatasets);
  require_rows("opt_quat", rows);
  trial.movement = read_flags(path, file.get(), file_bytes, "movement", rows);
  require_rows("movement", rows);

  trial.time_s.resize(n);
  trial.samples.resize(n);
  trial.q_ES_opt.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    trial.time_s[i] = static_cast<double>(i) / trial.rate_hz;
    ImuSample& s = trial.samples[i];
    s.gyr_S = Eigen::Vector3d(gyr[3 * i], gyr[3 * i + 1], gyr[3 * i + 2]);
    s.acc_S = Eigen::Vector3d(acc[3 * i], acc[3 * i + 1], acc[3 * i + 2]);
    s.mag_S = Eigen::Vector3d(mag[3 * i], mag[3 * i + 1], mag[3 * i + 2]);
    Eigen::Quaterniond q(quat[4 * i], quat[4 * i + 1], quat[4 * i + 2], quat[4 * i + 3]);
    if (q.coeffs().allFinite() && q.norm() > 0) q.normalize();
    trial.q_ES_opt[i] = q;
  }
  return trial;
}

void write_broad_hdf5(const BroadTrial& trial, const std::string& path, bool overwrite) {
  check_can_write(path, overwrite);
  const std::size_t n = trial.samples.size();
  std::vector<double> gyr(3 * n), acc(3 * n), mag(3 * n), quat(4 * n);
  for (std::size_t i = 0; i < n; ++i) {
    const ImuSample& s = trial.samples[i];
    for (int k = 0; k < 3; ++k) {
      gyr[3 * i + k] = s.gyr_S[k];
      acc[3 * i + k] = s.acc_S[k];
      mag[3 * i + k] = s.mag_S[k];
    }
    const Eigen::Quaterniond q = i < trial.q_ES_opt.size() ? trial.q_ES_opt[i] : Eigen::Quaterniond::Identity();
    quat[4 * i] = q.w();
    quat[4 * i + 1] = q.x();
    quat[4 * i + 2] = q.y();
    quat[4 * i + 3] = q.z();
  }
  std::vector<std::uint8_t> movement(n, 0);
  for (std::size_t i = 0; i < n && i < trial.movement.size(); ++i) movement[i] = trial.movement[i];

  QuietHdf5 quiet;
  const std::string temp = create_temporary_beside(path);
  {
    Handle file(H5Fcreate(temp.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), H5Fclose);
    bool ok = file.ok();
    if (ok) {
      Handle space(H5Screate(H5S_SCALAR), H5Sclose);
      Handle attr(H5Acreate2(file.get(), "sampling_rate", H5T_IEEE_F64LE, space.get(), H5P_DEFAULT, H5P_DEFAULT),
                  H5Aclose);
      ok = attr.ok() && H5Awrite(attr.get(), H5T_NATIVE_DOUBLE, &trial.rate_hz) >= 0;
    }
    if (!ok) {
      std::remove(temp.c_str());
      fail_input(path, 0, "cannot create the HDF5 file");
    }
    try {
      write_dataset(path, file.get(), "imu_gyr", H5T_NATIVE_DOUBLE, n, 3, gyr.data());
      write_dataset(path, file.get(), "imu_acc", H5T_NATIVE_DOUBLE, n, 3, acc.data());
      write_dataset(path, file.get(), "imu_mag", H5T_NATIVE_DOUBLE, n, 3, mag.data());
      write_dataset(path, file.get(), "opt_quat", H5T_NATIVE_DOUBLE, n, 4, quat.data());
      write_dataset(path, file.get(), "movement", H5T_NATIVE_UINT8, n, 1, movement.data());
    } catch (const InputError&) {
      std::remove(temp.c_str());
      throw;
    }
  }
  std::error_code ec;
  std::filesystem::rename(temp, path, ec);
  if (ec) {
    std::remove(temp.c_str());
    fail_input(path, 0, "cannot move the finished file into place: " + ec.message());
  }
}

Recording to_recording(const BroadTrial& trial, const std::string& sensor_name) {
  Recording rec;
  rec.source = trial.source;
  rec.metadata.push_back(" rate_hz=" + std::to_string(trial.rate_hz));
  rec.time_s = trial.time_s;
  SensorSeries s;
  s.name = sensor_name;
  s.has_mag_channels = true;
  s.samples = trial.samples;
  rec.sensors.push_back(std::move(s));
  return rec;
}

}  // namespace mmocap
