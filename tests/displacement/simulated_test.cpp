// The whole method (orientation filters included) on the simulator's scenarios: the targets as tests,
// with fixed seeds. Each trial takes a fraction of a second.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "mmocap/core/statistics.hpp"
#include "mmocap/displacement/foot_ins.hpp"
#include "mmocap/evaluation/jumps.hpp"
#include "mmocap/evaluation/metrics.hpp"
#include "mmocap/pipeline/estimate.hpp"
#include "mmocap/report/reproduce.hpp"
#include "mmocap/simulation/motion.hpp"
#include "mmocap/simulation/simulate.hpp"
#include "test_paths.hpp"

namespace mmocap::pipeline {
namespace {

struct Result {
  evaluation::Metrics ours, integration;
  evaluation::JumpCounts jumps;
};

Result run(sim::Scenario scenario, std::uint64_t seed) {
  sim::SimulationConfig cfg;
  cfg.scenario = scenario;
  cfg.seed = seed;
  cfg.noise = sim::NoisePreset::mems;
  const sim::Simulation s = sim::simulate(cfg);
  const EstimatePair est = estimate_both(s.recording, s.measured_body);
  return {evaluation::evaluate(est.paper, s.truth), evaluation::evaluate(est.int_baseline, s.truth),
          evaluation::match_jumps(est.paper, s.truth)};
}

class Seeds : public ::testing::TestWithParam<std::uint64_t> {};

TEST_P(Seeds, EveryJumpIsDetectedAndTracked) {
  for (sim::Scenario sc : {sim::Scenario::jump_vertical, sim::Scenario::jump_forward}) {
    const Result r = run(sc, GetParam());
    SCOPED_TRACE(std::string(sim::name(sc)) + " seed " + std::to_string(GetParam()));
    EXPECT_GT(r.jumps.truth, 0u);
    EXPECT_EQ(r.jumps.detected, r.jumps.truth);
    EXPECT_EQ(r.jumps.false_jumps, 0u);
    for (int a = 0; a < 3; ++a) EXPECT_LT(r.ours.rmse_m[a], 0.06) << "axis " << a;
    EXPECT_GT(r.integration.rmse_3d_m, 5.0 * r.ours.rmse_3d_m);
    // Push-off from the countermovement on, landing until the body is back up (70 % before both were done).
    ASSERT_TRUE(r.ours.phase_agreement);
    EXPECT_GE(*r.ours.phase_agreement, 0.88);
  }
}

TEST_P(Seeds, NoSquatIsAJump) {
  const Result r = run(sim::Scenario::squat, GetParam());
  EXPECT_EQ(r.jumps.truth, 0u);
  EXPECT_EQ(r.jumps.false_jumps, 0u);
  EXPECT_LT(r.ours.rmse_3d_m, 0.03);
}

TEST_P(Seeds, WalkingSupportAgreesWithTheTruth) {
  const Result r = run(sim::Scenario::walk_line, GetParam());
  ASSERT_TRUE(r.ours.support_agreement);
  EXPECT_GE(*r.ours.support_agreement, 0.98);
  EXPECT_EQ(r.jumps.false_jumps, 0u);
  EXPECT_LT(r.ours.rmse_horizontal_m, 0.25);
  EXPECT_GT(r.integration.rmse_horizontal_m, 10.0 * r.ours.rmse_horizontal_m);
}

INSTANTIATE_TEST_SUITE_P(Simulated, Seeds, ::testing::Values(1u, 2u, 3u));

TEST(Simulated, CompoundMovementDetectsItsJumpsAndNoOthers) {
  const Result r = run(sim::Scenario::compound, 4);
  EXPECT_EQ(r.jumps.detected, r.jumps.truth);
  EXPECT_EQ(r.jumps.false_jumps, 0u);
  EXPECT_LT(r.ours.rmse_horizontal_m, 0.15);
  ASSERT_TRUE(r.ours.support_agreement);
  EXPECT_GE(*r.ours.support_agreement, 0.98);
  ASSERT_TRUE(r.ours.phase_agreement);
  EXPECT_GE(*r.ours.phase_agreement, 0.90);  // 0.84 with the paper's BoJ and a landing that ended at still feet
}

TEST(Reproduce, PrintsTheThreeTablesInThePapersLayout) {
  report::ReproduceOptions o;
  o.trials = 1;
  o.squats = false;
  const auto ex = report::run_reproduce(o);
  ASSERT_EQ(ex.size(), 4u);
  EXPECT_EQ(ex[0].axes, 2);
  const std::string text = report::format_tables(ex, o);
  for (const char* s : {"Table I:", "Table II (a)", "Table II (b)", "Table III", "Est(m)", "INT(m)", "Est+ZUPT(m)", "support leg agrees",
                        "phase label agrees"}) {
    EXPECT_NE(text.find(s), std::string::npos) << s;
  }
  // INT at least ten times worse on the walk, as in the paper.
  EXPECT_GT(ex[0].trials[0].integration.rmse_m.x(), 10.0 * ex[0].trials[0].ours.rmse_m.x());
  const MeanSd m = mean_sd({1.0, 2.0, 3.0});
  EXPECT_DOUBLE_EQ(m.mean, 2.0);
  EXPECT_DOUBLE_EQ(m.sd, 1.0);
}

// The orientation filters' inclination error in walking: with ideal sensors and an exact body file the chain
// itself is exact, so what is left of the circle's error is the filters'. Their accelerometer reference is
// gravity plus the sensor's own acceleration (a 3 s low-pass in the earth frame does not remove a swinging
// leg's), which makes every stride about 1.4 % long. Removing the acceleration that the chain gives must remove
// most of that error (measured: 0.245 m -> 0.014 m horizontal on seed 1).
TEST(Simulated, AccelerationCompensationRemovesTheFiltersWalkingError) {
  sim::SimulationConfig cfg;
  cfg.scenario = sim::Scenario::walk_circle;
  cfg.seed = 1;
  cfg.noise = sim::NoisePreset::ideal;
  cfg.length_error_sd_m = 0.0;
  const sim::Simulation s = sim::simulate(cfg);
  EstimateOptions plain;
  EstimateOptions compensated;
  compensated.params.acc_compensation = true;
  const evaluation::Metrics m_plain = evaluation::evaluate(estimate(s.recording, s.measured_body, plain), s.truth);
  const evaluation::Metrics m_comp =
      evaluation::evaluate(estimate(s.recording, s.measured_body, compensated), s.truth);
  EXPECT_GT(m_plain.rmse_horizontal_m, 0.1);
  EXPECT_LT(m_comp.rmse_horizontal_m, 0.04);
  EXPECT_LT(m_comp.rmse_horizontal_m, 0.25 * m_plain.rmse_horizontal_m);
  ASSERT_TRUE(m_comp.support_agreement);
  EXPECT_GE(*m_comp.support_agreement, 0.98);
}


// Forward jumps on seeds the table does not use (11-20): the take-off velocity is mostly the integrated
// acceleration over the push-off (velocity_bandwidth_hz 1), not the chain's, whose legs are as long as the body
// file's. Mean X RMSE at most the 0.03 m (measured 0.024; with the chain's velocity, 2 Hz, 0.034).
TEST(Simulated, ForwardJumpsOnHeldOutSeedsMeetTheTarget) {
  double sum = 0.0;
  for (std::uint64_t seed = 11; seed <= 20; ++seed) sum += run(sim::Scenario::jump_forward, seed).ours.rmse_m.x();
  EXPECT_LT(sum / 10.0, 0.03);
}

// The walking-circle target (X / Y at most the paper's 0.11 / 0.14 m), met by the chain re-anchored on the
// feet (--method zupt) with the causal filters, the default sensor errors and a 1 cm tape-measure error: two
// seeds (reproduce's five: 0.035 / 0.025 m). The paper's method alone misses Y (0.16 m; docs/METHOD.md).
TEST(Simulated, WalkingCircleWithTheFeetAsAnchorsMeetsThePapersNumbers) {
  for (std::uint64_t seed : {1u, 2u}) {
    sim::SimulationConfig cfg;
    cfg.scenario = sim::Scenario::walk_circle;
    cfg.options.radius_m = 10.0;
    cfg.seed = seed;
    cfg.noise = sim::NoisePreset::mems;
    const sim::Simulation s = sim::simulate(cfg);
    const evaluation::Metrics m = evaluation::evaluate(estimate_both(s.recording, s.measured_body).zupt, s.truth);
    SCOPED_TRACE("seed " + std::to_string(seed));
    EXPECT_LT(m.rmse_m.x(), 0.11);
    EXPECT_LT(m.rmse_m.y(), 0.14);
    EXPECT_GT(m.distance_m, 55.0);
  }
}

// The foot strapdown holds its position while the foot stands, so its stillness test must not pass a foot that
// still rolls. Fed the simulator's true foot orientation and ideal sensors around the circle, every stance must
// stay within 5 cm of the true sensor position (with the earlier 1.0 rad/s and 0.8 m/s^2 thresholds: 0.26 m).
TEST(Simulated, FootStrapdownFollowsTheTrueFootAroundTheCircle) {
  sim::SimulationConfig cfg;
  cfg.scenario = sim::Scenario::walk_circle;
  cfg.options.radius_m = 10.0;
  cfg.noise = sim::NoisePreset::ideal;
  const sim::Simulation s = sim::simulate(cfg);
  const auto series = require_body_sensors(s.recording);
  const std::size_t k = index(Segment::foot_l);
  const Eigen::Quaterniond q_BS = *s.true_body.sensor(Segment::foot_l).q_BS;
  const Eigen::Vector3d p_B = sensor_position(s.true_body, Segment::foot_l);
  displacement::FootIns ins;
  double worst = 0.0;
  std::size_t standing = 0;
  for (std::size_t i = 0; i < s.recording.size(); ++i) {
    const double t = s.recording.time_s[i];
    const sim::BodyState b = sim::evaluate(s.plan, s.true_body, t);
    const Eigen::Vector3d p_W = b.p_W_origin[k] + b.q_WB[k] * p_B;
    const ImuSample& x = series[k]->samples[i];
    ins.update(t, b.q_WB[k] * q_BS, x.acc_S, x.gyr_S, p_W);
    if (!ins.standing()) continue;
    ++standing;
    worst = std::max(worst, (ins.position() - p_W).head<2>().norm());
  }
  EXPECT_GT(standing, s.recording.size() / 4);
  EXPECT_LT(worst, 0.05);
}

// A body file whose thighs' and shanks' frames face backward at the calibration pose (each turned by 180 degrees
// about its own z: the chain, which uses their z, is the same body). The per-sensor heading alone swings those
// legs the wrong way round, and a backward walk comes out forward (seed 1: 4.5 m horizontal RMSE); the joints'
// check turns them back within the first steps. With the frames as they should be it changes nothing.
// Interval means (the simulator's default; pinned to point samples until session 12, when this seed ended at
// 0.33 m with them, 0.109 with point samples): the joints' central-difference alpha takes it to 0.108 m, the chain
// counted as degraded for 2 s after a turn (the feet's anchoring refused the feet after it) to 0.050 m, point
// samples the same (docs/METHOD.md "The joints check").
TEST(Simulated, LegFramesFacingBackwardAtTheStartAreTurnedRoundByTheJoints) {
  sim::SimulationConfig cfg;
  cfg.scenario = sim::Scenario::walk_backward;
  cfg.seed = 2;
  cfg.noise = sim::NoisePreset::mems;
  const sim::Simulation s = sim::simulate(cfg);
  Body turned = s.measured_body;
  const Eigen::Quaterniond q_turned_B(Eigen::AngleAxisd(-std::numbers::pi, Eigen::Vector3d::UnitZ()));
  for (Segment seg : {Segment::thigh_l, Segment::thigh_r, Segment::shank_l, Segment::shank_r}) {
    SensorMounting& m = turned.sensor(seg);
    m.q_BS = q_turned_B * *m.q_BS;
    m.p_B_sensor = q_turned_B * sensor_position(s.measured_body, seg);
  }
  EstimateOptions unchecked;
  unchecked.params.joint_heading.max_agree_rad = 4.0;  // off
  const double plain = evaluation::evaluate(estimate_both(s.recording, s.measured_body).zupt, s.truth).rmse_horizontal_m;
  const double before =
      evaluation::evaluate(estimate_both(s.recording, turned, unchecked).zupt, s.truth).rmse_horizontal_m;
  const double after = evaluation::evaluate(estimate_both(s.recording, turned).zupt, s.truth).rmse_horizontal_m;
  const double plain_unchecked =
      evaluation::evaluate(estimate_both(s.recording, s.measured_body, unchecked).zupt, s.truth).rmse_horizontal_m;
  EXPECT_GT(before, 1.0);
  EXPECT_LT(after, 0.08);  // between the 0.108 without the degrade after the turn and the 0.050 with it (review12)
  EXPECT_DOUBLE_EQ(plain, plain_unchecked);
  EXPECT_LT(plain, 0.05);
}

// A walk's own dip of the root's force below the flight threshold (several samples, a foot planted: the
// figure-eight's 1.5 m turns) is no misreading, so the swing through it keeps its stride; a single sample or a
// dip with every foot turning re-bases (docs/METHOD.md, "A false flight re-bases"). Held-out seeds: when every
// false flight re-based, seed 15 was 0.072 m and seed 13 0.036 m (now 0.022 / 0.029).
TEST(Simulated, FigureEightKeepsTheStridesThroughItsOwnDips) {
  for (std::uint64_t seed : {11u, 12u, 13u, 14u, 15u}) {
    sim::SimulationConfig cfg;
    cfg.scenario = sim::Scenario::figure_eight;
    cfg.seed = seed;
    cfg.noise = sim::NoisePreset::mems;
    const sim::Simulation s = sim::simulate(cfg);
    const evaluation::Metrics m = evaluation::evaluate(estimate_both(s.recording, s.measured_body).zupt, s.truth);
    EXPECT_LT(m.rmse_horizontal_m, 0.032) << "seed " << seed;
  }
}

// CMU run 16_35 starts from standing on its left foot, and through the first 0.3 s of the run the clip's foot,
// flat (within 1 degree), slides 3 cm forward (and 3.5 cm down) while it bears the body: the chain, standing on a
// fixed contact, lags the truth by up to 0.28 m/s there, and the take-off filter carries the deficit into every
// flight after it. The foot's own strapdown, straight out of rest, sees the slide; the root moves with it
// (displacement.slide_fresh_s, docs/METHOD.md "A sliding support foot"). Seed 1, the paper's method, horizontal
// RMSE: 0.095 m without the rule, 0.052 m with it.
TEST(SimulatedSharedData, ARunsSlidingSupportFootMovesTheRootWithIt) {
  MMOCAP_NEEDS_SHARED_DATA();
  sim::SimulationConfig cfg;
  cfg.bvh_path = test::shared_data("bvh/cmu_16_35_run.bvh");
  cfg.seed = 1;
  cfg.noise = sim::NoisePreset::mems;
  const sim::Simulation s = sim::simulate(cfg);
  auto horizontal = [&](double slide_fresh_s) {
    EstimateOptions o;
    o.params.displacement.slide_fresh_s = slide_fresh_s;
    const evaluation::Metrics m = evaluation::evaluate(estimate_both(s.recording, s.measured_body, o).paper, s.truth);
    return std::hypot(m.rmse_m[0], m.rmse_m[1]);
  };
  const double with_slide = horizontal(EstimateOptions{}.params.displacement.slide_fresh_s);
  const double without = horizontal(0.0);
  std::printf("16_35 seed 1, Est horizontal: %.3f m without the slide, %.3f m with it\n", without, with_slide);
  EXPECT_LT(with_slide, 0.065);
  EXPECT_GT(without, 0.08);
}

}  // namespace
}  // namespace mmocap::pipeline
