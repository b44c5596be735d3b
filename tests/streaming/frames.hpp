#pragma once
// Recordings and frames for the streaming tests: a simulated walk, a standing recording, and one recording row
// as StreamingEstimator::update takes it (nullptr for a dropped sample).

#include <array>
#include <random>

#include "mmocap/core/physics.hpp"
#include "mmocap/core/recording.hpp"
#include "mmocap/pipeline/estimate.hpp"
#include "mmocap/pipeline/streaming_estimator.hpp"
#include "mmocap/simulation/simulate.hpp"

namespace mmocap::test {

// 20 s of walking along a line (mems sensor errors, seed 3) at 100 Hz, the given fraction of samples lost.
inline sim::Simulation simulated_walk(double drop_rate) {
  sim::SimulationConfig cfg;
  cfg.scenario = sim::Scenario::walk_line;
  cfg.seed = 3;
  cfg.noise = sim::NoisePreset::mems;
  cfg.options.duration_s = 20.0;
  cfg.drop_rate = drop_rate;
  return sim::simulate(cfg);
}

// Standing upright, sensors aligned with their segments, at 100 Hz: +g up, no rotation, a field to the north
// with its dip, small noise (seed 5).
inline Recording standing(double seconds) {
  std::mt19937 rng(5);
  std::normal_distribution<double> n(0.0, 1.0);
  Recording rec;
  rec.source = "standing";
  for (Segment s : kSegments) rec.sensors.push_back({std::string(name(s)), true, {}});
  for (std::size_t i = 0; i < static_cast<std::size_t>(seconds * 100.0); ++i) {
    rec.time_s.push_back(0.01 * static_cast<double>(i));
    for (auto& s : rec.sensors) {
      ImuSample x;
      x.acc_S = Eigen::Vector3d(0.02 * n(rng), 0.02 * n(rng), kGravity_mps2 + 0.02 * n(rng));
      x.gyr_S = Eigen::Vector3d(0.002 * n(rng), 0.002 * n(rng), 0.002 * n(rng));
      x.mag_S = Eigen::Vector3d(20.0, 0.0, -40.0);
      s.samples.push_back(x);
    }
  }
  return rec;
}

// Row i of a recording of the seven segments (in kSegments order), nullptr where a sample was dropped.
inline std::array<const ImuSample*, kSegmentCount> frame(const Recording& rec, std::size_t i) {
  const auto series = require_body_sensors(rec);
  std::array<const ImuSample*, kSegmentCount> imu{};
  for (std::size_t s = 0; s < kSegmentCount; ++s) {
    const ImuSample& x = series[s]->samples[i];
    imu[s] = x.has_inertial() ? &x : nullptr;
  }
  return imu;
}

// An estimator with the offline estimate()'s default options.
inline pipeline::StreamingEstimator estimator_for(const Body& body) {
  const pipeline::EstimateOptions o;
  return pipeline::StreamingEstimator(body, pipeline::require_mountings(body, "body"), o.params, o.orientation.ckf,
                                      o.orientation.use_mag);
}

}  // namespace mmocap::test
