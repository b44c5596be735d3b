#pragma once
// The named scenarios of `mmocap simulate` (issue 3), each a sequence of movements for the PlanBuilder. Every
// scenario begins with the calibration pose: at least 2 s of still, upright standing.

#include <array>
#include <cstdint>
#include <optional>
#include <string_view>

#include "mmocap/core/body.hpp"
#include "mmocap/simulation/motion.hpp"

namespace mmocap::sim {

enum class Scenario {
  stand,
  walk_line,
  walk_circle,
  walk_backward,
  side_step,  // also by its old name, walk-sideways
  jump_vertical,
  jump_forward,
  squat,
  run,
  compound,
  hops,
  hop_one_leg,
  skip,
  jumping_jacks,
  jump_rope,
  figure_eight,
  start_stop,
};

struct ScenarioInfo {
  Scenario id;
  std::string_view name;
  std::string_view description;
};

const std::array<ScenarioInfo, 17>& scenario_list();
// By name, or by a former name (walk-sideways: side-step).
std::optional<Scenario> find_scenario(std::string_view name);
std::string_view name(Scenario s);

struct ScenarioOptions {
  std::optional<double> duration_s;  // total length; movements repeat (or the walk lengthens) to fill it
  double radius_m = 10.0;            // walk-circle
  int count = 0;                     // jumps, squats, hops, ...; 0: the scenario's own (scenario_list says it)
  double speed_mps = 3.0;            // run: speed once under way, 2.5 to 5 m/s
};

// The run's speed range (m/s).
inline constexpr double kRunSpeedMin_mps = 2.5;
inline constexpr double kRunSpeedMax_mps = 5.0;

// Seconds of still upright standing at the start of every scenario.
inline constexpr double kCalibrationStill_s = 2.5;

MotionPlan build_scenario(Scenario s, const ScenarioOptions& options, const Body& true_body, std::uint64_t seed);

}  // namespace mmocap::sim
