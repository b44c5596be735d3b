// Pipeline parameters by name (pipeline/parameters.hpp), as `estimate --param` sets them.

#include "mmocap/pipeline/parameters.hpp"

#include <gtest/gtest.h>

#include "input_error.hpp"

namespace mmocap::pipeline {
namespace {

TEST(PipelineParameters, SetByName) {
  PipelineParams p;
  set_parameter(p, "foot_anchoring.observation_m", 0.3, "--param");
  set_parameter(p, "foot_ins.max_gyro_rad_s", 0.7, "--param");
  set_parameter(p, "displacement.floor_time_constant_s", 0.0, "--param");
  EXPECT_EQ(p.foot_anchoring.observation_m, 0.3);
  EXPECT_EQ(p.foot_ins.max_gyro_rad_s, 0.7);
  EXPECT_EQ(p.displacement.floor_time_constant_s, 0.0);
  EXPECT_EQ(p.foot_anchoring.drift_m_per_sqrt_s, PipelineParams{}.foot_anchoring.drift_m_per_sqrt_s);
  EXPECT_EQ(parameter_names().size(), 61u);
  EXPECT_EQ(parameters(p).size(), parameter_names().size());
  // Every name reads back what was set, in parameters()' listing.
  for (const auto& n : parameter_names()) set_parameter(p, n, 1.25, "--param");
  for (const auto& listed : parameters(p)) EXPECT_EQ(listed.value, 1.25) << listed.name;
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

}  // namespace
}  // namespace mmocap::pipeline
