// mmocap export-bvh TRAJ.csv --body BODY.json -o MOTION.bvh [--unit m|cm] [--fps HZ] [--force]
// The estimated lower-body motion as BVH for Blender and other animation tools (docs/REPORTS.md).

#include <fmt/format.h>

#include <memory>

#include "body_option.hpp"
#include "commands.hpp"
#include "mmocap/io/body_json.hpp"
#include "mmocap/io/bvh_export.hpp"
#include "mmocap/io/output_file.hpp"
#include "mmocap/io/trajectory_csv.hpp"
#include "terminal_progress.hpp"

namespace mmocap::cli {

namespace {

struct ExportBvhConfig {
  std::string trajectory;
  std::string body;
  bool allow_any_body = false;  // --allow-any-body
  std::string output;
  std::string unit = "m";
  double fps = 0;
  bool on_floor = true;
  bool force = false;
};

void run_export_bvh(const ExportBvhConfig& c) {
  check_can_write(c.output, c.force);
  Progress progress = make_terminal_progress();  // from the start: reading counts towards the first second
  progress.begin("reading", 0);
  const Trajectory traj = read_trajectory_csv(c.trajectory);
  const Body body = read_body_json(c.body, {.allow_any_lengths = c.allow_any_body});
  BvhExportOptions opt;
  opt.unit = c.unit == "cm" ? BvhExportUnit::centimetre : BvhExportUnit::metre;
  opt.frame_rate_hz = c.fps;
  opt.stand_on_floor = c.on_floor;
  write_bvh(traj, body, c.trajectory, c.output, c.force, opt, &progress);
  progress.finish();
  fmt::print("wrote {}\n", c.output);
}

}  // namespace

void add_export_bvh_command(CLI::App& app) {
  auto c = std::make_shared<ExportBvhConfig>();
  auto* cmd = app.add_subcommand("export-bvh", "Write a trajectory's lower-body motion (segment orientations, root "
                                               "displacement, skeleton from the body file) as BVH, Y up");
  cmd->add_option("TRAJ", c->trajectory, "Trajectory with segment orientations (*.traj.csv from estimate --orientations)")
      ->required();
  cmd->add_option("--body", c->body, "Body file with the segment lengths (*.body.json)")->required();
  add_allow_any_body_flag(cmd, c->allow_any_body);
  cmd->add_option("-o,--output", c->output, "BVH file to write")->required();
  cmd->add_option("--unit", c->unit, "Length unit of the file: m (Blender's default scale) or cm")
      ->check(CLI::IsMember({"m", "cm"}))
      ->capture_default_str();
  cmd->add_option("--fps", c->fps, "Frame rate of the file, Hz (default: the trajectory's median rate)")
      ->check(CLI::PositiveNumber);
  cmd->add_flag("!--no-floor", c->on_floor, "Keep the root at W's height (do not lift the soles onto the floor)");
  cmd->add_flag("--force", c->force, "Replace an existing output file");
  cmd->callback([c] { run_export_bvh(*c); });
}

}  // namespace mmocap::cli
