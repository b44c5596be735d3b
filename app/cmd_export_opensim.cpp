// mmocap export-opensim TRAJ.csv --body BODY.json -o NAME.sto [--force]
// The sensors' orientations as OpenSense's orientation file (NAME.sto), and the root's translation beside it
// (NAME.mot), for OpenSim's IMU placer and IMU inverse kinematics (docs/REPORTS.md, "OpenSim export").

#include <fmt/format.h>

#include <filesystem>
#include <memory>

#include "commands.hpp"
#include "mmocap/core/error.hpp"
#include "mmocap/io/body_json.hpp"
#include "mmocap/io/opensim.hpp"
#include "mmocap/io/output_file.hpp"
#include "mmocap/io/trajectory_csv.hpp"

namespace mmocap::cli {

namespace {

struct ExportOpenSimConfig {
  std::string trajectory;
  std::string body;
  std::string output;
  bool force = false;
};

void run_export_opensim(const ExportOpenSimConfig& c) {
  if (!c.output.ends_with(".sto")) throw InputError("-o: expected a file name ending in .sto, got '" + c.output + "'");
  const std::string mot = c.output.substr(0, c.output.size() - 4) + ".mot";
  check_can_write(c.output, c.force);  // both refused before either is written
  check_can_write(mot, c.force);
  const Trajectory traj = read_trajectory_csv(c.trajectory);
  const Body body = read_body_json(c.body);
  const std::string sto_text = make_opensense_orientations(traj, body, c.trajectory);
  OutputFile sto(c.output, c.force);
  sto.write(sto_text);
  OutputFile motion(mot, c.force);
  motion.write(make_opensim_root_motion(traj, body, std::filesystem::path(mot).filename().string()));
  sto.commit();
  motion.commit();
  fmt::print("wrote {}\nwrote {}\n", c.output, mot);
}

}  // namespace

void add_export_opensim_command(CLI::App& app) {
  auto c = std::make_shared<ExportOpenSimConfig>();
  auto* cmd = app.add_subcommand("export-opensim", "Write the sensors' orientations as OpenSense's orientation file "
                                                   "(.sto, Y up) and the root's translation beside it (.mot)");
  cmd->add_option("TRAJ", c->trajectory, "Trajectory with segment orientations (*.traj.csv from estimate --orientations)")
      ->required();
  cmd->add_option("--body", c->body, "Body file with the sensor mountings and lengths (*.body.json)")->required();
  cmd->add_option("-o,--output", c->output, "Orientation file to write (NAME.sto; NAME.mot is written beside it)")
      ->required();
  cmd->add_flag("--force", c->force, "Replace existing output files");
  cmd->callback([c] { run_export_opensim(*c); });
}

}  // namespace mmocap::cli
