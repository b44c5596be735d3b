// Throughput of the whole method per frame: seven CKF orientation filters, body kinematics, gait pattern,
// support leg, displacement and INT (pipeline::StreamingEstimator::update). Target: >= 200,000 frames/s on one
// core (an hour of 100 Hz recording in under 2 s).

#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>
#include <random>
#include <vector>

#include "mmocap/pipeline/estimate.hpp"
#include "mmocap/pipeline/streaming_estimator.hpp"
#include "mmocap/simulation/simulate.hpp"

namespace {

using mmocap::ImuSample;
using mmocap::kSegmentCount;

// A body rocking gently at 100 Hz: every sensor turns about a slowly changing axis and reads gravity plus noise.
std::vector<std::array<ImuSample, kSegmentCount>> make_frames(std::size_t n) {
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0.0, 0.05);
  std::vector<std::array<ImuSample, kSegmentCount>> frames(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double t = 0.01 * static_cast<double>(i);
    for (std::size_t s = 0; s < kSegmentCount; ++s) {
      ImuSample& x = frames[i][s];
      const double ph = 0.7 * static_cast<double>(s);
      x.acc_S = Eigen::Vector3d(1.5 * std::sin(6.0 * t + ph) + noise(rng), noise(rng), 9.81 + 2.0 * std::cos(6.0 * t) + noise(rng));
      x.gyr_S = Eigen::Vector3d(0.5 * std::sin(3.0 * t + ph), 2.0 * std::cos(6.0 * t + ph), 0.1) + Eigen::Vector3d::Constant(noise(rng));
      x.mag_S = Eigen::Vector3d(20.0, 0.0, -40.0);
    }
  }
  return frames;
}

void BM_StreamingEstimator(benchmark::State& state) {
  const std::size_t n = 20000;
  const auto frames = make_frames(n);
  mmocap::Body body;
  std::array<Eigen::Quaterniond, kSegmentCount> q_BS;
  q_BS.fill(Eigen::Quaterniond::Identity());
  auto est = std::make_unique<mmocap::pipeline::StreamingEstimator>(body, q_BS);
  std::array<const ImuSample*, kSegmentCount> imu{};
  std::size_t i = 0;
  double t = 0.0;
  for (auto _ : state) {
    for (std::size_t s = 0; s < kSegmentCount; ++s) imu[s] = &frames[i][s];
    benchmark::DoNotOptimize(est->update(t, imu));
    t += 0.01;  // a benchmark's clock only; the library takes time from stamps
    i = (i + 1) % n;
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()));
  state.counters["frames_per_s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_StreamingEstimator);

// A simulated 100 Hz walk (mems sensor errors) fed frame by frame, as a live capture would: the contract of
// pipeline/streaming_estimator.hpp asks for <= 50 us per frame on one core (the frame budget at 100 Hz is 10 ms).
void BM_StreamingEstimatorSimulatedWalk(benchmark::State& state) {
  mmocap::sim::SimulationConfig cfg;
  cfg.scenario = mmocap::sim::Scenario::walk_line;
  cfg.noise = mmocap::sim::NoisePreset::mems;
  cfg.options.duration_s = 30.0;
  const mmocap::sim::Simulation s = mmocap::sim::simulate(cfg);
  const auto series = mmocap::require_body_sensors(s.recording);
  const mmocap::pipeline::EstimateOptions o;
  mmocap::pipeline::StreamingEstimator est(s.measured_body, mmocap::pipeline::require_mountings(s.measured_body, "body"),
                                           o.params, o.orientation.ckf, o.orientation.use_mag);
  std::array<const ImuSample*, kSegmentCount> imu{};
  std::size_t i = 0;
  for (auto _ : state) {
    for (std::size_t k = 0; k < kSegmentCount; ++k) imu[k] = &series[k]->samples[i];
    benchmark::DoNotOptimize(est.update(s.recording.time_s[i], imu));
    if (++i == s.recording.size()) {  // start the recording again
      state.PauseTiming();
      est.reset();
      i = 0;
      state.ResumeTiming();
    }
  }
  state.counters["us_per_frame"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * 1e-6, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_StreamingEstimatorSimulatedWalk);

}  // namespace
