#pragma once
// A recording in memory estimated as `mmocap estimate` does it, whatever sensors it holds
// (core/sensor_configuration.hpp): with the full suit the root's displacement (the mountings the body lacks
// calibrated from the recording's still start and first steps, calibration/mounting.hpp; --heading pelvis
// without magnetometers falling back to per-sensor, pipeline/heading_fallback.hpp; then estimate()), with the
// feet alone (one or both, with or without the pelvis) each foot's path (pipeline/feet_estimate.hpp).
// The command line, `mmocap batch` and the Python module all call this, so they give the same answer.
// Frames and units as in the trajectory (core/trajectory.hpp): W, metres, seconds.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "mmocap/core/body.hpp"
#include "mmocap/core/recording.hpp"
#include "mmocap/core/sensor_configuration.hpp"
#include "mmocap/core/trajectory.hpp"
#include "mmocap/pipeline/estimate.hpp"

namespace mmocap::pipeline {

// The methods by the names `--method` takes: "zupt", "paper", "int" (Method::int_baseline); none otherwise.
std::optional<Method> find_method(std::string_view text);

struct RecordingEstimate {
  Trajectory trajectory;
  SensorSet sensors;                  // what the recording holds, and so which estimate this is
  bool feet_only = false;             // the feet's paths (trajectory.p_W_foot), no root
  bool feet_apart_known = false;      // feet only: both feet placed by the body's hip width (stride width known)
  bool mountings_calibrated = false;  // full suit: the body lacked mountings and they came from the recording
  // What the estimate changed on its own (the heading fallback, each gap bridged), one sentence each.
  std::vector<std::string> warnings;
};

// InputError naming the recording when the options ask for what its sensors' estimate does not do (the
// feet-alone strapdowns' swing_smoother or zupt_smoother on a full suit, whose feet the chain anchors), rather
// than ignoring it. The header's sensors suffice; estimate_recording and estimate_stream call it (and `estimate`
// before it reads the body, so that this is named before a body problem).
void check_options_fit(const Recording& header, const EstimateOptions& options);

// `body` may be null for the feet alone; the full suit needs one (InputError naming the recording otherwise),
// as does a recording that can be estimated neither way (InputError saying what it can do).
RecordingEstimate estimate_recording(const Recording& rec, const Body* body, const EstimateOptions& options);

}  // namespace mmocap::pipeline
