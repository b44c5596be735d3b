// mmocap orient: each sensor's orientation q_ES over a recording (or a BROAD trial), and BROAD's metric.

#include <fmt/format.h>

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "commands.hpp"
#include "param_option.hpp"
#include "mmocap/core/error.hpp"
#include "mmocap/evaluation/orientation_error.hpp"
#include "mmocap/io/broad_hdf5.hpp"
#include "mmocap/io/orientation_csv.hpp"
#include "mmocap/io/recording_input.hpp"
#include "recording_options.hpp"
#include "terminal_progress.hpp"
#include "mmocap/orientation/estimate.hpp"

namespace mmocap::cli {

namespace {

struct OrientArgs {
  std::vector<std::string> inputs;
  std::string output;
  std::string filter = "ckf";
  std::string earth = "nwu";
  std::vector<std::string> params;
  std::string format = "auto";
  std::string sensors_json;
  bool offline = false;
  bool no_mag = false;
  bool body_worn = false;
  bool broad = false;
  bool force = false;
  bool quiet = false;
};

bool is_hdf5(const std::string& path) {
  const std::string ext = std::filesystem::path(path).extension().string();
  return ext == ".hdf5" || ext == ".h5";
}

OrientationConfig make_config(const OrientArgs& a) {
  OrientationConfig c = a.body_worn ? body_worn_orientation_config() : OrientationConfig{};
  c.filter = parse_filter_kind(a.filter, "--filter");
  c.earth = parse_earth_frame(a.earth, "--earth");
  c.offline = a.offline;
  c.use_mag = !a.no_mag;
  for (const std::string& p : a.params) {
    const auto [name, value] = parse_param(p, "--param");
    set_parameter(c, name, value, "--param");
  }
  return c;
}

std::vector<std::string> comments_for(const OrientArgs& a) {
  return {fmt::format(" orientation q_ES: filter={} earth={} offline={} mag={} body-worn={}", a.filter, a.earth,
                      a.offline ? "yes" : "no", a.no_mag ? "no" : "yes", a.body_worn ? "yes" : "no")};
}

// One unit of progress per sensor: each filter runs over the whole recording in one call.
void write_csv(const OrientArgs& a, const Recording& rec, const OrientationConfig& config, Progress& progress) {
  std::vector<OrientationSeries> series;
  progress.begin("orienting", rec.sensors.size());
  for (const SensorSeries& s : rec.sensors) {
    series.push_back({s.name, estimate_orientation(rec.time_s, s.samples, config)});
    progress.advance();
  }
  progress.begin("writing", 0);
  write_orientation_csv(a.output, rec.time_s, series, comments_for(a), a.force);
  progress.finish();
}

void run_broad(const OrientArgs& a, const OrientationConfig& config) {
  if (!a.output.empty() && a.inputs.size() != 1) fail_input("-o", 0, "with --broad, -o takes one trial only");
  // The metric compares q_ES in the same frame: the ground truth (ENU) turned into the chosen one.
  const Eigen::Quaterniond q_X_ENU = q_frame_nwu(config.earth) * q_frame_nwu(EarthFrame::enu).conjugate();
  fmt::print("{:<40} {:>9} {:>9} {:>9} {:>8}\n", "trial", "total", "heading", "incl", "samples");
  double sum_t = 0, sum_h = 0, sum_i = 0;
  for (const std::string& path : a.inputs) {
    const BroadTrial trial = read_broad_hdf5(path);
    const std::vector<Eigen::Quaterniond> q_est = estimate_orientation(trial.time_s, trial.samples, config);
    std::vector<Eigen::Quaterniond> q_ref(trial.q_ES_opt.size());
    for (std::size_t i = 0; i < q_ref.size(); ++i) q_ref[i] = q_X_ENU * trial.q_ES_opt[i];
    const OrientationRmse r = orientation_rmse(q_est, q_ref, trial.movement);
    fmt::print("{:<40} {:>9.3f} {:>9.3f} {:>9.3f} {:>8}\n", std::filesystem::path(path).stem().string(),
               r.total_deg, r.heading_deg, r.inclination_deg, r.count);
    sum_t += r.total_deg;
    sum_h += r.heading_deg;
    sum_i += r.inclination_deg;
    if (!a.output.empty()) {
      write_orientation_csv(a.output, trial.time_s, {{"imu", q_est}}, comments_for(a), a.force);
    }
  }
  const double n = static_cast<double>(a.inputs.size());
  fmt::print("{:<40} {:>9.3f} {:>9.3f} {:>9.3f}\n", "mean (deg RMSE)", sum_t / n, sum_h / n, sum_i / n);
}

void run(const OrientArgs& a) {
  const OrientationConfig config = make_config(a);
  if (a.broad) {
    run_broad(a, config);
    return;
  }
  if (a.output.empty()) fail_input("-o", 0, "expected an output file (-o OUT.csv)");
  Progress progress = make_terminal_progress(a.quiet);
  progress.begin("reading", 0);
  if (a.inputs.size() == 1 && is_hdf5(a.inputs.front())) {
    write_csv(a, to_recording(read_broad_hdf5(a.inputs.front())), config, progress);
    return;
  }
  write_csv(a, read_recording_input(RecordingOptions{a.inputs, a.format, a.sensors_json}.input()), config, progress);
}

}  // namespace

void add_orient_command(CLI::App& app) {
  auto args = std::make_shared<OrientArgs>();
  auto* cmd = app.add_subcommand("orient", "Estimate each sensor's orientation q_ES (sensor to earth) over a "
                                           "recording or a BROAD trial; with --broad, print BROAD's error metric");
  cmd->add_option("INPUT", args->inputs,
                  "Recording: a CSV file (docs/FORMATS.md), Xsens MT Manager exports (a folder or its .txt files), "
                  "or a BROAD trial (.hdf5); several BROAD trials with --broad")
      ->required();
  cmd->add_option("--format", args->format, "auto (a folder or .txt files: xsens-mt), csv or xsens-mt")
      ->capture_default_str();
  cmd->add_option("--sensors", args->sensors_json, "SENSORS.json: which Xsens sensor ID sits on which segment");
  cmd->add_option("-o,--output", args->output, "Output CSV: time, <sensor>_q{w,x,y,z}");
  cmd->add_option("--filter", args->filter, "ckf (complementary Kalman filter) or madgwick")
      ->check(CLI::IsMember({"ckf", "madgwick"}))
      ->capture_default_str();
  cmd->add_flag("--offline", args->offline, "Combine a forward and a backward pass (recordings after the fact)");
  cmd->add_option("--earth", args->earth, "Earth frame of the output: nwu (X north, Z up), enu or ned")
      ->check(CLI::IsMember({"enu", "nwu", "ned"}))
      ->capture_default_str();
  cmd->add_flag("--no-mag", args->no_mag, "Ignore magnetometers (heading from the gyroscope alone)");
  cmd->add_flag("--body-worn", args->body_worn,
                "The CKF's parameters for sensors on the legs and pelvis in gait, as estimate uses them (the "
                "magnetometer trusted over minutes, not seconds; docs/ORIENTATION.md)");
  cmd->add_flag("--broad", args->broad, "Inputs are BROAD trials: print total/heading/inclination RMSE (deg) "
                                        "over the movement samples, per trial and the mean");
  cmd->add_option("--param", args->params, "Filter parameter NAME=VALUE in SI units (docs/ORIENTATION.md); "
                                           "repeatable");
  cmd->add_flag("--force", args->force, "Overwrite an existing output file");
  cmd->add_flag("-q,--quiet", args->quiet, "No progress line (there is none anyway where stderr is not a terminal)");
  cmd->callback([args] { run(*args); });
}

}  // namespace mmocap::cli
