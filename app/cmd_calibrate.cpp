// mmocap calibrate REC... --body BODY.json -o OUT.body.json: finds how every sensor sits on its segment (q_BS)
// from the recording's still stance and first steps, and writes them into a copy of the body file.

#include <fmt/format.h>

#include <numbers>

#include "body_option.hpp"
#include "commands.hpp"
#include "mmocap/calibration/mounting.hpp"
#include "mmocap/io/body_json.hpp"
#include "mmocap/io/output_file.hpp"
#include "recording_options.hpp"

namespace mmocap::cli {

namespace {

struct CalibrateConfig {
  RecordingOptions recording;
  std::string body_path;
  bool allow_any_body = false;  // --allow-any-body
  std::string out_path;
  bool force = false;
  MountingCalibrationParams params;
  double thigh_pitch_deg = 0;
  double shank_pitch_deg = 0;
};


void run(const CalibrateConfig& c) {
  check_can_write(c.out_path, c.force);  // refuse before the work, not after
  const Body body = read_body_json(c.body_path, {.allow_any_lengths = c.allow_any_body});
  const Recording rec = c.recording.load();
  MountingCalibrationParams params = c.params;
  params.thigh_stance_pitch_rad = c.thigh_pitch_deg * std::numbers::pi / 180.0;
  params.shank_stance_pitch_rad = c.shank_pitch_deg * std::numbers::pi / 180.0;
  const MountingCalibration cal = calibrate_mountings(rec, params);

  fmt::print("still stance  {:.2f} s (samples {}..{})\n", cal.still.duration_s, cal.still.begin, cal.still.end);
  fmt::print("first steps   {:.2f} s (samples {}..{})\n", rec.time_s[cal.walk_end - 1] - rec.time_s[cal.walk_begin],
             cal.walk_begin, cal.walk_end);
  fmt::print("{:<8} {:>31}  {:>9} {:>9}  {}\n", "segment", "q_segment_sensor (w x y z)", "axis dom.", "travel",
             "up in S");
  for (Segment seg : kSegments) {
    const auto& e = cal.sensors[index(seg)];
    fmt::print("{:<8} {:7.4f} {:7.4f} {:7.4f} {:7.4f}  {:>9} {:7.2f} m  ({:6.3f} {:6.3f} {:6.3f})\n", name(seg), e.q_BS.w(),
               e.q_BS.x(), e.q_BS.y(), e.q_BS.z(), seg == Segment::pelvis ? "-" : fmt::format("{:.2f}", e.axis_dominance),
               e.travel_m, e.up_S.x(), e.up_S.y(), e.up_S.z());
  }
  write_body_json(with_mountings(body, cal), c.out_path, WriteOptions{c.force});
  fmt::print("wrote {}\n", c.out_path);
}

}  // namespace

void add_calibrate_command(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "calibrate",
      "Find each sensor's mounting on its segment (q_segment_sensor) from the recording: the still stance at the "
      "start gives the vertical, the first walking steps the rest (docs/CALIBRATION.md). Writes a body file.");
  auto c = std::make_shared<CalibrateConfig>();
  add_recording_options(cmd, c->recording);
  cmd->add_option("--body", c->body_path, "Body file with the segment lengths (docs/FORMATS.md)")->required();
  add_allow_any_body_flag(cmd, c->allow_any_body);
  cmd->add_option("-o,--output", c->out_path, "Body file to write: the input's with the mountings")->required();
  cmd->add_flag("--force", c->force, "Replace OUT if it exists");
  cmd->add_option("--walk-window", c->params.walk_window_s,
                  "Seconds of walking after the stance used (default 3; end it before the first turn)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--thigh-stance-pitch-deg", c->thigh_pitch_deg,
                  "Known forward lean of the thighs in the stance, degrees (hip ahead of knee; default 0)");
  cmd->add_option("--shank-stance-pitch-deg", c->shank_pitch_deg,
                  "Known forward lean of the shanks in the stance, degrees (knee ahead of ankle; default 0)");
  cmd->callback([c] { run(*c); });
}

}  // namespace mmocap::cli
