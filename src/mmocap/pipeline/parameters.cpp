#include "mmocap/pipeline/parameters.hpp"

#include <array>

#include "mmocap/core/error.hpp"

namespace mmocap::pipeline {

namespace {

struct Field {
  std::string_view name;
  double& (*get)(PipelineParams&);
};

constexpr std::array kFields = {
    Field{"displacement.floor_time_constant_s", [](PipelineParams& p) -> double& { return p.displacement.floor_time_constant_s; }},
    Field{"displacement.velocity_bandwidth_hz", [](PipelineParams& p) -> double& { return p.displacement.velocity_bandwidth_hz; }},
    Field{"foot_ins.max_gyro_rad_s", [](PipelineParams& p) -> double& { return p.foot_ins.max_gyro_rad_s; }},
    Field{"foot_ins.max_acc_deviation_m_s2", [](PipelineParams& p) -> double& { return p.foot_ins.max_acc_deviation_m_s2; }},
    Field{"foot_ins.min_still_s", [](PipelineParams& p) -> double& { return p.foot_ins.min_still_s; }},
    Field{"foot_ins.max_swing_s", [](PipelineParams& p) -> double& { return p.foot_ins.max_swing_s; }},
    Field{"foot_ins.gravity_time_constant_s", [](PipelineParams& p) -> double& { return p.foot_ins.gravity_time_constant_s; }},
    Field{"foot_anchoring.drift_m_per_sqrt_s", [](PipelineParams& p) -> double& { return p.foot_anchoring.drift_m_per_sqrt_s; }},
    Field{"foot_anchoring.bias_prior_m", [](PipelineParams& p) -> double& { return p.foot_anchoring.bias_prior_m; }},
    Field{"foot_anchoring.scale_prior", [](PipelineParams& p) -> double& { return p.foot_anchoring.scale_prior; }},
    Field{"foot_anchoring.scale_per_sqrt_s", [](PipelineParams& p) -> double& { return p.foot_anchoring.scale_per_sqrt_s; }},
    Field{"foot_anchoring.foot_heading_prior_rad", [](PipelineParams& p) -> double& { return p.foot_anchoring.foot_heading_prior_rad; }},
    Field{"foot_anchoring.observation_m", [](PipelineParams& p) -> double& { return p.foot_anchoring.observation_m; }},
    Field{"foot_anchoring.gate_chi2", [](PipelineParams& p) -> double& { return p.foot_anchoring.gate_chi2; }},
};

}  // namespace

void set_parameter(PipelineParams& params, std::string_view name, double value, const std::string& where) {
  for (const auto& f : kFields) {
    if (f.name == name) {
      f.get(params) = value;
      return;
    }
  }
  std::string names;
  for (const auto& n : parameter_names()) names += (names.empty() ? "" : ", ") + n;
  fail_input(where, 0, "unknown parameter '" + std::string(name) + "': expected one of " + names);
}

double get_parameter(const PipelineParams& params, std::string_view name) {
  PipelineParams copy = params;  // the table's accessors take a mutable struct
  for (const auto& f : kFields) {
    if (f.name == name) return f.get(copy);
  }
  fail_input("parameter", 0, "unknown parameter '" + std::string(name) + "'");
}

std::vector<std::string> parameter_names() {
  std::vector<std::string> out;
  for (const auto& f : kFields) out.emplace_back(f.name);
  return out;
}

}  // namespace mmocap::pipeline
