// mmocap gait REC [--body BODY.json] -o STRIDES.csv: one row per stride and foot (docs/GAIT.md), from the feet
// alone or from the full suit's foot sensors, with the summary printed.

#include <fmt/format.h>

#include <cmath>
#include <optional>

#include "body_option.hpp"
#include "commands.hpp"
#include "estimate_flags.hpp"
#include "feet_reads.hpp"
#include "lazy_trajectory_writer.hpp"
#include "mmocap/core/error.hpp"
#include "mmocap/core/sensor_configuration.hpp"
#include "mmocap/io/body_json.hpp"
#include "mmocap/io/recording_input.hpp"
#include "mmocap/io/output_file.hpp"
#include "mmocap/report/stride_csv.hpp"
#include "mmocap/report/stride_tables.hpp"
#include "mmocap/io/trajectory_csv.hpp"
#include "mmocap/pipeline/feet_estimate.hpp"
#include "mmocap/pipeline/feet_stream.hpp"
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

void check_has_feet(const Recording& rec) {
  const SensorSet set = find_sensor_set(rec);
  if (!set.has(Segment::foot_l) && !set.has(Segment::foot_r)) {
    throw InputError(rec.source + ": no foot sensor (foot_l, foot_r): the stride parameters come from the feet");
  }
}

// The table, and the summary: each foot's start and end (by Side, those measured) and the strides.
void print_gait(const GaitConfig& c, const Recording& header, bool feet_apart_known,
                const std::array<std::optional<std::pair<Eigen::Vector3d, Eigen::Vector3d>>, 2>& start_end,
                const std::vector<gait::Stride>& strides) {
  write_strides_csv(strides, c.output, WriteOptions{c.force});
  fmt::print("wrote {} ({}, the foot sensors{})\n", c.output, describe(find_sensor_set(header)),
             feet_apart_known ? "" : "; no stride width: the feet's start apart is known with --body");
  for (Side side : kSides) {
    if (!start_end[index(side)]) continue;
    const Eigen::Vector3d d = start_end[index(side)]->second - start_end[index(side)]->first;
    fmt::print("{}: ends {:.3f} m from its start ({:.3f} m horizontally)\n", name(foot(side)), d.norm(),
               std::hypot(d.x(), d.y()));
  }
  fmt::print("{}", report::table_text(report::stride_summary_table(strides)));
}

// The feet's sensors of the project's CSV or HDF5, read three times in chunks (pipeline::find_strides_stream), so
// that the memory does not grow with the recording; the trajectory, if asked for, written as it is final. False,
// with nothing written, where the stream needs the whole recording after all.
bool run_gait_streamed(const GaitConfig& c, const RecordingInput& input, const Recording& header, const Body* body,
                       const pipeline::FeetOptions& feet) {
  FeetReads reads(input, kChunkRows, kQueueChunks);
  std::unique_ptr<TrajectoryCsvWriter> writer;
  std::optional<WriteBehind<Trajectory>> behind;
  if (!c.trajectory.empty()) {
    behind.emplace(write_lazily(c.trajectory, c.force, writer), kQueueChunks);
  }
  std::array<std::optional<Eigen::Vector3d>, 2> start;
  const auto write = [&](const Trajectory& rows) {
    for (Side side : kSides) {
      const auto& p = rows.p_W_foot[index(side)];
      if (!start[index(side)] && !p.empty()) start[index(side)] = p.front();
    }
    if (behind) behind->put(rows);
  };
  pipeline::StreamedGait gait;
  const auto stream = [&] { gait = pipeline::find_strides_stream(header, reads.open(), body, feet, write); };
  if (!reads.run(stream, [&] { if (behind) behind->finish(); })) {
    writer.reset();  // not committed: nothing is left behind
    return false;
  }
  if (writer) writer->commit();
  std::array<std::optional<std::pair<Eigen::Vector3d, Eigen::Vector3d>>, 2> start_end;
  for (Side side : kSides) {
    if (gait.feet.measured[index(side)] && start[index(side)]) {
      start_end[index(side)] = std::pair(*start[index(side)], gait.feet.p_W_end[index(side)]);
    }
  }
  print_gait(c, header, gait.feet.feet_apart_known, start_end, gait.strides);
  return true;
}

void run_gait(const GaitConfig& c) {
  for (const std::string& out : {c.output, c.trajectory}) {
    if (!out.empty()) check_can_write(out, c.force);  // refuse before the work, not after
  }
  const pipeline::EstimateOptions opt = c.flags.options();
  const pipeline::FeetOptions feet_opt = pipeline::feet_options(opt);
  const RecordingInput input = c.recording.input();
  std::optional<Body> body;
  const auto read_body = [&] { body = read_optional_body(c.body, c.allow_any_body); };
  const bool streamable = can_stream_input(input);
  if (streamable) {
    const Recording header = RecordingInputStream(input).header();
    check_has_feet(header);
    read_body();
    if (pipeline::can_stream_foot_sensors(header, feet_opt) &&
        run_gait_streamed(c, input, header, body ? &*body : nullptr, feet_opt)) {
      return;
    }
  }
  const Recording rec = c.recording.load();
  if (!streamable) {
    check_has_feet(rec);
    read_body();
  }
  const auto feet = pipeline::estimate_feet(rec, body ? &*body : nullptr, feet_opt);
  if (!c.trajectory.empty()) write_trajectory_csv(feet.trajectory, c.trajectory, WriteOptions{c.force});
  std::array<std::optional<std::pair<Eigen::Vector3d, Eigen::Vector3d>>, 2> start_end;
  for (Side side : kSides) {
    const auto& p = feet.trajectory.p_W_foot[index(side)];
    if (feet.trajectory.has_foot(side)) start_end[index(side)] = std::pair(p.front(), p.back());
  }
  print_gait(c, rec, feet.feet_apart_known, start_end, feet.strides);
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
