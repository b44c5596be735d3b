#include "mmocap/pipeline/estimate_recording.hpp"

#include "mmocap/calibration/mounting.hpp"
#include "mmocap/core/error.hpp"
#include "mmocap/pipeline/feet_estimate.hpp"
#include "mmocap/pipeline/gap_bridge.hpp"
#include "mmocap/pipeline/heading_fallback.hpp"

namespace mmocap::pipeline {

std::optional<Method> find_method(std::string_view text) {
  if (text == "zupt") return Method::zupt;
  if (text == "paper") return Method::paper;
  if (text == "int") return Method::int_baseline;
  return std::nullopt;
}

void check_options_fit(const Recording& header, const EstimateOptions& options) {
  const char* feet_option = options.params.swing_smoother.enabled ? "--swing-smoother (swing_smoother.enabled)"
                            : options.params.zupt_smoother.enabled ? "--zupt-filter (zupt_smoother.enabled)"
                                                                   : nullptr;
  if (feet_option != nullptr && find_sensor_set(header).configuration == SensorConfiguration::full_suit) {
    throw InputError(header.source + ": " + feet_option + " corrects the feet-alone strapdowns; this recording is a "
                     "full suit, whose feet the leg chain anchors (leave it out, or estimate the feet alone)");
  }
}

RecordingEstimate estimate_recording(const Recording& rec, const Body* body, const EstimateOptions& options) {
  check_options_fit(rec, options);
  RecordingEstimate out;
  out.sensors = find_sensor_set(rec);
  if (out.sensors.configuration == SensorConfiguration::unsupported) {
    throw InputError(rec.source + ": can estimate " + what_can_be_estimated(out.sensors));
  }
  if (out.sensors.configuration != SensorConfiguration::full_suit) {
    FeetEstimate feet = estimate_feet(rec, body, feet_options(options));
    out.trajectory = std::move(feet.trajectory);
    out.feet_only = true;
    out.feet_apart_known = feet.feet_apart_known;
    return out;
  }
  if (body == nullptr) {
    throw InputError(rec.source + ": a full suit: a body file is needed (segment lengths for the chain)");
  }
  out.mountings_calibrated = !body->has_all_mountings();
  const Body complete = complete_mountings(*body, rec);
  std::string heading_warning;
  const EstimateOptions resolved = resolve_heading(rec, options, &heading_warning);
  if (!heading_warning.empty()) out.warnings.push_back(heading_warning);
  if (resolved.params.bridge_gaps) {
    for (std::string& note : gap_bridge_notes(rec)) out.warnings.push_back(std::move(note));
  }
  out.trajectory = estimate(rec, complete, resolved);
  return out;
}

}  // namespace mmocap::pipeline
