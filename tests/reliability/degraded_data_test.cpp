// Degraded and hostile data through the whole method (issue 14): a spike no gyroscope can measure, a value of
// 1e308, a foot sensor lost for two seconds, a silent magnetometer. Each is found, counted and said, and the
// estimate stays near the one from clean data instead of following the corrupt samples. Simulated walks (MEMS
// noise, seeded): the clean estimate of the same seed is the reference, the truth the yardstick.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdio>

#include "mmocap/evaluation/metrics.hpp"
#include "mmocap/io/data_quality.hpp"
#include "mmocap/pipeline/estimate.hpp"
#include "mmocap/pipeline/heading_fallback.hpp"
#include "mmocap/report/gap_sweep.hpp"
#include "mmocap/simulation/simulate.hpp"

namespace mmocap {
namespace {

sim::Simulation walk(std::uint64_t seed) {
  sim::SimulationConfig cfg;
  cfg.scenario = sim::Scenario::walk_line;
  cfg.seed = seed;
  cfg.noise = sim::NoisePreset::mems;
  return sim::simulate(cfg);
}

SensorSeries& series(Recording& rec, Segment seg) { return *rec.find(name(seg)); }

double end_error(const Trajectory& est, const Trajectory& truth) {
  return evaluation::evaluate(est, truth).end_error_horizontal_m;
}

// The sample index nearest to time t.
std::size_t at(const Recording& rec, double t) {
  std::size_t i = 0;
  while (i + 1 < rec.size() && rec.time_s[i] < t) ++i;
  return i;
}

TEST(DegradedData, AGyroscopeSpikeIsDroppedAndTheWalkStaysOnCourse) {
  const sim::Simulation s = walk(1);
  const double clean = end_error(pipeline::estimate(s.recording, s.measured_body), s.truth);
  Recording rec = s.recording;
  series(rec, Segment::pelvis).samples[at(rec, 5.0)].gyr_S.z() = 1000.0;  // rad/s
  const RecordingQuality q = screen_recording(rec);
  EXPECT_EQ(q.sensors[0].out_of_range, 1u);
  const double spiked = end_error(pipeline::estimate(rec, s.measured_body), s.truth);
  std::printf("gyro spike: end error clean %.3f m, with the spike dropped %.3f m\n", clean, spiked);
  EXPECT_LT(std::abs(spiked - clean), 0.02);
}

TEST(DegradedData, AValueOf1e308NeverReachesTheResult) {
  const sim::Simulation s = walk(2);
  Recording rec = s.recording;
  series(rec, Segment::thigh_l).samples[at(rec, 4.0)].acc_S.x() = 1e308;
  screen_recording(rec);
  const Trajectory t = pipeline::estimate(rec, s.measured_body);
  for (const auto& p : t.p_W_root) ASSERT_TRUE(p.allFinite());
  EXPECT_LT(end_error(t, s.truth), 0.3);
}

TEST(DegradedData, ATwoSecondGapInOneFootIsReportedAndBridged) {
  for (std::uint64_t seed : {3u, 4u, 5u}) {
    const sim::Simulation s = walk(seed);
    const double clean = end_error(pipeline::estimate(s.recording, s.measured_body), s.truth);
    Recording rec = s.recording;
    auto& foot = series(rec, Segment::foot_r).samples;
    for (std::size_t i = at(rec, 5.0); i < at(rec, 7.0); ++i) foot[i] = ImuSample{};
    const auto w = quality_warnings(screen_recording(rec));
    EXPECT_THAT(w, ::testing::Contains(::testing::HasSubstr("foot_r: no data for 2.00 s from t = 4.99 s")));
    const Trajectory t = pipeline::estimate(rec, s.measured_body);
    const double gap = end_error(t, s.truth);
    std::printf("seed %llu: end error clean %.3f m, 2 s foot gap %.3f m\n", static_cast<unsigned long long>(seed),
                clean, gap);
    // Not integrated through: the 2.6 m came from one foot's strapdown carried over the gap.
    EXPECT_LT(gap, clean + 0.25);
    EXPECT_EQ(t.sensors_missing[at(rec, 6.0)], 1);
    EXPECT_EQ(t.sensors_missing[at(rec, 8.0)], 0);
  }
}

// Issue 14 item 3: a gap bridged from the other sensors against the same gap with the filters' attitudes held (the
// behaviour before). Seeds 4 and 5 were not used to choose the design (the sweep's 3, 8, 9 were).
TEST(DegradedData, AGapBridgedFromTheOtherSensorsEndsNearTheCleanEstimateAndFarFromTheHeldOne) {
  report::GapSweepOptions o;
  o.scenarios = {sim::Scenario::walk_line};
  o.seeds = {4, 5};
  o.lengths_s = {2.0};
  o.sensors = {Segment::foot_r, Segment::foot_l, Segment::shank_r};
  const auto cases = report::run_gap_sweep(o);
  ASSERT_EQ(cases.size(), 6u);
  for (const report::GapCase& c : cases) {
    std::printf("seed %llu %s 2 s gap: end error clean %.3f m, bridged %.3f m, held %.3f m\n",
                static_cast<unsigned long long>(c.seed), std::string(name(c.sensor)).c_str(), c.clean.end_m,
                c.bridged.end_m, c.held.end_m);
    EXPECT_LT(c.bridged.end_m, c.clean.end_m + 0.2) << name(c.sensor) << " seed " << c.seed;
    EXPECT_LT(c.bridged.end_m, c.held.end_m - 0.3) << name(c.sensor) << " seed " << c.seed;
    EXPECT_LT(c.bridged.rmse_m, c.held.rmse_m) << name(c.sensor) << " seed " << c.seed;
  }
}

// A 1 s shank gap: the guessed chain ends 4.0 m off on seed 8 with the held attitudes; bridged, the anchoring
// follows the feet while the shank is guessed (FootAnchoringParams::degraded_drift_m_per_sqrt_s), without that
// 0.46 m.
TEST(DegradedData, ALegGapLetsTheAnchoringFollowTheFeet) {
  report::GapSweepOptions o;
  o.scenarios = {sim::Scenario::walk_line};
  o.seeds = {8};  // a case where it matters since the filters' restart keeps their tilt (before: thigh_l 4 s, seed 4)
  o.lengths_s = {1.0};
  o.sensors = {Segment::shank_r};
  const report::GapCase with = report::run_gap_sweep(o).at(0);
  o.estimate.params.foot_anchoring.degraded_drift_m_per_sqrt_s = 0.0;
  const report::GapCase without = report::run_gap_sweep(o).at(0);
  std::printf("shank_r 1 s gap: end error clean %.3f m, bridged %.3f m (without following the feet %.3f m), held "
              "%.3f m\n", with.clean.end_m, with.bridged.end_m, without.bridged.end_m, with.held.end_m);
  EXPECT_LT(with.bridged.end_m, with.clean.end_m + 0.05);
  EXPECT_LT(with.bridged.end_m, without.bridged.end_m - 0.3);
  EXPECT_LT(with.bridged.end_m, with.held.end_m - 1.0);
}

TEST(DegradedData, ASilentPelvisMagnetometerWithPelvisHeading) {
  for (std::uint64_t seed : {6u, 7u}) {
    const sim::Simulation s = walk(seed);
    pipeline::EstimateOptions opt;
    opt.params.heading = kinematics::HeadingReference::pelvis;
    const double clean = end_error(pipeline::estimate(s.recording, s.measured_body, opt), s.truth);
    Recording rec = s.recording;
    for (auto& x : series(rec, Segment::pelvis).samples) x.mag_S.setConstant(kNaN);
    const auto w = quality_warnings(screen_recording(rec));
    EXPECT_THAT(w, ::testing::Contains("pelvis: the magnetometer gives no value at all"));
    std::string warning;
    EXPECT_EQ(pipeline::resolve_heading(rec, opt, &warning).params.heading, kinematics::HeadingReference::per_sensor);
    EXPECT_THAT(warning, ::testing::HasSubstr("--heading pelvis needs every magnetometer, and pelvis gives no value"));
    const double silent = end_error(pipeline::estimate(rec, s.measured_body, opt), s.truth);
    pipeline::EstimateOptions per_sensor;
    const double own = end_error(pipeline::estimate(rec, s.measured_body, per_sensor), s.truth);
    std::printf("seed %llu: --heading pelvis end error clean %.3f m, pelvis magnetometer silent %.3f m\n",
                static_cast<unsigned long long>(seed), clean, silent);
    EXPECT_DOUBLE_EQ(silent, own) << "the per-sensor headings, not a common frame the pelvis cannot give";
  }
}

}  // namespace
}  // namespace mmocap
