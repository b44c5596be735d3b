#pragma once
// --heading pelvis without a pelvis magnetometer (docs/RELIABILITY.md, "Degraded data"): the pelvis heading is one
// common earth frame only where every body sensor's magnetometer measures the same field. Where one of them gives
// no value at all there is no such frame (that filter's heading is its gyroscope's alone), and each sensor's own
// heading (per_sensor) is used instead.

#include <string>

#include "mmocap/core/recording.hpp"
#include "mmocap/pipeline/estimate.hpp"

namespace mmocap::pipeline {

// The options as estimate_both runs them, and (in `warning`, when given) the sentence that says what changed;
// `warning` is left empty when nothing changed.
EstimateOptions resolve_heading(const Recording& rec, const EstimateOptions& options, std::string* warning = nullptr);

}  // namespace mmocap::pipeline
