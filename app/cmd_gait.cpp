// mmocap gait REC [--body BODY.json] -o STRIDES.csv: one row per stride and foot (docs/GAIT.md), from the feet
// alone or from the full suit's foot sensors, with the summary printed.

#include <fmt/format.h>

#include <cmath>
#include <optional>

#include "body_option.hpp"
#include "commands.hpp"
#include "estimate_flags.hpp"
#include "mmocap/core/error.hpp"
#include "mmocap/core/sensor_configuration.hpp"
#include "mmocap/io/body_json.hpp"
#include "mmocap/io/output_file.hpp"
#include "mmocap/report/stride_csv.hpp"
#include "mmocap/report/stride_tables.hpp"
#include "mmocap/io/trajectory_csv.hpp"
#include "mmocap/pipeline/feet_estimate.hpp"
#include "recording_options.hpp"

namespace mmocap::cli {

namespace {

struct GaitConfig {
  RecordingOptions recording;
  std::string body;
  std::string output;
  std::string trajectory;
  bool force = false;
  bool allow_any_body = false;
  EstimateFlags flags;
};

void run_gait(const GaitConfig& c) {
  for (const std::string& out : {c.output, c.trajectory}) {
    if (!out.empty()) check_can_write(out, c.force);  // refuse before the work, not after
  }
  const pipeline::EstimateOptions opt = c.flags.options();
  const Recording rec = c.recording.load();
  const SensorSet set = find_sensor_set(rec);
  if (!set.has(Segment::foot_l) && !set.has(Segment::foot_r)) {
    throw InputError(rec.source + ": no foot sensor (foot_l, foot_r): the stride parameters come from the feet");
  }
  std::optional<Body> body;
  if (!c.body.empty()) body = read_body_json(c.body, {.allow_any_lengths = c.allow_any_body});
  const auto feet = pipeline::estimate_feet(rec, body ? &*body : nullptr, pipeline::feet_options(opt));
  const auto& strides = feet.strides;
  write_strides_csv(strides, c.output, WriteOptions{c.force});
  if (!c.trajectory.empty()) write_trajectory_csv(feet.trajectory, c.trajectory, WriteOptions{c.force});
  fmt::print("wrote {} ({}, the foot sensors{})\n", c.output, describe(set),
             feet.feet_apart_known ? "" : "; no stride width: the feet's start apart is known with --body");
  for (Side side : kSides) {
    if (!feet.trajectory.has_foot(side)) continue;
    const auto& p = feet.trajectory.p_W_foot[index(side)];
    const Eigen::Vector3d d = p.back() - p.front();
    fmt::print("{}: ends {:.3f} m from its start ({:.3f} m horizontally)\n", name(foot(side)), d.norm(),
               std::hypot(d.x(), d.y()));
  }
  fmt::print("{}", report::table_text(report::stride_summary_table(strides)));
}

}  // namespace

void add_gait_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("gait", "Stride parameters (length, width, times, cadence, speed, clearance, "
                                         "turning) per stride and foot, from the feet alone or the full suit");
  auto c = std::make_shared<GaitConfig>();
  add_recording_options(cmd, c->recording);
  cmd->add_option("--body", c->body,
                  "Body file (*.body.json): places the feet hip width apart at the start (stride width) and gives "
                  "the foot sensors' mountings; optional");
  add_allow_any_body_flag(cmd, c->allow_any_body);
  cmd->add_option("-o,--output", c->output, "Stride table to write (*.strides.csv, docs/FORMATS.md)")->required();
  cmd->add_option("--trajectory", c->trajectory, "Also write the feet's paths (*.traj.csv)");
  cmd->add_flag("--force", c->force, "Overwrite the outputs if they exist");
  add_estimate_flags(cmd, c->flags);
  cmd->callback([c] { run_gait(*c); });
}

}  // namespace mmocap::cli
