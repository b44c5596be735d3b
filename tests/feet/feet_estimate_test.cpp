// The feet alone: each foot's strapdown on simulated walks and runs (foot truth from the simulator), the labels,
// the strides against the true strides, and the messages for recordings the feet cannot be estimated from.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "input_error.hpp"
#include "test_paths.hpp"
#include "mmocap/core/sensor_configuration.hpp"
#include "mmocap/gait/stride_summary.hpp"
#include "mmocap/gait/strides.hpp"
#include "mmocap/io/recording_input.hpp"
#include "mmocap/pipeline/feet_estimate.hpp"
#include "mmocap/pipeline/parameters.hpp"
#include "mmocap/report/stride_tables.hpp"
#include "mmocap/simulation/simulate.hpp"

namespace mmocap {
namespace {

// The simulation with only the named sensors kept.
sim::Simulation simulate_with(sim::Scenario scenario, std::uint64_t seed, std::initializer_list<Segment> keep,
                              sim::NoisePreset noise = sim::NoisePreset::mems, const std::string& bvh_path = "") {
  sim::SimulationConfig cfg;
  cfg.scenario = scenario;
  cfg.bvh_path = bvh_path;
  cfg.seed = seed;
  cfg.noise = noise;
  cfg.rate_hz = 200.0;
  sim::Simulation s = sim::simulate(cfg);
  std::vector<SensorSeries> kept;
  for (auto& series : s.recording.sensors) {
    for (Segment seg : keep) {
      if (series.name == name(seg)) kept.push_back(std::move(series));
    }
  }
  s.recording.sensors = std::move(kept);
  return s;
}

// The true strides' lengths: each foot sensor's horizontal travel between the middles of its true contacts.
struct TrueStride {
  Side foot;
  double ic_s, length_m;  // ic_s: the first sample of the second contact
};
std::vector<TrueStride> true_strides(const Trajectory& truth) {
  std::vector<TrueStride> out;
  for (Side side : kSides) {
    const auto& c = truth.contact[index(side)];
    const auto& p = truth.p_W_foot[index(side)];
    std::vector<std::pair<std::size_t, std::size_t>> contacts;  // first and middle sample
    for (std::size_t i = 0; i < c.size();) {
      if (!c[i]) {
        ++i;
        continue;
      }
      const std::size_t a = i;
      while (i < c.size() && c[i]) ++i;
      contacts.emplace_back(a, (a + i - 1) / 2);
    }
    for (std::size_t k = 1; k < contacts.size(); ++k) {
      const Eigen::Vector3d d = p[contacts[k].second] - p[contacts[k - 1].second];
      const double length = std::hypot(d.x(), d.y());
      if (length > 0.05) out.push_back({side, truth.time_s[contacts[k].first], length});
    }
  }
  return out;
}

// The stride lengths against the truth's, over the strides matched by their initial contact (within 0.25 s).
struct StrideComparison {
  std::size_t matched = 0, truth = 0;
  double total_error = 0.0;       // |sum ours - sum truth| / sum truth
  double max_rel_error = 0.0;     // worst single stride
  double mean_abs_error_m = 0.0;  // mean |ours - truth| over the matched strides, m (0 with none matched)
};
StrideComparison compare(const std::vector<gait::Stride>& ours, const std::vector<TrueStride>& truth) {
  StrideComparison c;
  c.truth = truth.size();
  double sum_ours = 0, sum_truth = 0, sum_abs = 0;
  for (const TrueStride& t : truth) {
    for (const gait::Stride& s : ours) {
      if (s.foot != t.foot || std::abs(s.ic_s - t.ic_s) > 0.25) continue;
      ++c.matched;
      sum_ours += s.length_m;
      sum_truth += t.length_m;
      c.max_rel_error = std::max(c.max_rel_error, std::abs(s.length_m - t.length_m) / t.length_m);
      sum_abs += std::abs(s.length_m - t.length_m);
      break;
    }
  }
  c.total_error = sum_truth > 0 ? std::abs(sum_ours - sum_truth) / sum_truth : 1.0;
  c.mean_abs_error_m = c.matched > 0 ? sum_abs / static_cast<double>(c.matched) : 0.0;
  return c;
}

TEST(SensorConfiguration, NamesWhatItFound) {
  Recording rec;
  rec.sensors.push_back({"foot_r", false, {}});
  EXPECT_EQ(find_sensor_set(rec).configuration, SensorConfiguration::one_foot);
  EXPECT_EQ(describe(find_sensor_set(rec)), "one foot (foot_r)");
  rec.sensors.push_back({"foot_l", false, {}});
  EXPECT_EQ(find_sensor_set(rec).configuration, SensorConfiguration::feet);
  rec.sensors.push_back({"pelvis", false, {}});
  EXPECT_EQ(find_sensor_set(rec).configuration, SensorConfiguration::pelvis_feet);
  rec.sensors.push_back({"thigh_l", false, {}});
  const SensorSet odd = find_sensor_set(rec);
  EXPECT_EQ(odd.configuration, SensorConfiguration::unsupported);
  EXPECT_NE(what_can_be_estimated(odd).find("missing shank_l, thigh_r, shank_r"), std::string::npos);
}

// The swing's velocity error as a random walk plus the trapezoid's miss (foot_ins.velocity_walk_m2ps3) is the feet
// alone's default and not the seven-sensor chain's: every feet-alone path (FeetOptions{}, feet_options() of the
// command line's options) takes feet.velocity_walk_m2ps3, whatever foot_ins.velocity_walk_m2ps3 (the chain's) says.
TEST(FeetAlone, TakeTheirOwnVelocityWalkAndTheChainKeepsFootIns) {
  pipeline::EstimateOptions suit;
  EXPECT_EQ(suit.params.foot_ins.velocity_walk_m2ps3, 0.0);
  EXPECT_EQ(suit.params.feet.velocity_walk_m2ps3, 0.027);
  EXPECT_EQ(pipeline::FeetOptions{}.foot_ins.velocity_walk_m2ps3, 0.027);
  EXPECT_EQ(pipeline::feet_options(suit).foot_ins.velocity_walk_m2ps3, 0.027);
  pipeline::set_parameter(suit, "foot_ins.velocity_walk_m2ps3", 0.5, "--param");
  EXPECT_EQ(pipeline::feet_options(suit).foot_ins.velocity_walk_m2ps3, 0.027);
  pipeline::set_parameter(suit, "feet.velocity_walk_m2ps3", 0.0, "--param");
  EXPECT_EQ(pipeline::feet_options(suit).foot_ins.velocity_walk_m2ps3, 0.0);
  EXPECT_EQ(suit.params.foot_ins.velocity_walk_m2ps3, 0.5);
  // The feet's orientation filter takes feet.ckf_bias_noise (2e-6), whatever ckf.bias_noise (the chain's) says.
  EXPECT_EQ(suit.orientation.ckf.bias_noise, 2e-5);
  EXPECT_EQ(pipeline::FeetOptions{}.orientation.ckf.bias_noise, 2e-6);
  EXPECT_EQ(pipeline::feet_options(suit).orientation.ckf.bias_noise, 2e-6);
  pipeline::set_parameter(suit, "ckf.bias_noise", 1e-4, "--param");
  EXPECT_EQ(pipeline::feet_options(suit).orientation.ckf.bias_noise, 2e-6);
  pipeline::set_parameter(suit, "feet.ckf_bias_noise", 0.0, "--param");
  EXPECT_EQ(pipeline::feet_options(suit).orientation.ckf.bias_noise, 0.0);
  EXPECT_EQ(suit.orientation.ckf.bias_noise, 1e-4);
  // The foot's own acceleration taken off before its filter: off by default, and then the feet are not streamed.
  EXPECT_EQ(pipeline::FeetOptions{}.acc_compensation, 0.0);
  pipeline::set_parameter(suit, "feet.acc_compensation", 1.0, "--param");
  EXPECT_EQ(pipeline::feet_options(suit).acc_compensation, 1.0);
  // Its gate: a swing sample more than 1 g off g after the compensation keeps its reading (docs/GAIT.md).
  EXPECT_EQ(pipeline::FeetOptions{}.acc_compensation_gate_mps2, 9.81);
  pipeline::set_parameter(suit, "feet.acc_compensation_gate_mps2", 5.0, "--param");
  EXPECT_EQ(pipeline::feet_options(suit).acc_compensation_gate_mps2, 5.0);
  // The rest of foot_ins.* is the chain's and the feet's alike.
  pipeline::set_parameter(suit, "foot_ins.max_gyro_rad_s", 0.7, "--param");
  EXPECT_EQ(pipeline::feet_options(suit).foot_ins.max_gyro_rad_s, 0.7);
}

TEST(FeetAlone, SimulatedWalkStridesWithinTwoPercent) {
  for (std::uint64_t seed : {1u, 2u}) {
    const auto s = simulate_with(sim::Scenario::walk_line, seed, {Segment::foot_l, Segment::foot_r});
    const auto feet = pipeline::estimate_feet(s.recording, &s.measured_body);
    ASSERT_TRUE(feet.feet_apart_known);
    const auto& strides = feet.strides;  // with the body: feet_apart_known, stride width filled
    const auto truth = true_strides(s.truth);
    const StrideComparison c = compare(strides, truth);
    EXPECT_EQ(c.matched, truth.size()) << "seed " << seed;
    EXPECT_LT(c.total_error, 0.02) << "seed " << seed;
    EXPECT_LT(c.max_rel_error, 0.05) << "seed " << seed;
    // Labels: walking while the feet move, support from both feet, stride width about the hip width.
    std::size_t walk = 0;
    for (Phase p : feet.trajectory.phase) walk += p == Phase::walk ? 1 : 0;
    EXPECT_GT(walk, feet.trajectory.size() / 3);
    const auto summary = gait::summarize_strides(strides);
    EXPECT_NEAR(summary[1].mean, s.true_body.hip_width_m, 0.08) << "stride width";
  }
}

TEST(FeetAlone, SimulatedRunStridesWithinTwoPercent) {
  const auto s = simulate_with(sim::Scenario::run, 3, {Segment::foot_l, Segment::foot_r});
  const auto feet = pipeline::estimate_feet(s.recording, nullptr);
  const auto& strides = feet.strides;
  const auto truth = true_strides(s.truth);
  const StrideComparison c = compare(strides, truth);
  EXPECT_EQ(c.matched, truth.size());
  EXPECT_LT(c.total_error, 0.02);
  std::size_t run = 0;
  for (Phase p : feet.trajectory.phase) run += p == Phase::run ? 1 : 0;
  EXPECT_GT(run, feet.trajectory.size() / 4);
  // No stride width without the feet's start apart.
  for (const auto& st : strides) EXPECT_TRUE(std::isnan(st.width_m));
}

// A clipped reading is short of the truth: the feet alone have no chain to restore what it lost, so the landing
// takes the part of the swing's velocity error that fits the clipped axes as a step at the clipped sample
// (pipeline/feet_steps.hpp, clip_step), the rest linear in time. Readings clipped at 4.1 g on a simulated walk
// (ideal sensors: the clipping is the only error) against the same with no room for a lost impulse
// (clip_peak_max_mps2 at the range: the whole error linear, as before): 3.6 -> 2.1 mm mean (94 samples clipped,
// seed 1). Clipped at 3.6 g (235 samples, several runs a swing, the step at the last) it takes only 23 % off.
TEST(FeetAlone, AClippedSwingsLostImpulseIsAStepWhereItClipped) {
  auto s = simulate_with(sim::Scenario::walk_line, 1, {Segment::foot_l, Segment::foot_r}, sim::NoisePreset::ideal);
  constexpr double kRange = 40.0;  // m/s^2 (4.1 g: the walk's swings peak at 4.6 g)
  std::size_t clipped = 0;
  for (auto& series : s.recording.sensors) {
    for (auto& sample : series.samples) {
      clipped += sample.acc_S.cwiseAbs().maxCoeff() > kRange ? 1 : 0;
      sample.acc_S = sample.acc_S.cwiseMax(-kRange).cwiseMin(kRange);
    }
  }
  ASSERT_GT(clipped, 20u);
  const auto truth = true_strides(s.truth);
  const auto mean_error = [&](double peak_max) {
    pipeline::FeetOptions opt;
    opt.foot_ins.saturation_mps2 = kRange;
    opt.foot_ins.clip_peak_max_mps2 = peak_max;
    const StrideComparison c = compare(pipeline::estimate_feet(s.recording, nullptr, opt).strides, truth);
    EXPECT_EQ(c.matched, truth.size());
    return c.mean_abs_error_m;
  };
  const double linear = mean_error(kRange), stepped = mean_error(300.0);
  std::printf("clipped at 4.1 g: %zu samples; stride length mean abs error linear %.4f m, with the step %.4f m\n",
              clipped, linear, stepped);
  EXPECT_LT(stepped, 0.7 * linear);
}

TEST(FeetAlone, RollingFeetGetAZeroVelocityInstantPerCycle) {
  MMOCAP_NEEDS_SHARED_DATA();
  // CMU 16_15 driving the simulator: the mocap feet roll through every contact (never 50 ms under 0.5 rad/s), so
  // the still test alone stands them at the start and the end only; each contact's least-motion instant
  // (displacement/rolling_rest.hpp) ends a stride. Measured: 7 of 7 strides, 3.4 % total (docs/GAIT.md; 4.0 % with
  // zero velocity at the instants instead of the rolling foot's omega x lever arm).
  // The still test alone: with point samples foot_r never passes it (the estimate refused); with the interval
  // means (the simulator's default since session 11) it passes once more in seeds 1 and 3, which ends one stride
  // of the seven: at most one.
  const auto s = simulate_with(sim::Scenario::walk_line, 1, {Segment::foot_l, Segment::foot_r}, sim::NoisePreset::mems,
                               test::shared_data("bvh/cmu_16_15_walk.bvh"));
  const auto truth = true_strides(s.truth);
  pipeline::FeetOptions still_test_only;
  still_test_only.rolling_rest.reset();
  const std::string refusal =
      test::input_error_of([&] { pipeline::estimate_feet(s.recording, nullptr, still_test_only); });
  ASSERT_EQ(refusal, "no error");
  EXPECT_LE(compare(pipeline::estimate_feet(s.recording, nullptr, still_test_only).strides, truth).matched, 1u);
  const auto feet = pipeline::estimate_feet(s.recording, nullptr);
  const StrideComparison c = compare(feet.strides, truth);
  EXPECT_EQ(c.matched, truth.size());
  EXPECT_LT(c.total_error, 0.04);
}

TEST(FeetAlone, AContactTheFootNeverLeftMakesNoStride) {
  MMOCAP_NEEDS_SHARED_DATA();
  // CMU 131_01 (start, walk, stop) driving the simulator: the left foot stays in one contact from 4.0 to 7.2 s
  // while its mocap orientation turns at up to 17 rad/s; the least-motion instants there were five "strides" of
  // 5-11 cm, which took the matches of true strides, and the right foot's swing dips twice, so its IC came at the
  // first rise, 0.39 s early. Now the stances closer than a decimetre are one, the IC follows the last dip: all 9
  // true strides are matched (were 7), the right one landing at 7.17 s within 0.15 s (docs/GAIT.md).
  const auto s = simulate_with(sim::Scenario::walk_line, 1, {Segment::foot_l, Segment::foot_r}, sim::NoisePreset::mems,
                               test::shared_data("bvh/cmu_131_01_start_walk_stop_meters.bvh"));
  const auto feet = pipeline::estimate_feet(s.recording, nullptr);
  const auto truth = true_strides(s.truth);
  ASSERT_EQ(truth.size(), 9u);
  EXPECT_EQ(compare(feet.strides, truth).matched, truth.size());
  std::size_t left_inside = 0;
  for (const gait::Stride& st : feet.strides) {
    EXPECT_GE(st.length_m, 0.1);
    if (st.foot == Side::left && st.start_s > 4.2 && st.end_s < 7.2) ++left_inside;
  }
  EXPECT_LE(left_inside, 1u);  // one of 0.106 m stays (docs/GAIT.md)
  for (const TrueStride& t : truth) {
    if (t.foot != Side::right || std::abs(t.ic_s - 7.165) > 0.01) continue;
    bool found = false;
    for (const gait::Stride& st : feet.strides) {
      found = found || (st.foot == Side::right && std::abs(st.ic_s - t.ic_s) < 0.15);
    }
    EXPECT_TRUE(found);
  }
}

TEST(FeetAlone, RunningFootsInitialContactIsItsImpact) {
  MMOCAP_NEEDS_SHARED_DATA();
  // CMU 09_03 (a run) driving the simulator: the left foot's second contact is found only as its least-motion
  // instant, and the stride's IC is the touch-down's impact before it (the sagittal rate's first rise after the
  // mid-swing was 0.3 s early: 0 of 2 strides matched; docs/GAIT.md).
  const auto s = simulate_with(sim::Scenario::walk_line, 1, {Segment::foot_l, Segment::foot_r}, sim::NoisePreset::mems,
                               test::shared_data("bvh/cmu_09_03_run.bvh"));
  const auto feet = pipeline::estimate_feet(s.recording, nullptr);
  const auto truth = true_strides(s.truth);
  // The clip comes to rest in its last contact, the left foot's (docs/SIMULATOR.md: a clock that changes in
  // the air would make a flight that is not ballistic), so the truth has the left stride only.
  ASSERT_EQ(truth.size(), 1u);
  EXPECT_EQ(truth[0].foot, Side::left);
  const StrideComparison c = compare(feet.strides, truth);
  EXPECT_EQ(c.matched, 1u);
  EXPECT_LT(c.total_error, 0.02);
  for (const gait::Stride& st : feet.strides) {
    if (st.foot == Side::left && std::abs(st.ic_s - truth[0].ic_s) < 0.25) {
      EXPECT_LT(st.ic_s, truth[0].ic_s) << "the impact comes before the clip's kinematic contact label";
      EXPECT_GT(st.ic_s, truth[0].ic_s - 0.15);
    }
  }
}

// The foot's own acceleration taken off before its orientation filter (feet.acc_compensation, opt-in; docs/GAIT.md):
// on x-io's short loop, which ends where it started, the filter's tilt in the swings no longer turns the forward
// acceleration into a climb (0.078 m from the start with it, 0.418 m without). A sign or frame error in the
// compensation would leave the loop open.
TEST(FeetAloneSharedData, TakingTheFootsOwnAccelerationOffClosesXiosShortLoop) {
  MMOCAP_NEEDS_SHARED_DATA();
  RecordingInput in;
  in.paths = {test::shared_data("feet/xio-gait-tracking/short_walk.csv")};
  in.format = guess_recording_format(in.paths, "");
  const Recording rec = read_recording_input(in);
  const auto end_from_start = [&](double share) {
    pipeline::FeetOptions options;
    options.acc_compensation = share;
    const Trajectory t = pipeline::estimate_feet(rec, nullptr, options).trajectory;
    for (Side side : kSides) {
      if (t.has_foot(side)) return (t.p_W_foot[index(side)].back() - t.p_W_foot[index(side)].front()).norm();
    }
    return std::numeric_limits<double>::infinity();
  };
  const double off = end_from_start(0.0), on = end_from_start(1.0);
  EXPECT_LT(on, 0.15) << "without: " << off << " m";
  EXPECT_LT(on, 0.5 * off);
}

TEST(FeetAlone, OneFootWritesItsPathAndContactOnly) {
  const auto s = simulate_with(sim::Scenario::walk_line, 4, {Segment::foot_l});
  const auto feet = pipeline::estimate_feet(s.recording, nullptr);
  const Trajectory& t = feet.trajectory;
  EXPECT_TRUE(t.has_foot(Side::left));
  EXPECT_FALSE(t.has_foot(Side::right));
  EXPECT_FALSE(t.has_root());
  EXPECT_TRUE(t.support.empty());
  EXPECT_EQ(t.contact[index(Side::left)].size(), t.size());
  EXPECT_EQ(t.q_WB[index(Segment::foot_l)].size(), t.size());
  // W's X is the walk's direction: the foot ends ahead, not aside.
  const Eigen::Vector3d end = t.p_W_foot[0].back();
  EXPECT_GT(end.x(), 5.0);
  EXPECT_LT(std::abs(end.y()), 0.05 * end.x());
}

TEST(FeetAlone, AZeroVelocitySmootherOverItsMemoryBudgetIsRefusedNamingTheWayOut) {
  const auto s = simulate_with(sim::Scenario::walk_line, 4, {Segment::foot_l});
  pipeline::FeetOptions options;
  options.zupt_smoother.enabled = true;
  options.max_zupt_smoother_bytes = 1e6;  // the walk's ~3,000 samples take ~7 MB with the backward pass
  const std::string e = test::input_error_of([&] { pipeline::estimate_feet(s.recording, nullptr, options); });
  EXPECT_NE(e.find("foot_l: the zero-velocity filter with its backward pass"), std::string::npos) << e;
  EXPECT_NE(e.find("--zupt-filter causal"), std::string::npos) << e;
  options.zupt_smoother.smooth = false;  // the forward filter alone: ~0.1 kB a sample fits
  EXPECT_EQ(test::input_error_of([&] { pipeline::estimate_feet(s.recording, nullptr, options); }), "no error");
}

TEST(FeetAlone, NoStanceIsAClearError) {
  // A foot sensor that keeps turning (1 rad/s about z): never still, so its strapdown has nothing to anchor on.
  Recording rec;
  rec.source = "spin.csv";
  SensorSeries foot{"foot_r", false, {}};
  for (int i = 0; i < 1000; ++i) {
    rec.time_s.push_back(0.01 * i);
    ImuSample x;
    x.acc_S = Eigen::Vector3d(0, 0, 9.81);
    x.gyr_S = Eigen::Vector3d(0, 0, i < 20 ? 0.0 : 1.0);
    foot.samples.push_back(x);
  }
  rec.sensors.push_back(foot);
  const std::string e = test::input_error_of([&] { pipeline::estimate_feet(rec, nullptr); });
  EXPECT_NE(e.find("spin.csv: foot_r: the foot moves but never stands still"), std::string::npos) << e;
  EXPECT_NE(e.find("no stance to anchor"), std::string::npos) << e;
  Recording none;
  none.source = "none.csv";
  none.sensors.push_back({"pelvis", false, {}});
  EXPECT_NE(test::input_error_of([&] { pipeline::estimate_feet(none, nullptr); }).find("no foot sensor"),
            std::string::npos);
}

TEST(StrideSummary, MeanSdCvAndAsymmetry) {
  std::vector<gait::Stride> strides(4);
  const double lengths[] = {1.0, 1.2, 1.1, 1.3};  // left, right, left, right
  for (int i = 0; i < 4; ++i) {
    strides[i].foot = i % 2 == 0 ? Side::left : Side::right;
    strides[i].length_m = lengths[i];
  }
  const auto p = gait::summarize_strides(strides)[0];
  EXPECT_EQ(p.name, "stride_length_m");
  EXPECT_EQ(p.count, 4u);
  EXPECT_NEAR(p.mean, 1.15, 1e-12);
  EXPECT_NEAR(p.sd, std::sqrt((0.0225 + 0.0025 + 0.0025 + 0.0225) / 3.0), 1e-12);
  EXPECT_NEAR(p.cv, p.sd / 1.15, 1e-12);
  EXPECT_NEAR(p.mean_left, 1.05, 1e-12);
  EXPECT_NEAR(p.mean_right, 1.25, 1e-12);
  EXPECT_NEAR(p.asymmetry, 0.2 / 1.15, 1e-12);
}

TEST(StrideTables, SummaryAndRowsAsTheReportAndGaitShowThem) {
  std::vector<gait::Stride> strides(3);
  const double lengths[] = {1.0, 1.2, 1.1};  // left, right, left
  for (int i = 0; i < 3; ++i) {
    strides[i].foot = i % 2 == 0 ? Side::left : Side::right;
    strides[i].length_m = lengths[i];
    strides[i].start_s = i;
  }
  const report::Table summary = report::stride_summary_table(strides);
  EXPECT_EQ(summary.caption, "3 strides (2 left, 1 right)");
  ASSERT_EQ(summary.rows.size(), gait::stride_parameter_columns().size());
  // stride_length_m: mean 1.1, SD 0.1, CV 9.1 %, left 1.05, right 1.2, asymmetry 0.15 / 1.125 = 13.3 %.
  EXPECT_EQ(summary.rows[0], (std::vector<std::string>{"stride_length_m", "1.100", "0.100", "9.1", "1.050", "1.200", "13.3"}));
  EXPECT_EQ(summary.rows[1][1], "-");  // stride width unknown: NaN in every stride
  const report::Table rows = report::stride_rows_table(strides);
  ASSERT_EQ(rows.rows.size(), 3u);
  for (const auto& r : rows.rows) EXPECT_EQ(r.size(), rows.header.size());
  EXPECT_EQ(rows.rows[1][0], "right");
  // As text: the header and each row on a line of their own, columns aligned on their right edge.
  const std::string text = report::table_text(summary);
  EXPECT_NE(text.find("3 strides (2 left, 1 right)\nparameter "), std::string::npos) << text;
  EXPECT_NE(text.find("stride_length_m 1.100 0.100"), std::string::npos) << text;
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 2 + static_cast<long>(summary.rows.size()));
}

}  // namespace
}  // namespace mmocap
