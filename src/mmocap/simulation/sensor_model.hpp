#pragma once
// The error model of one triaxial sensor channel (accelerometer, gyroscope or magnetometer) and the presets that
// `--noise` names. A reading is
//     y = quantise(saturate((I + M) * diag(1 + s) * x + b + b_rw(t) + n))
// with x the true value in the sensor frame S, M a cross-axis (misalignment) matrix with zero diagonal, s the
// per-axis scale-factor errors, b a constant bias, b_rw a bias random walk and n white noise. M, s and b are drawn
// once per sensor; b_rw and n per sample. Sources of the preset values: docs/SIMULATOR.md.

#include <Eigen/Core>
#include <cstdint>
#include <limits>
#include <optional>
#include <random>
#include <string_view>
#include <vector>

#include "mmocap/simulation/fast_normal.hpp"

namespace mmocap::sim {

struct ChannelErrors {
  double noise_density = 0.0;    // white noise, unit/sqrt(Hz); per-sample sd = density * sqrt(rate)
  double bias_sd = 0.0;          // constant bias per axis (standard deviation), unit
  double bias_walk = 0.0;        // bias random walk, unit/sqrt(s) (rate random walk): sd grows as bias_walk*sqrt(t)
  double scale_sd = 0.0;         // scale-factor error per axis (standard deviation), relative (0.01 = 1 %)
  double misalignment_sd = 0.0;  // cross-axis coupling per off-diagonal entry (standard deviation), rad
  double range = std::numeric_limits<double>::infinity();  // full scale: readings saturate at +-range, unit
  double resolution = 0.0;       // quantisation step (one LSB), unit; 0 = none
};

// Units: acc m/s^2, gyr rad/s, mag microtesla.
struct SensorErrorModel {
  ChannelErrors acc, gyr, mag;
};

enum class NoisePreset { ideal, mems, consumer };

std::optional<NoisePreset> find_noise_preset(std::string_view name);
std::string_view name(NoisePreset p);
SensorErrorModel noise_preset(NoisePreset p);

// One channel of one sensor with its errors: the constant part (gain, bias) is drawn on construction from the
// `constants_seed` stream, the per-sample part (noise, bias random walk) from the `noise_seed` stream as
// readings are made, in time order. Streams are separate so that, e.g., a longer recording keeps the same
// constants.
class SensorChannel {
 public:
  SensorChannel(const ChannelErrors& errors, std::uint64_t constants_seed, std::uint64_t noise_seed);
  // The reading for true value x (sensor frame) at a sample dt_s after the previous one (the first: any > 0).
  Eigen::Vector3d read(const Eigen::Vector3d& x, double dt_s);
  const Eigen::Matrix3d& gain() const { return gain_; }  // (I + M) * diag(1 + s)
  const Eigen::Vector3d& bias() const { return bias_; }

 private:
  ChannelErrors e_;
  Eigen::Matrix3d gain_ = Eigen::Matrix3d::Identity();
  Eigen::Vector3d bias_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d walk_ = Eigen::Vector3d::Zero();
  bool first_ = true;
  bool ideal_ = true;
  NoiseEngine rng_;
  FastNormal normal_;
  double inv_resolution_ = 0.0;  // 1 / e_.resolution, or 0 for none
  double last_dt_ = -1.0, walk_sd_ = 0.0, noise_sd_ = 0.0;  // per-step standard deviations for last_dt_
};

// A seed for an independent stream: a mix (splitmix64) of the user's seed and a stream number.
std::uint64_t stream_seed(std::uint64_t seed, std::uint64_t stream);

}  // namespace mmocap::sim
