#pragma once
// The pipeline's tunable numbers by name, for `estimate --param NAME=VALUE`: "<stage>.<field>", SI units as
// in the stage's header (displacement/displacement.hpp, foot_ins.hpp, foot_anchoring.hpp).

#include <string>
#include <string_view>
#include <vector>

#include "mmocap/pipeline/pipeline.hpp"

namespace mmocap::pipeline {

// Sets one parameter; throws InputError naming `where` and listing the names where `name` is unknown.
void set_parameter(PipelineParams& params, std::string_view name, double value, const std::string& where);

// Every name set_parameter takes, in a stable order.
std::vector<std::string> parameter_names();

// The value of a named parameter; throws InputError (where "parameter") for an unknown name.
double get_parameter(const PipelineParams& params, std::string_view name);

}  // namespace mmocap::pipeline
