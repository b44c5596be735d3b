// Pipeline parameters by name (pipeline/parameters.hpp), as `estimate --param` sets them.

#include "mmocap/pipeline/parameters.hpp"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "input_error.hpp"
#include "mmocap/calibration/mounting.hpp"
#include "mmocap/orientation/ckf.hpp"
#include "mmocap/orientation/estimate.hpp"
#include "mmocap/orientation/madgwick.hpp"
#include "mmocap/pipeline/pipeline.hpp"

namespace mmocap::pipeline {
namespace {

TEST(PipelineParameters, SetByName) {
  PipelineParams p;
  set_parameter(p, "foot_anchoring.observation_m", 0.3, "--param");
  set_parameter(p, "foot_ins.max_gyro_rad_s", 0.7, "--param");
  set_parameter(p, "displacement.floor_time_constant_s", 0.0, "--param");
  set_parameter(p, "joint_heading.max_agree_rad", 4.0, "--param");
  EXPECT_EQ(p.joint_heading.max_agree_rad, 4.0);
  EXPECT_EQ(p.foot_anchoring.observation_m, 0.3);
  EXPECT_EQ(p.foot_ins.max_gyro_rad_s, 0.7);
  EXPECT_EQ(p.displacement.floor_time_constant_s, 0.0);
  EXPECT_EQ(p.foot_anchoring.drift_m_per_sqrt_s, PipelineParams{}.foot_anchoring.drift_m_per_sqrt_s);
  // 100 with gait.land_confirmed_acc_mps2, foot_ins.velocity_walk_m2ps3 and joint_heading.max_unsure (session 12)
  // 101 with feet.velocity_walk_m2ps3 (session 12, the feet alone's own)
  // Session 13: 102 with feet.ckf_bias_noise, 103 with feet.acc_compensation, 104 with
  // feet.acc_compensation_gate_mps2 (the feet alone's own), 105 with gait.land_impact_mps3 (the held landing's foot
  // impact), 108 with displacement.slide_fresh_s, slide_max_rate_radps and slide_min_mps (a sliding support foot)
  EXPECT_EQ(parameter_names().size(), 108u);
  EXPECT_EQ(parameters(p).size(), parameter_names().size());
  // Every name reads back what was set (a value inside its range), in parameters()' listing.
  const auto inside = [](const ParameterRange& r) { return r.contains(0.25) ? 0.25 : -0.25; };
  for (const auto& listed : parameters(p)) set_parameter(p, listed.name, inside(listed.range), "--param");
  for (const auto& listed : parameters(p)) EXPECT_EQ(listed.value, inside(listed.range)) << listed.name;
}

TEST(PipelineParameters, EstimateOptionsTakeTheFiltersParametersAsCkfNames) {
  EstimateOptions o;
  set_parameter(o, "ckf.mag_noise", 0.6, "--param");
  set_parameter(o, "foot_ins.min_still_s", 0.1, "--param");
  EXPECT_EQ(o.orientation.ckf.mag_noise, 0.6);
  EXPECT_EQ(o.params.foot_ins.min_still_s, 0.1);
  const std::string m = test::input_error_of([&] { set_parameter(o, "nope", 1.0, "--param"); });
  EXPECT_NE(m.find("--param: unknown parameter 'nope': expected ckf.NAME"), std::string::npos) << m;
  EXPECT_NE(m.find("foot_anchoring.gate_chi2"), std::string::npos) << m;
}

TEST(PipelineParameters, AnUnknownNameListsTheKnownOnes) {
  PipelineParams p;
  const std::string m = test::input_error_of([&] { set_parameter(p, "foot_anchoring.nope", 1.0, "--param"); });
  EXPECT_NE(m.find("--param: unknown parameter 'foot_anchoring.nope': expected one of sole.heel_radius_m, "), std::string::npos) << m;
  EXPECT_NE(m.find("foot_anchoring.gate_chi2"), std::string::npos) << m;
}

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

TEST(PipelineParameters, NaNZeroNegativeOrOutOfRangeIsRefusedNamingTheParameterAndTheRange) {
  PipelineParams p;
  const double before = p.foot_anchoring.observation_m;
  std::string m = test::input_error_of([&] { set_parameter(p, "foot_anchoring.observation_m", 0.0, "--param"); });
  EXPECT_EQ(m, "--param: foot_anchoring.observation_m = 0 is not allowed: expected a finite number in (0, inf)");
  m = test::input_error_of([&] { set_parameter(p, "foot_anchoring.observation_m", kNaN, "--param"); });
  EXPECT_NE(m.find("foot_anchoring.observation_m = nan is not allowed"), std::string::npos) << m;
  m = test::input_error_of([&] { set_parameter(p, "foot_ins.min_still_s", -1.0, "--param"); });
  EXPECT_NE(m.find("foot_ins.min_still_s = -1 is not allowed: expected a finite number in (0, inf)"), std::string::npos) << m;
  m = test::input_error_of([&] { set_parameter(p, "gait.fall_slope_mps3", 500.0, "--param"); });
  EXPECT_NE(m.find("in (-inf, 0)"), std::string::npos) << m;
  m = test::input_error_of([&] { set_parameter(p, "support.still_switch", 1.5, "--param"); });
  EXPECT_NE(m.find("in [0, 1]"), std::string::npos) << m;
  m = test::input_error_of([&] { set_parameter(p, "gait.arm_hold_s", std::numeric_limits<double>::infinity(), "--param"); });
  EXPECT_NE(m.find("gait.arm_hold_s = inf is not allowed"), std::string::npos) << m;
  EXPECT_EQ(p.foot_anchoring.observation_m, before);  // a refused value is not set
  // Where 0 means "off", 0 is allowed.
  set_parameter(p, "foot_anchoring.foot_heading_prior_rad", 0.0, "--param");
  set_parameter(p, "displacement.floor_time_constant_s", -1.0, "--param");
}

TEST(PipelineParameters, TheFiltersParametersAreCheckedToo) {
  EstimateOptions o;
  std::string m = test::input_error_of([&] { set_parameter(o, "ckf.acc_noise", 0.0, "--param"); });
  EXPECT_EQ(m, "--param: ckf.acc_noise = 0 is not allowed: expected a finite number in (0, inf)");
  m = test::input_error_of([&] { set_parameter(o, "ckf.acc_noise", kNaN, "--param"); });
  EXPECT_NE(m.find("ckf.acc_noise = nan"), std::string::npos) << m;
  set_parameter(o, "ckf.tau_acc", 0.0, "--param");  // 0: no low-pass, as documented
  OrientationConfig madgwick;
  madgwick.filter = FilterKind::madgwick;
  m = test::input_error_of([&] { set_parameter(madgwick, "max_step", -0.1, "--param"); });
  EXPECT_NE(m.find("madgwick.max_step = -0.1 is not allowed"), std::string::npos) << m;
}

TEST(PipelineParameters, TheDefaultsAreValid) {
  EXPECT_NO_THROW(validate(PipelineParams{}, "PipelineParams"));
  EXPECT_NO_THROW(validate(CkfParams{}, "CkfParams"));
  EXPECT_NO_THROW(validate(body_worn_ckf_params(), "CkfParams"));
  EXPECT_NO_THROW(validate(MadgwickParams{}, "MadgwickParams"));
  EXPECT_NO_THROW(validate(MountingCalibrationParams{}, "MountingCalibrationParams"));
}

TEST(PipelineParameters, StructsFilledInCodeAreCheckedWhenAStageIsBuilt) {
  PipelineParams p;
  p.support.calm_s = kNaN;
  std::array<Eigen::Quaterniond, kSegmentCount> q_BS;
  q_BS.fill(Eigen::Quaterniond::Identity());
  std::string m = test::input_error_of([&] { Pipeline pipeline(Body{}, q_BS, p); });
  EXPECT_EQ(m, "PipelineParams: support.calm_s = nan is not allowed: expected a finite number in [0, inf)");
  CkfParams ckf;
  ckf.gyr_noise = 0.0;
  m = test::input_error_of([&] { CkfFilter filter(ckf); });
  EXPECT_EQ(m, "CkfParams: ckf.gyr_noise = 0 is not allowed: expected a finite number in (0, inf)");
  MadgwickParams madgwick;
  madgwick.beta = -1.0;
  m = test::input_error_of([&] { MadgwickFilter filter(madgwick); });
  EXPECT_NE(m.find("madgwick.beta = -1"), std::string::npos) << m;
  MountingCalibrationParams cal;
  cal.thigh_stance_pitch_rad = 2.0;
  m = test::input_error_of([&] { calibrate_mountings(Recording{}, cal); });
  EXPECT_NE(m.find("MountingCalibrationParams: thigh_stance_pitch_rad = 2 is not allowed"), std::string::npos) << m;
}

}  // namespace
}  // namespace mmocap::pipeline
