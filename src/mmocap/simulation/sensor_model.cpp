#include "mmocap/simulation/sensor_model.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "mmocap/core/physics.hpp"

namespace mmocap::sim {

namespace {
constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kG = kGravity_mps2;
}  // namespace

std::optional<NoisePreset> find_noise_preset(std::string_view n) {
  if (n == "ideal") return NoisePreset::ideal;
  if (n == "mems") return NoisePreset::mems;
  if (n == "consumer") return NoisePreset::consumer;
  return std::nullopt;
}

std::string_view name(NoisePreset p) {
  switch (p) {
    case NoisePreset::ideal: return "ideal";
    case NoisePreset::mems: return "mems";
    case NoisePreset::consumer: return "consumer";
  }
  return "ideal";
}

SensorErrorModel noise_preset(NoisePreset p) {
  SensorErrorModel m;
  switch (p) {
    case NoisePreset::ideal:
      break;
    case NoisePreset::mems:
      // A factory-calibrated industrial MEMS IMU: Xsens MTi 1-series datasheet values (docs/SIMULATOR.md).
      m.gyr.noise_density = 0.007 * kDeg;      // 0.007 deg/s/sqrt(Hz)
      m.gyr.bias_sd = 0.2 * kDeg;              // residual bias after factory calibration, 0.2 deg/s
      m.gyr.bias_walk = 0.0005 * kDeg;         // in-run bias stability 10 deg/h, modelled as a random walk
      m.gyr.scale_sd = 0.001;                  // 0.1 %
      m.gyr.misalignment_sd = 0.05 * kDeg;     // 0.05 deg
      m.gyr.range = 2000.0 * kDeg;
      m.gyr.resolution = 2000.0 * kDeg / 32768.0;
      m.acc.noise_density = 120e-6 * kG;       // 120 ug/sqrt(Hz)
      m.acc.bias_sd = 0.05;                    // 0.05 m/s^2
      m.acc.bias_walk = 0.0005;
      m.acc.scale_sd = 0.001;
      m.acc.misalignment_sd = 0.05 * kDeg;
      m.acc.range = 16.0 * kG;
      m.acc.resolution = 16.0 * kG / 32768.0;
      m.mag.noise_density = 0.02;              // ~0.2 mGauss/sqrt(Hz) (MTw class) = 0.02 uT/sqrt(Hz)
      m.mag.bias_sd = 0.5;                     // residual hard iron, uT
      m.mag.scale_sd = 0.005;
      m.mag.misalignment_sd = 0.1 * kDeg;
      m.mag.range = 800.0;                     // +-8 gauss
      m.mag.resolution = 0.025;
      break;
    case NoisePreset::consumer:
      // An uncalibrated consumer IMU: InvenSense MPU-9250 (AK8963 magnetometer) / Bosch BMI160 datasheets.
      m.gyr.noise_density = 0.01 * kDeg;       // MPU-9250: 0.01 deg/s/sqrt(Hz)
      m.gyr.bias_sd = 1.7 * kDeg;              // zero-rate output tolerance +-5 deg/s taken as 3 sd
      m.gyr.bias_walk = 0.003 * kDeg;
      m.gyr.scale_sd = 0.01;                   // sensitivity tolerance +-3 % as 3 sd
      m.gyr.misalignment_sd = 0.01;            // cross-axis sensitivity +-2 %, ~1 % sd
      m.gyr.range = 2000.0 * kDeg;             // FS_SEL = 3: 16.4 LSB/(deg/s)
      m.gyr.resolution = kDeg / 16.4;
      m.acc.noise_density = 300e-6 * kG;       // MPU-9250: 300 ug/sqrt(Hz)
      m.acc.bias_sd = 0.02 * kG;               // zero-g offset +-60 mg (x, y) as 3 sd
      m.acc.bias_walk = 0.002;
      m.acc.scale_sd = 0.01;                   // +-3 % as 3 sd
      m.acc.misalignment_sd = 0.01;            // cross-axis +-2 %
      m.acc.range = 16.0 * kG;                 // AFS_SEL = 3: 2048 LSB/g
      m.acc.resolution = kG / 2048.0;
      m.mag.noise_density = 0.1;               // AK8963 at 100 Hz: ~0.6 uT rms
      m.mag.bias_sd = 5.0;                     // hard iron of the board, uT
      m.mag.scale_sd = 0.03;
      m.mag.misalignment_sd = 0.02;
      m.mag.range = 4800.0;                    // +-4800 uT
      m.mag.resolution = 0.15;                 // 0.15 uT/LSB (16-bit output)
      break;
  }
  return m;
}

std::uint64_t stream_seed(std::uint64_t seed, std::uint64_t stream) {
  std::uint64_t z = seed + 0x9E3779B97F4A7C15ULL * (stream + 1);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

SensorChannel::SensorChannel(const ChannelErrors& e, std::uint64_t constants_seed, std::uint64_t noise_seed)
    : e_(e), rng_(noise_seed) {
  std::mt19937_64 rc(constants_seed);
  std::normal_distribution<double> n(0.0, 1.0);
  Eigen::Matrix3d M = Eigen::Matrix3d::Identity();
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) {
      if (r != c) M(r, c) = e.misalignment_sd * n(rc);
    }
  }
  Eigen::Vector3d s;
  for (int i = 0; i < 3; ++i) s[i] = 1.0 + e.scale_sd * n(rc);
  gain_ = M * s.asDiagonal();
  for (int i = 0; i < 3; ++i) bias_[i] = e.bias_sd * n(rc);
  inv_resolution_ = e.resolution > 0.0 ? 1.0 / e.resolution : 0.0;
  ideal_ = e.noise_density == 0.0 && e.bias_sd == 0.0 && e.bias_walk == 0.0 && e.scale_sd == 0.0 &&
           e.misalignment_sd == 0.0 && std::isinf(e.range) && e.resolution == 0.0;
}

Eigen::Vector3d SensorChannel::read(const Eigen::Vector3d& x, double dt) {
  if (ideal_) return x;
  Eigen::Vector3d y = gain_ * x + bias_;
  if (dt != last_dt_) {  // the step's standard deviations, recomputed only when the interval changes
    last_dt_ = dt;
    walk_sd_ = e_.bias_walk * std::sqrt(dt);
    noise_sd_ = e_.noise_density / std::sqrt(dt);
  }
  if (e_.bias_walk > 0.0 && !first_) {
    for (int ax = 0; ax < 3; ++ax) walk_[ax] += walk_sd_ * normal_(rng_);
  }
  first_ = false;
  y += walk_;
  if (e_.noise_density > 0.0) {
    for (int ax = 0; ax < 3; ++ax) y[ax] += noise_sd_ * normal_(rng_);
  }
  for (int ax = 0; ax < 3; ++ax) {
    double v = std::clamp(y[ax], -e_.range, e_.range);
    if (inv_resolution_ > 0.0) {
      // Nearest step, halves away from zero (std::round, without its library call: |v| / resolution < 2^53).
      const double q = v * inv_resolution_;
      v = static_cast<double>(static_cast<std::int64_t>(q + std::copysign(0.5, q))) * e_.resolution;
    }
    y[ax] = v;
  }
  return y;
}

}  // namespace mmocap::sim
