// mmocap plot TRAJ.csv [--truth TRUTH.csv [--align A]] [--compare [LABEL=]OTHER.csv|.bvh ...] -o OUT.svg [--force] [--no-png]
// The paper's figures for one result (docs/REPORTS.md): top view, displacement per axis, the root's vertical
// specific force with the jumps marked, the phase and support timeline. A PNG is written beside the SVG where
// rsvg-convert is installed.

#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <optional>
#include <memory>

#include "commands.hpp"
#include "trajectory_option.hpp"
#include "mmocap/core/error.hpp"
#include "mmocap/core/recording.hpp"
#include "mmocap/evaluation/metrics.hpp"
#include "mmocap/io/output_file.hpp"
#include "mmocap/io/trajectory_csv.hpp"
#include "mmocap/io/trajectory_input.hpp"
#include "mmocap/report/figure_files.hpp"
#include "mmocap/report/plots.hpp"

namespace mmocap::cli {

namespace {

struct PlotConfig {
  std::string trajectory;
  std::string truth;
  std::string truth_format = "csv";
  std::vector<std::string> compare;
  std::string output;
  std::string label = "estimate";
  bool force = false;
  bool no_png = false;
  std::string align = "start+yaw";  // as the report and the README's numbers
};

// A trajectory to compare: a *.bvh file is a peer's export (the root is the midpoint of its hip joints), anything
// else the trajectory CSV.
Trajectory read_compared(const std::string& path) {
  if (path.ends_with(".bvh")) return read_trajectory_input({path, TrajectoryFormat::bvh, {}});
  return read_trajectory_csv(path);
}

std::string stem_of(const std::string& path) {
  std::string s = std::filesystem::path(path).filename().string();
  for (const char* ext : {".csv", ".traj", ".truth"}) {
    if (s.size() > std::string(ext).size() && s.ends_with(ext)) s.resize(s.size() - std::string(ext).size());
  }
  return s;
}

// "LABEL=FILE" or "FILE" (labelled with the file's name).
std::pair<std::string, std::string> split_label(const std::string& arg) {
  const std::size_t eq = arg.find('=');
  if (eq != std::string::npos && eq > 0 && arg.substr(0, eq).find('/') == std::string::npos &&
      !std::filesystem::exists(arg)) {
    return {arg.substr(0, eq), arg.substr(eq + 1)};
  }
  return {stem_of(arg), arg};
}

void run_plot(const PlotConfig& cfg) {
  // Refuse an existing output before reading anything.
  check_can_write(cfg.output, cfg.force);
  if (!cfg.no_png && report::find_png_converter()) check_can_write(report::png_path_for(cfg.output), cfg.force);

  const auto alignment = evaluation::find_alignment(cfg.align);
  if (!alignment) throw InputError("--align: expected none, start or start+yaw, got '" + cfg.align + "'");
  Trajectory est = read_trajectory_csv(cfg.trajectory);
  report::PlotInput in;
  in.f_z_mps2 = report::read_vertical_force_column(cfg.trajectory);
  Trajectory truth, truth_drawn;
  // With a truth, every trajectory is laid over it as evaluate does (--align), and the figure is drawn on TRAJ's
  // axes (x forward at the start): the truth moved there by TRAJ's own alignment, the others by theirs and back.
  std::optional<evaluation::AlignmentUsed> est_alignment;
  if (!cfg.truth.empty()) {
    truth = read_trajectory_option(cfg.truth, cfg.truth_format, "--truth-format");
    est_alignment = evaluation::evaluate(est, truth, *alignment).alignment;
    truth_drawn = evaluation::unaligned(truth, *est_alignment);
    in.truth = report::PlotTrajectory{"truth", &truth_drawn};
  }
  const auto on_estimate_axes = [&](const Trajectory& t) {
    if (!est_alignment) return t;
    const auto own = evaluation::evaluate(t, truth, *alignment).alignment;
    return evaluation::unaligned(evaluation::aligned(t, own), *est_alignment);
  };
  in.estimate = {cfg.label, &est};
  std::vector<Trajectory> others;
  std::vector<std::string> labels;
  others.reserve(cfg.compare.size());
  for (const std::string& arg : cfg.compare) {
    auto [label, path] = split_label(arg);
    others.push_back(on_estimate_axes(read_compared(path)));
    labels.push_back(label);
  }
  for (std::size_t i = 0; i < others.size(); ++i) in.compare.push_back({labels[i], &others[i]});

  report::PlotOptions options;
  const double dt = median_time_step(est.time_s);
  options.title = fmt::format("{}: {:.1f} s at {:.0f} Hz", std::filesystem::path(cfg.trajectory).filename().string(),
                              est.size() > 0 ? est.time_s.back() - est.time_s.front() : 0.0,
                              std::isfinite(dt) && dt > 0 ? 1.0 / dt : 0.0);
  for (const auto& path : report::write_figure_files(report::make_result_figure(in, options), cfg.output, cfg.force,
                                                     !cfg.no_png)) {
    fmt::print("wrote {}\n", path);
  }
}

}  // namespace

void add_plot_command(CLI::App& app) {
  auto cfg = std::make_shared<PlotConfig>();
  auto* cmd = app.add_subcommand("plot", "Draw a trajectory as the paper's figures: top view, displacement per axis, "
                                         "vertical specific force with jumps, phase and support timeline (SVG, and "
                                         "PNG where rsvg-convert is installed)");
  cmd->add_option("TRAJ", cfg->trajectory, "Trajectory (*.traj.csv, docs/FORMATS.md)")->required();
  cmd->add_option("--truth", cfg->truth, "Truth trajectory to draw beside it (*.truth.csv, or see --truth-format)");
  cmd->add_option("--truth-format", cfg->truth_format, "csv (docs/FORMATS.md), vicon-csv or bvh (docs/FORMATS-REAL.md)")
      ->check(CLI::IsMember({"csv", "vicon-csv", "bvh"}))
      ->capture_default_str();
  cmd->add_option("--compare", cfg->compare,
                  "Other trajectories to draw (INT, a peer system), as FILE or LABEL=FILE; a *.bvh FILE is a peer's "
                  "export such as Xsens MVN's");
  cmd->add_option("--align", cfg->align,
                  "With --truth: lay every trajectory over it as evaluate does (start+yaw: start, then the one best "
                  "constant yaw; start; none)")
      ->check(CLI::IsMember({"none", "start", "start+yaw"}))
      ->capture_default_str();
  cmd->add_option("-o,--output", cfg->output, "SVG file to write")->required();
  cmd->add_option("--label", cfg->label, "Legend name of TRAJ")->capture_default_str();
  cmd->add_flag("--force", cfg->force, "Replace existing output files");
  cmd->add_flag("--no-png", cfg->no_png, "Do not write a PNG even where a converter is installed");
  cmd->callback([cfg] { run_plot(*cfg); });
}

}  // namespace mmocap::cli
