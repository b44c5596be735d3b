#pragma once
// A trial of the BROAD benchmark (Laidig et al., "BROAD - A Benchmark for Robust Inertial Orientation
// Estimation", Data 6(7):72, 2021): one IMU and its optical ground truth, HDF5 datasets at the root.
//   imu_gyr (N,3) rad/s, imu_acc (N,3) m/s^2, imu_mag (N,3) uT, opt_quat (N,4) w,x,y,z (q_ES, E = ENU, NaN where
//   the optical system lost the marker), movement (N) bool (the scored samples), attribute sampling_rate (Hz).

#include <Eigen/Geometry>
#include <cstdint>
#include <string>
#include <vector>

#include "mmocap/core/recording.hpp"

namespace mmocap {

struct BroadTrial {
  std::string source;                          // the file, for messages
  double rate_hz = 0.0;
  std::vector<double> time_s;                  // sample index / rate
  std::vector<ImuSample> samples;              // acc m/s^2, gyr rad/s, mag uT, in S
  std::vector<Eigen::Quaterniond> q_ES_opt;    // ground truth, E = ENU; NaN where lost
  std::vector<std::uint8_t> movement;          // 1 where the sample is scored
};

// Throws InputError naming the file and the dataset or attribute that is missing or malformed.
BroadTrial read_broad_hdf5(const std::string& path);

// Writes a trial in the same layout (contiguous float64 datasets, movement as uint8, sampling_rate attribute), for
// short test trials and fuzzing seeds cut from real ones. Throws InputError naming the file when it exists
// (unless overwrite) or cannot be written.
void write_broad_hdf5(const BroadTrial& trial, const std::string& path, bool overwrite = false);

// The trial as a recording with one sensor (named `sensor_name`), for the orientation command.
Recording to_recording(const BroadTrial& trial, const std::string& sensor_name = "imu");

}  // namespace mmocap
