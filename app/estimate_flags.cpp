#include "estimate_flags.hpp"

#include "mmocap/core/error.hpp"
#include "mmocap/pipeline/estimate_recording.hpp"
#include "mmocap/pipeline/parameters.hpp"
#include "param_option.hpp"

namespace mmocap::cli {

pipeline::EstimateOptions EstimateFlags::options() const {
  if (zupt_filter != "off" && (level_ground || swing_smoother)) {
    throw InputError("--zupt-filter replaces the feet's per-swing corrections: it takes neither --level-ground nor "
                     "--swing-smoother (leave them out, or the filter)");
  }
  pipeline::EstimateOptions opt;
  opt.smooth_orientation = smooth;
  opt.orientation.use_mag = !no_mag;
  opt.params.foot_ins.level_ground = level_ground;
  opt.params.swing_smoother.enabled = swing_smoother;
  opt.params.zupt_smoother.enabled = zupt_filter != "off";
  opt.params.zupt_smoother.smooth = zupt_filter == "smoothed";
  for (const std::string& p : params) apply_param(opt, p, "--param");
  opt.params.heading = heading == "pelvis" ? kinematics::HeadingReference::pelvis : kinematics::HeadingReference::per_sensor;
  return opt;
}

void apply_param(pipeline::EstimateOptions& options, const std::string& text, const std::string& option) {
  const auto [name, value] = parse_param(text, option);
  pipeline::set_parameter(options, name, value, option);
}

const char* const kParamHelp =
    "Parameter NAME=VALUE in SI units, repeatable: the pipeline's sole.*, joint_heading.*, gait.*, support.*, "
    "displacement.*, foot_ins.*, swing_smoother.*, zupt_smoother.*, foot_anchoring.* (docs/METHOD.md), the feet "
    "alone's feet.* (docs/GAIT.md) and the orientation filters' ckf.* (docs/ORIENTATION.md); an unknown name lists "
    "them all";

std::string EstimateFlags::command_line(std::string (*quote)(const std::string&)) const {
  std::string cmd;
  if (smooth) cmd += " --smooth-orientation";
  if (no_mag) cmd += " --no-mag";
  if (level_ground) cmd += " --level-ground";
  if (swing_smoother) cmd += " --swing-smoother";
  if (zupt_filter != "off") cmd += " --zupt-filter " + quote(zupt_filter);
  if (heading != "per-sensor") cmd += " --heading " + quote(heading);
  for (const std::string& p : params) cmd += " --param " + quote(p);
  return cmd;
}

void add_estimate_flags(CLI::App* cmd, EstimateFlags& flags) {
  cmd->add_flag("--smooth-orientation", flags.smooth, "Offline forward-backward orientation smoother instead of the causal filter");
  cmd->add_flag("--no-mag", flags.no_mag, "Ignore the magnetometers (heading from the gyroscopes alone)");
  cmd->add_flag("--level-ground", flags.level_ground,
                "Assume level ground: each foot's stance at the height of its one before (the foot strapdowns' "
                "vertical drift taken off; a landing more than foot_ins.level_ground_max_step_m above or below its stance, "
                "a stair, keeps its height; wrong on ramps and hills)");
  cmd->add_flag("--swing-smoother", flags.swing_smoother,
                "Feet alone: correct each swing with an error-state smoother between its two stances (tilt, "
                "velocity, position, gyroscope bias; docs/GAIT.md) instead of spreading its end velocity linearly");
  cmd->add_option("--zupt-filter", flags.zupt_filter,
                  "Feet alone: one zero-velocity filter through the whole recording, updated at every stance sample "
                  "(docs/GAIT.md); smoothed: with its backward pass (offline), causal: the forward filter alone")
      ->check(CLI::IsMember({"off", "smoothed", "causal"}))
      ->capture_default_str();
  cmd->add_option("--heading", flags.heading,
                  "per-sensor: each sensor's heading from its segment facing forward at the start (the calibration "
                  "pose; for disturbed or absent magnetometers); pelvis: the pelvis' heading for all (one common field)")
      ->check(CLI::IsMember({"per-sensor", "pelvis"}))
      ->capture_default_str();
  cmd->add_option("--param", flags.params, kParamHelp);
}

}  // namespace mmocap::cli
