// mmocap simulate SCENARIO -o PREFIX: seven-IMU recordings with exact truth (docs/SIMULATOR.md).

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>

#include "commands.hpp"
#include "mmocap/core/error.hpp"
#include "mmocap/io/body_json.hpp"
#include "mmocap/io/bvh_legs.hpp"
#include "mmocap/io/output_file.hpp"
#include "mmocap/io/recording_csv.hpp"
#include "mmocap/io/recording_hdf5.hpp"
#include "mmocap/io/trajectory_csv.hpp"
#include "mmocap/simulation/simulate.hpp"
#include "terminal_progress.hpp"

namespace mmocap::cli {

namespace {

struct SimulateArgs {
  std::string scenario;
  std::string prefix;
  std::string recording_format = "csv";  // or hdf5
  std::string bvh;
  std::string bvh_unit;  // empty: inferred
  std::string bvh_up;    // empty: inferred
  long bvh_start = -1;   // < 0: inferred (T-pose skipped)
  long bvh_end = -1;     // < 0: the last frame
  std::uint64_t seed = 1;
  double rate_hz = 100.0;
  double duration_s = 0.0;  // 0: the scenario's own length
  std::string noise = "ideal";
  double radius_m = 10.0;
  int count = -1;  // -1: the scenario's own
  double speed_mps = 3.0;
  bool no_mountings = false;
  double length_error_sd_m = 0.01;
  bool mag_disturbance = false;
  double drop_rate = 0.0;
  double jitter_s = 0.0;
  std::string sampling = "mean";
  bool force = false;
  bool quiet = false;
  bool list = false;
};

void list_scenarios() {
  for (const auto& s : sim::scenario_list()) fmt::print("{:<14} {}\n", s.name, s.description);
  fmt::print("{:<14} {}\n", "--bvh FILE", "drive the body from optical motion capture (BVH: CMU, MVN, 3ds Max, Mixamo, Bandai-Namco, DAZ skeletons)");
}

void run_simulate(const SimulateArgs& a) {
  if (a.list) {
    list_scenarios();
    return;
  }
  sim::SimulationConfig cfg;
  if (a.bvh.empty()) {
    if (a.scenario.empty()) throw InputError("simulate: expected a SCENARIO (see mmocap simulate --list) or --bvh FILE");
    const auto s = sim::find_scenario(a.scenario);
    if (!s) throw InputError("simulate: unknown scenario '" + a.scenario + "' (mmocap simulate --list names them)");
    cfg.scenario = *s;
  } else {
    if (!a.scenario.empty()) throw InputError("simulate: give either a SCENARIO or --bvh FILE, not both");
    cfg.bvh_path = a.bvh;
    if (!a.bvh_unit.empty()) {
      cfg.bvh.metres_per_unit = parse_bvh_unit(a.bvh_unit);
      if (!cfg.bvh.metres_per_unit) throw InputError("--bvh-unit: expected m, cm, mm, inch or asf, got '" + a.bvh_unit + "'");
    }
    if (!a.bvh_up.empty()) {
      if (a.bvh_up != "y" && a.bvh_up != "z") throw InputError("--bvh-up: expected y or z, got '" + a.bvh_up + "'");
      cfg.bvh.up_axis = a.bvh_up == "y" ? 1 : 2;
    }
    if (a.bvh_start >= 0) cfg.bvh.start_frame = static_cast<std::size_t>(a.bvh_start);
    if (a.bvh_end >= 0) cfg.bvh.end_frame = static_cast<std::size_t>(a.bvh_end);
  }
  if (a.bvh.empty() && (!a.bvh_unit.empty() || !a.bvh_up.empty() || a.bvh_start >= 0 || a.bvh_end >= 0)) {
    throw InputError("simulate: --bvh-unit, --bvh-up, --bvh-start and --bvh-end need --bvh FILE");
  }
  if (a.prefix.empty()) throw InputError("simulate: -o PREFIX is required");
  const auto noise = sim::find_noise_preset(a.noise);
  if (!noise) throw InputError("--noise: expected ideal, mems or consumer, got '" + a.noise + "'");
  if (!(a.rate_hz > 0.0 && a.rate_hz <= 10000.0)) throw InputError("--rate: expected a rate in (0, 10000] Hz");
  if (!(a.duration_s >= 0.0 && std::isfinite(a.duration_s))) throw InputError("--duration: expected a duration in seconds >= 0");
  if (a.duration_s > 0.0 && a.duration_s < sim::kCalibrationStill_s + 1.0) {
    throw InputError(fmt::format("--duration: expected at least {} s (the calibration stance comes first)",
                                 sim::kCalibrationStill_s + 1.0));
  }
  if (!(a.radius_m >= 1.0)) throw InputError("--radius: expected a radius of at least 1 m");
  if (a.count != -1 && a.count < 1) throw InputError("--count: expected at least 1");
  if (!(a.speed_mps >= sim::kRunSpeedMin_mps && a.speed_mps <= sim::kRunSpeedMax_mps)) {
    throw InputError(fmt::format("--speed: expected a running speed in [{}, {}] m/s", sim::kRunSpeedMin_mps,
                                 sim::kRunSpeedMax_mps));
  }
  if (!(a.length_error_sd_m >= 0.0 && a.length_error_sd_m < 0.1)) {
    throw InputError("--length-error-sd: expected a standard deviation in [0, 0.1) m");
  }
  if (!(a.drop_rate >= 0.0 && a.drop_rate < 0.5)) throw InputError("--drop-rate: expected a probability in [0, 0.5)");
  if (!(a.jitter_s >= 0.0 && a.jitter_s < 0.45 / a.rate_hz)) {
    throw InputError(fmt::format("--jitter: expected a standard deviation in [0, {}) s (under half a sample)",
                                 0.45 / a.rate_hz));
  }
  cfg.seed = a.seed;
  cfg.rate_hz = a.rate_hz;
  if (a.duration_s > 0.0) cfg.options.duration_s = a.duration_s;
  cfg.options.radius_m = a.radius_m;
  cfg.options.count = std::max(a.count, 0);
  cfg.options.speed_mps = a.speed_mps;
  cfg.noise = *noise;
  cfg.mountings_in_body_file = !a.no_mountings;
  cfg.length_error_sd_m = a.length_error_sd_m;
  cfg.mag_disturbance = a.mag_disturbance;
  cfg.drop_rate = a.drop_rate;
  cfg.jitter_s = a.jitter_s;
  const auto sampling = sim::find_sampling(a.sampling);
  if (!sampling) throw InputError("--sampling: expected mean or point, got '" + a.sampling + "'");
  cfg.sampling = *sampling;

  if (a.recording_format != "csv" && a.recording_format != "hdf5") {
    throw InputError("--recording-format: expected csv or hdf5, got '" + a.recording_format + "'");
  }
  const bool hdf5 = a.recording_format == "hdf5";
  const std::string rec_path = a.prefix + (hdf5 ? ".h5" : ".csv"), truth_path = a.prefix + ".truth.csv",
                    body_path = a.prefix + ".body.json";
  // Refuse before anything is written, so that no file of a set is replaced alone.
  for (const auto& p : {rec_path, truth_path, body_path}) check_can_write(p, a.force);
  // Stages only: the simulation runs on every core in one call, so no rate and no time left are shown.
  Progress progress = make_terminal_progress(a.quiet);
  progress.begin("simulating", 0);
  const sim::Simulation s = sim::simulate(cfg);
  const WriteOptions w{a.force};
  progress.begin("writing", 0);
  if (hdf5) {
    write_recording_hdf5(s.recording, rec_path, w);
  } else {
    write_recording_csv(s.recording, rec_path, w);
  }
  write_trajectory_csv(s.truth, truth_path, w);
  write_body_json(s.measured_body, body_path, w);
  progress.finish();
  fmt::print("wrote {} ({} samples, {:.2f} s), {}, {}\n", rec_path, s.recording.size(),
             s.truth.time_s.empty() ? 0.0 : s.truth.time_s.back(), truth_path, body_path);
}

}  // namespace

void add_simulate_command(CLI::App& app) {
  auto a = std::make_shared<SimulateArgs>();
  auto* cmd = app.add_subcommand("simulate", "Simulate a seven-IMU recording with exact truth: PREFIX.csv, "
                                             "PREFIX.truth.csv, PREFIX.body.json (docs/SIMULATOR.md)");
  cmd->add_option("SCENARIO", a->scenario, "Scenario name (--list names them)");
  cmd->add_option("-o,--output", a->prefix, "Output prefix");
  cmd->add_flag("--list", a->list, "List the scenarios, a line each");
  cmd->add_option("--bvh", a->bvh, "Drive the body from this BVH file instead of a scenario");
  cmd->add_option("--bvh-unit", a->bvh_unit, "Length unit of the BVH file: m, cm, mm, inch or asf (CMU ASF units, "
                                             "0.056444 m); default: inferred from the legs' length");
  cmd->add_option("--bvh-up", a->bvh_up, "Up axis of the BVH file: y or z (default: the axis its legs hang along)");
  cmd->add_option("--bvh-start", a->bvh_start,
                  "First BVH frame to use, 0-based (default 0, or 1 when frame 0 is a T-pose)");
  cmd->add_option("--bvh-end", a->bvh_end, "Drop the BVH frames from this one on, 0-based (default: keep all)");
  cmd->add_option("--seed", a->seed, "Seed of every random stream (default 1)");
  cmd->add_option("--rate", a->rate_hz, "Sample rate, Hz (default 100)");
  cmd->add_option("--duration", a->duration_s, "Length in seconds (default: the scenario's own)");
  cmd->add_option("--noise", a->noise, "Sensor errors: ideal, mems or consumer (default ideal)");
  cmd->add_option("--radius", a->radius_m, "walk-circle radius, m (default 10)");
  cmd->add_option("--count", a->count, "Number of jumps, squats or hops (default: the scenario's own, --list)");
  cmd->add_option("--speed", a->speed_mps, "run: speed once under way, 2.5 to 5 m/s (default 3)");
  cmd->add_flag("--no-mountings", a->no_mountings, "Leave the sensor mountings out of the body file");
  cmd->add_option("--length-error-sd", a->length_error_sd_m,
                  "Tape-measure error of the body file's lengths, standard deviation in m (default 0.01)");
  cmd->add_flag("--mag-disturbance", a->mag_disturbance, "Bend the magnetic field near the floor");
  cmd->add_option("--drop-rate", a->drop_rate, "Probability that a sample is lost (default 0)");
  cmd->add_option("--jitter", a->jitter_s, "Time-stamp jitter, standard deviation in s (default 0)");
  cmd->add_option("--sampling", a->sampling,
                  "How each acc/gyr reading relates to the motion: mean (its sample interval's mean, as an "
                  "anti-aliased or strapdown-integrating sensor such as Xsens' SDI output gives) or point (the "
                  "motion's value at the instant: content above half the rate aliases)")
      ->capture_default_str();
  cmd->add_option("--recording-format", a->recording_format,
                  "csv (PREFIX.csv, default) or hdf5 (PREFIX.h5: the same recording as binary doubles; docs/FORMATS.md)");
  cmd->add_flag("--force", a->force, "Overwrite existing output files");
  cmd->add_flag("-q,--quiet", a->quiet, "No progress line (there is none anyway where stderr is not a terminal)");
  cmd->callback([a] { run_simulate(*a); });
}

}  // namespace mmocap::cli
