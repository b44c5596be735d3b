// mmocap evaluate TRAJ.csv TRUTH.csv [--align start|start+yaw]: how far an estimate is from the truth.

#include <fmt/format.h>

#include <cmath>
#include <numbers>

#include "commands.hpp"
#include "trajectory_option.hpp"
#include "mmocap/core/error.hpp"
#include "mmocap/evaluation/metrics.hpp"
#include "mmocap/io/output_file.hpp"
#include "mmocap/io/trajectory_csv.hpp"
#include "mmocap/report/figure_files.hpp"
#include "mmocap/report/plots.hpp"

namespace mmocap::cli {

namespace {

struct EvaluateConfig {
  std::string estimate_path;
  std::string truth_path;
  std::string align = "start";
  std::string plot;  // SVG of the estimate against the truth (docs/REPORTS.md); "" = none
  bool force = false;
  std::string truth_format = "csv";
  std::string traj_format = "csv";
};

void print_metrics(const EvaluateConfig& c, const evaluation::Metrics& m) {
  fmt::print("estimate    {}\n", c.estimate_path);
  fmt::print("truth       {}\n", c.truth_path);
  fmt::print("alignment   {}: offset [{:.3f}, {:.3f}, {:.3f}] m, yaw {:.2f} deg\n", name(m.alignment.kind),
             m.alignment.offset_m.x(), m.alignment.offset_m.y(), m.alignment.offset_m.z(),
             m.alignment.yaw_rad * 180.0 / std::numbers::pi);
  fmt::print("samples     {}\n", m.samples);
  fmt::print("rmse        x {:.3f}  y {:.3f}  z {:.3f} m\n", m.rmse_m.x(), m.rmse_m.y(), m.rmse_m.z());
  fmt::print("rmse        horizontal {:.3f} m, 3d {:.3f} m\n", m.rmse_horizontal_m, m.rmse_3d_m);
  fmt::print("end error   {:.3f} m (horizontal {:.3f} m) over {:.2f} m travelled: {:.2f} %\n", m.end_error_m,
             m.end_error_horizontal_m, m.distance_m, m.end_error_percent);
  if (m.phase_agreement) fmt::print("phase       {:.1f} % of samples agree\n", 100.0 * *m.phase_agreement);
  if (m.support_agreement) {
    fmt::print("support     {:.1f} % of {} walking samples on a foot the truth has down ({:.1f} % same label)\n",
               100.0 * *m.support_agreement, m.support_samples, 100.0 * *m.support_agreement_strict);
  }
}

}  // namespace

void add_evaluate_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("evaluate", "Compare an estimated trajectory with the truth: per-axis RMSE, "
                                             "horizontal RMSE, end-point error, phase and support agreement");
  auto c = std::make_shared<EvaluateConfig>();
  cmd->add_option("TRAJ", c->estimate_path, "Estimated trajectory (*.traj.csv, or a peer's: --traj-format)")->required();
  cmd->add_option("TRUTH", c->truth_path, "Truth (*.truth.csv)")->required();
  cmd->add_option("--align", c->align, "Alignment of the estimate onto the truth: start, start+yaw or none")
      ->check(CLI::IsMember({"none", "start", "start+yaw"}))
      ->capture_default_str();
  cmd->add_option("--plot", c->plot, "Also draw the estimate against the truth (SVG; PNG beside it where rsvg-convert is installed)");
  cmd->add_flag("--force", c->force, "Replace an existing plot");
  cmd->add_option("--truth-format", c->truth_format, "Format of TRUTH: csv (*.truth.csv), vicon-csv or bvh")
      ->check(CLI::IsMember({"csv", "vicon-csv", "bvh"}))
      ->capture_default_str();
  cmd->add_option("--traj-format", c->traj_format,
                  "Format of TRAJ: csv (*.traj.csv), vicon-csv or bvh (a peer's estimate, e.g. Xsens MVN's export: "
                  "the root is the midpoint of its hip joints, time = frame * frame time)")
      ->check(CLI::IsMember({"csv", "vicon-csv", "bvh"}))
      ->capture_default_str();
  cmd->callback([c] {
    const Trajectory est = read_trajectory_option(c->estimate_path, c->traj_format, "--traj-format");
    const Trajectory truth = read_trajectory_option(c->truth_path, c->truth_format, "--truth-format");
    const auto align = evaluation::find_alignment(c->align);
    if (!align) throw InputError("--align: expected none, start or start+yaw, got '" + c->align + "'");
    if (!c->plot.empty()) check_can_write(c->plot, c->force);  // refuse before the work, not after
    const evaluation::Metrics m = evaluation::evaluate(est, truth, *align);
    print_metrics(*c, m);
    if (!c->plot.empty()) {
      // The truth drawn on the estimate's axes, as the numbers above laid them over each other.
      const Trajectory truth_drawn = evaluation::unaligned(truth, m.alignment);
      report::PlotInput in;
      in.estimate = {"estimate", &est};
      in.truth = report::PlotTrajectory{"truth", &truth_drawn};
      if (c->traj_format == "csv") in.f_z_mps2 = report::read_vertical_force_column(c->estimate_path);
      for (const auto& path : report::write_figure_files(report::make_result_figure(in), c->plot, c->force)) {
        fmt::print("plot        {}\n", path);
      }
    }
  });
}

}  // namespace mmocap::cli
