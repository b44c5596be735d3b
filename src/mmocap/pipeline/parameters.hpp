#pragma once
// The pipeline's tunable numbers by name, for `estimate --param NAME=VALUE` and the report's settings:
// "<stage>.<field>", SI units as in the stage's header (kinematics/body_kinematics.hpp for the sole,
// gait/gait_pattern.hpp, gait/support_leg.hpp, displacement/displacement.hpp, foot_ins.hpp, foot_anchoring.hpp).

#include <string>
#include <string_view>
#include <vector>

#include "mmocap/core/parameter_range.hpp"
#include "mmocap/pipeline/estimate.hpp"
#include "mmocap/pipeline/pipeline.hpp"

namespace mmocap::pipeline {

// Sets one parameter; throws InputError naming `where` and listing the names where `name` is unknown, or naming
// the parameter and its allowed range where `value` is NaN, infinite or outside it.
void set_parameter(PipelineParams& params, std::string_view name, double value, const std::string& where);

// The same for everything an estimate runs with, as `--param` takes it: "ckf.NAME" sets the orientation
// filters' parameter NAME (orientation/ckf.hpp), any other name the pipeline's. An unknown name lists both kinds.
void set_parameter(EstimateOptions& options, std::string_view name, double value, const std::string& where);

// Throws InputError (naming `where`, the parameter and its range) unless every named parameter is in its range.
// Pipeline's constructor runs it, so a struct filled in code is checked as `--param` is.
void validate(const PipelineParams& params, const std::string& where);

// Every parameter with its value, a note on what it is (unit included) and its allowed range, in a stable order.
struct Parameter {
  std::string name;
  double value = 0;
  std::string note;
  ParameterRange range;
};
std::vector<Parameter> parameters(const PipelineParams& params);

// Every name set_parameter takes, in the same order.
std::vector<std::string> parameter_names();

}  // namespace mmocap::pipeline
