// mmocap estimate REC.csv [--body BODY.json] -o TRAJ.csv [--method paper|zupt|int]: where the root went (full
// suit), or where each foot went (the feet alone, docs/METHOD.md "Feet alone").

#include <fmt/format.h>

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "body_option.hpp"
#include "commands.hpp"
#include "feet_reads.hpp"
#include "lazy_trajectory_writer.hpp"
#include "overlap.hpp"
#include "terminal_progress.hpp"
#include "mmocap/core/error.hpp"
#include "mmocap/core/sensor_configuration.hpp"
#include "mmocap/io/body_json.hpp"
#include "mmocap/io/recording_input.hpp"
#include "mmocap/io/trajectory_csv.hpp"
#include "mmocap/pipeline/estimate_recording.hpp"
#include "mmocap/pipeline/estimate_stream.hpp"
#include "mmocap/pipeline/feet_stream.hpp"
#include "estimate_flags.hpp"
#include "recording_options.hpp"

namespace mmocap::cli {

namespace {

struct EstimateConfig {
  RecordingOptions recording;
  std::string body;
  bool allow_any_body = false;  // --allow-any-body
  std::string output;
  // The most accurate on the walks measured (docs/METHOD.md, "Feet as anchors"): neura-s02 0.059 m against the
  // paper's method's 0.170 (Xsens MVN 0.134); the simulated circle 0.035 / 0.025 against 0.101 / 0.163; jumps the
  // same; level on the BVH clip 16_15 (X 0.076 against 0.072 m).
  std::string method = "zupt";
  bool force = false;
  bool orientations = false;
  bool quiet = false;
  EstimateFlags flags;
};

void print_warnings(const std::vector<std::string>& warnings) {
  for (const std::string& w : warnings) fmt::print(stderr, "mmocap: warning: {}\n", w);
}

void print_root_summary(const EstimateConfig& c, std::size_t samples, const Eigen::Vector3d& end,
                        std::size_t flights) {
  fmt::print("wrote {} ({} samples, method {}): end at [{:.3f}, {:.3f}, {:.3f}] m, {} jumps\n", c.output, samples,
             c.method, end.x(), end.y(), end.z(), flights);
}

// The full suit from the project's CSV: read, estimated and written a chunk at a time (pipeline/estimate_stream.hpp),
// so that the memory does not grow with the recording, the reading and the writing each on a thread of its own
// beside the estimate (overlap.hpp).
void run_streamed(const EstimateConfig& c, RecordingInputStream& stream, const Body& body,
                  const pipeline::EstimateOptions& opt, Progress& progress) {
  std::unique_ptr<TrajectoryCsvWriter> writer;
  ReadAhead<Recording> reader([&](Recording& chunk) { return stream.next(chunk, kChunkRows); }, kQueueChunks);
  WriteBehind<Trajectory> behind(write_lazily(c.output, c.force, writer), kQueueChunks);
  const auto warn = [&] {
    print_warnings(stream.warnings());
  };
  pipeline::StreamedEstimate est;
  try {
    est = pipeline::estimate_stream(
        stream.header(), [&](Recording& chunk) { return reader.next(chunk); }, body, opt,
        [&](const Trajectory& rows) { behind.put(rows); });
    behind.finish();
  } catch (const InputError&) {
    reader.stop();
    if (stream.finished()) warn();  // as the recording's warnings come before the estimate's error when read whole
    throw;
  }
  warn();
  writer->commit();
  progress.finish();
  print_root_summary(c, est.samples, est.p_W_root_end, est.flights);
}

void print_feet_summary(const EstimateConfig& c, std::size_t samples, const SensorSet& sensors,
                        const std::array<std::optional<Eigen::Vector3d>, 2>& end) {
  fmt::print("wrote {} ({} samples, {}: each foot's path from its own start)\n", c.output, samples, describe(sensors));
  for (Side side : kSides) {
    if (!end[index(side)]) continue;
    const Eigen::Vector3d& e = *end[index(side)];
    fmt::print("  {} ends at [{:.3f}, {:.3f}, {:.3f}] m\n", name(foot(side)), e.x(), e.y(), e.z());
  }
}

// The feet alone from the project's CSV or HDF5: the recording read twice in chunks, the trajectory written
// as it is final (pipeline/feet_stream.hpp), each read and the writing on a thread of their own (overlap.hpp).
// False, with nothing written, where the stream needs the whole recording after all (a swing or a wait for the
// first stride too long to hold).
bool run_feet_streamed(const EstimateConfig& c, const RecordingInput& input, const Recording& header,
                       const Body* body, const pipeline::FeetOptions& feet) {
  FeetReads reads(input, kChunkRows, kQueueChunks);
  std::unique_ptr<TrajectoryCsvWriter> writer;
  WriteBehind<Trajectory> behind(write_lazily(c.output, c.force, writer), kQueueChunks);
  pipeline::StreamedFeet est;
  const auto stream = [&] {
    est = pipeline::estimate_feet_stream(header, reads.open(), body, feet,
                                         [&](const Trajectory& rows) { behind.put(rows); });
  };
  if (!reads.run(stream, [&] { behind.finish(); })) {
    writer.reset();  // not committed: nothing is left behind
    return false;
  }
  writer->commit();
  std::array<std::optional<Eigen::Vector3d>, 2> end;
  for (Side side : kSides) {
    if (est.measured[index(side)]) end[index(side)] = est.p_W_end[index(side)];
  }
  print_feet_summary(c, est.samples, find_sensor_set(header), end);
  return true;
}

void run_estimate(const EstimateConfig& c) {
  if (!c.force && std::filesystem::exists(c.output)) {
    throw InputError(c.output + ": exists; pass --force to overwrite it");
  }
  // The options first: a bad --param is refused before any reading.
  pipeline::EstimateOptions opt = c.flags.options();
  opt.method = *pipeline::find_method(c.method);  // CLI11 checked the name
  opt.write_orientations = c.orientations;
  Progress progress = make_terminal_progress(c.quiet);
  opt.progress = &progress;
  progress.begin("reading", 0);
  const RecordingInput input = c.recording.input();
  // The body is read after the recording's header (or the whole recording where it cannot stream), so that a
  // bad recording is named before a bad body either way, and only once.
  std::optional<Body> body;
  const auto read_body = [&] { body = read_optional_body(c.body, c.allow_any_body); };
  const bool streamable = can_stream_input(input);
  if (streamable) {
    RecordingInputStream stream(input);
    pipeline::check_options_fit(stream.header(), opt);
    read_body();
    if (body && pipeline::can_stream(stream.header(), &*body, opt)) return run_streamed(c, stream, *body, opt, progress);
    const pipeline::FeetOptions feet = pipeline::feet_options(opt);
    if (pipeline::can_stream_feet(stream.header(), feet)) {
      const Recording header = stream.header();
      if (run_feet_streamed(c, input, header, body ? &*body : nullptr, feet)) return;
    }
  }
  const Recording rec = c.recording.load();
  if (!streamable) {
    pipeline::check_options_fit(rec, opt);
    read_body();
  }
  if (!body && find_sensor_set(rec).configuration == SensorConfiguration::full_suit) {
    throw InputError(rec.source + ": a full suit: --body BODY.json is needed (segment lengths for the chain)");
  }
  // A body file without some mountings: its mountings are calibrated from the recording (its still start and
  // first steps); the feet alone need no body.
  const pipeline::RecordingEstimate est = pipeline::estimate_recording(rec, body ? &*body : nullptr, opt);
  print_warnings(est.warnings);
  const Trajectory& traj = est.trajectory;
  if (est.feet_only) {
    write_trajectory_csv(traj, c.output, WriteOptions{c.force});
    std::array<std::optional<Eigen::Vector3d>, 2> end;
    for (Side side : kSides) {
      if (traj.has_foot(side)) end[index(side)] = traj.p_W_foot[index(side)].back();
    }
    print_feet_summary(c, traj.size(), est.sensors, end);
    return;
  }
  progress.begin("writing", 0);
  write_trajectory_csv(traj, c.output, WriteOptions{c.force});
  progress.finish();
  std::size_t flights = 0;
  for (std::size_t i = 1; i < traj.size(); ++i) {
    flights += traj.phase[i] == Phase::flight && traj.phase[i - 1] != Phase::flight ? 1 : 0;
  }
  const Eigen::Vector3d& end = traj.p_W_root.empty() ? Eigen::Vector3d::Zero().eval() : traj.p_W_root.back();
  print_root_summary(c, traj.size(), end, flights);
}

}  // namespace

void add_estimate_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("estimate", "Estimate the root's displacement from a recording (the paper's "
                                             "gait pattern-aware method, by default re-anchored on the feet)");
  auto c = std::make_shared<EstimateConfig>();
  add_recording_options(cmd, c->recording);
  cmd->add_option("--body", c->body,
                  "Body file with lengths and sensor mountings (*.body.json); mountings it lacks are calibrated "
                  "from the recording. Needed for the full suit; with the feet alone optional (it places the feet "
                  "hip width apart and gives the foot sensors' mountings)");
  add_allow_any_body_flag(cmd, c->allow_any_body);
  cmd->add_option("-o,--output", c->output, "Trajectory to write (*.traj.csv)")->required();
  cmd->add_option("--method", c->method,
                  "zupt: the paper's method re-anchored on the feet's zero-velocity strapdowns (not in the paper; the "
                  "most accurate on real walks, docs/METHOD.md); paper: the paper's gait pattern-aware method alone; "
                  "int: double integration of the pelvis (the paper's baseline)")
      ->check(CLI::IsMember({"paper", "int", "zupt"}))
      ->capture_default_str();
  cmd->add_flag("--force", c->force, "Overwrite the output if it exists");
  cmd->add_flag("--orientations", c->orientations, "Also write each segment's q_WB");
  cmd->add_flag("-q,--quiet", c->quiet, "No progress line (there is none anyway where stderr is not a terminal)");
  add_estimate_flags(cmd, c->flags);
  cmd->callback([c] { run_estimate(*c); });
}

}  // namespace mmocap::cli
