#pragma once
// The pipeline flags that estimate and report share: --smooth-orientation, --no-mag, --level-ground, --heading,
// --param.

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "mmocap/pipeline/estimate.hpp"

namespace mmocap::cli {

struct EstimateFlags {
  bool smooth = false;
  bool no_mag = false;
  bool level_ground = false;  // foot_ins.level_ground: every stance at the height of the one before
  bool swing_smoother = false;  // swing_smoother.enabled: the feet-alone strapdowns' per-stride smoother
  std::string zupt_filter = "off";  // zupt_smoother: off, smoothed (offline) or causal (the forward filter alone)
  std::string heading = "per-sensor";
  std::vector<std::string> params;  // NAME=VALUE

  // The pipeline's options with these flags applied; throws InputError naming --param for a bad one.
  pipeline::EstimateOptions options() const;
  // The flags that differ from the defaults, as typed (" --no-mag --param a=1"; quoted by `quote`).
  std::string command_line(std::string (*quote)(const std::string&)) const;
};

void add_estimate_flags(CLI::App* cmd, EstimateFlags& flags);

// One --param NAME=VALUE, split and set by pipeline::set_parameter (ckf.NAME or a pipeline name). Throws
// InputError naming `option`.
void apply_param(pipeline::EstimateOptions& options, const std::string& text, const std::string& option);

// The help text of --param, shared by the commands that take it.
extern const char* const kParamHelp;

}  // namespace mmocap::cli
