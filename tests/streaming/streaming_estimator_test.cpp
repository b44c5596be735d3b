// The streaming API's contract (pipeline/streaming_estimator.hpp), point by point: dropped samples, time,
// reset, moves, the result's lifetime, per-sensor diagnostics, and the same answer as the offline estimate().

#include "mmocap/pipeline/streaming_estimator.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <type_traits>
#include <vector>

#include "input_error.hpp"
#include "mmocap/pipeline/estimate.hpp"
#include "mmocap/simulation/simulate.hpp"
#include "streaming/frames.hpp"

namespace mmocap::pipeline {
namespace {

static_assert(std::is_nothrow_move_constructible_v<StreamingEstimator>);
static_assert(std::is_nothrow_move_assignable_v<StreamingEstimator>);
static_assert(!std::is_copy_constructible_v<StreamingEstimator>);

// Every frame's root positions (pattern-aware, INT, zupt) and support; nothing before the first output.
struct Streamed {
  std::vector<Eigen::Vector3d> p, p_int, p_zupt;
  std::vector<Support> support;
  std::size_t first = 0;
};

Streamed run(StreamingEstimator& est, const Recording& rec, std::size_t begin = 0, std::size_t end = SIZE_MAX) {
  Streamed r;
  r.first = rec.size();
  for (std::size_t i = begin; i < std::min(end, rec.size()); ++i) {
    const FrameOutput* f = est.update(rec.time_s[i], test::frame(rec, i));
    if (!f) continue;
    r.first = std::min(r.first, i);
    r.p.push_back(f->p_W_root);
    r.p_int.push_back(f->p_W_root_int);
    r.p_zupt.push_back(f->p_W_root_zupt);
    r.support.push_back(f->support);
  }
  return r;
}

void expect_same(const Streamed& a, const Streamed& b) {
  ASSERT_EQ(a.first, b.first);
  ASSERT_EQ(a.p.size(), b.p.size());
  for (std::size_t i = 0; i < a.p.size(); ++i) {
    ASSERT_EQ(a.p[i], b.p[i]) << "frame " << i;
    ASSERT_EQ(a.p_zupt[i], b.p_zupt[i]) << "frame " << i;
    ASSERT_EQ(a.support[i], b.support[i]) << "frame " << i;
  }
}

TEST(StreamingEstimator, FramesAreTheOfflineEstimateToTheBitWithDroppedSamplesAsNullptr) {
  const sim::Simulation s = test::simulated_walk(/*drop_rate=*/0.02);
  std::size_t dropped = 0;
  for (const auto& series : s.recording.sensors) {
    for (const auto& x : series.samples) dropped += x.has_inertial() ? 0 : 1;
  }
  ASSERT_GT(dropped, 50u);  // the recording has dropped samples, which test::frame passes as nullptr
  const EstimatePair offline = estimate_both(s.recording, s.measured_body);
  StreamingEstimator est = test::estimator_for(s.measured_body);
  const Streamed streamed = run(est, s.recording);
  ASSERT_LT(streamed.first, 300u);
  ASSERT_EQ(streamed.p.size(), s.recording.size() - streamed.first);
  for (std::size_t k = 0; k < streamed.p.size(); ++k) {
    const std::size_t i = streamed.first + k;
    ASSERT_EQ(streamed.p[k], offline.paper.p_W_root[i]) << "sample " << i;
    ASSERT_EQ(streamed.p_int[k], offline.int_baseline.p_W_root[i]) << "sample " << i;
    ASSERT_EQ(streamed.p_zupt[k], offline.zupt.p_W_root[i]) << "sample " << i;
    ASSERT_EQ(streamed.support[k], offline.paper.support[i]) << "sample " << i;
  }
  std::size_t counted = 0;
  for (const auto& d : est.diagnostics()) counted += d.dropped;
  EXPECT_EQ(counted, dropped);
}

TEST(StreamingEstimator, AMissingSensorIsADroppedSampleNotACrash) {
  const sim::Simulation s = test::simulated_walk(0.0);
  StreamingEstimator est = test::estimator_for(s.measured_body);
  std::size_t outputs = 0;
  for (std::size_t i = 0; i < s.recording.size(); ++i) {
    auto imu = test::frame(s.recording, i);
    if (i >= 500 && i < 520) imu[index(Segment::pelvis)] = nullptr;   // 20 frames without the pelvis
    if (i >= 600 && i < 605) imu.fill(nullptr);                      // 5 frames without any sensor
    const FrameOutput* f = est.update(s.recording.time_s[i], imu);
    if (!f) continue;
    ++outputs;
    ASSERT_TRUE(f->p_W_root.allFinite()) << "sample " << i;
  }
  EXPECT_GT(outputs, s.recording.size() - 300);
  const auto d = est.diagnostics();
  EXPECT_EQ(d[index(Segment::pelvis)].dropped, 25u);
  EXPECT_EQ(d[index(Segment::foot_l)].dropped, 5u);
  EXPECT_EQ(est.frames(), s.recording.size());
}

TEST(StreamingEstimator, TimeMustIncrease) {
  const sim::Simulation s = test::simulated_walk(0.0);
  StreamingEstimator est = test::estimator_for(s.measured_body);
  const auto imu = test::frame(s.recording, 0);
  est.update(1.0, imu);
  EXPECT_EQ(test::input_error_of([&] { est.update(1.0, imu); }),
            "StreamingEstimator::update: frame time 1 s is not after the previous frame's 1 s (time must increase)");
  EXPECT_EQ(test::input_error_of([&] { est.update(0.5, imu); }),
            "StreamingEstimator::update: frame time 0.5 s is not after the previous frame's 1 s (time must increase)");
  EXPECT_NE(test::input_error_of([&] { est.update(std::numeric_limits<double>::quiet_NaN(), imu); }).find("not finite"),
            std::string::npos);
  EXPECT_EQ(est.frames(), 1u);  // refused frames change nothing
  EXPECT_NO_THROW(est.update(1.01, imu));
  EXPECT_EQ(est.frames(), 2u);
}

TEST(StreamingEstimator, ResetStartsOverAndAMoveCarriesOn) {
  const sim::Simulation s = test::simulated_walk(0.0);
  StreamingEstimator fresh = test::estimator_for(s.measured_body);
  const Streamed reference = run(fresh, s.recording);

  // reset() after half a recording, then the whole recording: the same as a new estimator.
  StreamingEstimator est = test::estimator_for(s.measured_body);
  run(est, s.recording, 0, s.recording.size() / 2);
  est.reset();
  EXPECT_EQ(est.frames(), 0u);
  for (const auto& d : est.diagnostics()) EXPECT_EQ(d.dropped, 0u);
  expect_same(run(est, s.recording), reference);

  // Moved half way: the moved-to estimator carries on exactly, and the last result stays valid through the move.
  StreamingEstimator a = test::estimator_for(s.measured_body);
  const std::size_t half = s.recording.size() / 2;
  Streamed first = run(a, s.recording, 0, half - 1);
  const FrameOutput* last = a.update(s.recording.time_s[half - 1], test::frame(s.recording, half - 1));
  ASSERT_NE(last, nullptr);
  const Eigen::Vector3d p_last = last->p_W_root;
  StreamingEstimator b = std::move(a);
  EXPECT_EQ(last, &b.pipeline().output());
  EXPECT_EQ(last->p_W_root, p_last);
  first.p.push_back(p_last);
  const Streamed second = run(b, s.recording, half);
  ASSERT_EQ(first.p.size() + second.p.size(), reference.p.size());
  for (std::size_t k = 0; k < second.p.size(); ++k) {
    ASSERT_EQ(second.p[k], reference.p[first.p.size() + k]) << "frame " << k;
  }
}

TEST(StreamingEstimator, DiagnosticsShowBiasRestAndMagneticDisturbance) {
  // Standing still with the left thigh's gyroscope off by 0.01 rad/s about x; from 12 s to 14 s the left foot's
  // field is half as strong again (a magnet nearby).
  const Eigen::Vector3d bias(0.01, 0.0, 0.0);
  Recording rec = test::standing(16.0);
  for (std::size_t i = 0; i < rec.size(); ++i) {
    rec.sensors[index(Segment::thigh_l)].samples[i].gyr_S += bias;
    if (rec.time_s[i] >= 12.0 && rec.time_s[i] < 14.0) rec.sensors[index(Segment::foot_l)].samples[i].mag_S *= 1.5;
  }
  Body body;
  for (auto& m : body.sensors) m.q_BS = Eigen::Quaterniond::Identity();
  StreamingEstimator est = test::estimator_for(body);
  bool disturbed_early = false, disturbed_other = false;
  std::array<SensorDiagnostics, kSegmentCount> at_12s{}, at_13s{};
  for (std::size_t i = 0; i < rec.size(); ++i) {
    est.update(rec.time_s[i], test::frame(rec, i));
    const auto d = est.diagnostics();
    if (rec.time_s[i] < 12.0) disturbed_early = disturbed_early || d[index(Segment::foot_l)].mag_disturbed;
    disturbed_other = disturbed_other || d[index(Segment::foot_r)].mag_disturbed;
    if (i == 1199) at_12s = d;
    if (i == 1299) at_13s = d;
  }
  for (const auto& d : at_12s) {
    EXPECT_TRUE(d.initialised);
    EXPECT_TRUE(d.rest);
    EXPECT_TRUE(d.mag_reference);
    EXPECT_EQ(d.dropped, 0u);
  }
  EXPECT_LT((at_12s[index(Segment::thigh_l)].gyro_bias_S - bias).norm(), 0.002)
      << at_12s[index(Segment::thigh_l)].gyro_bias_S.transpose();
  EXPECT_LT(at_12s[index(Segment::thigh_r)].gyro_bias_S.norm(), 0.002);
  EXPECT_FALSE(disturbed_early);
  EXPECT_TRUE(at_13s[index(Segment::foot_l)].mag_disturbed);
  EXPECT_FALSE(disturbed_other);
}

}  // namespace
}  // namespace mmocap::pipeline
