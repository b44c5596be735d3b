// mmocap reproduce: the paper's Tables I-III (and BVH-driven walks) from seeded simulations.

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <filesystem>

#include "commands.hpp"
#include "estimate_flags.hpp"
#include "mmocap/core/error.hpp"
#include "mmocap/report/gap_sweep.hpp"
#include "mmocap/report/reproduce.hpp"

namespace mmocap::cli {

namespace {

struct ReproduceConfig {
  int trials = 5;
  std::uint64_t seed = 1;
  std::string align = "start";
  std::string noise = "mems";
  double rate_hz = 100.0;
  std::string sampling = "mean";
  std::string bvh_dir;
  bool no_bvh = false;
  bool beyond = false;
  std::string beyond_only;
  bool smooth = false;
  bool truth_orientations = false;
  bool acc_compensation = false;
  std::vector<std::string> params;  // NAME=VALUE
  bool gaps = false;
  report::GapSweepOptions gap;
  std::vector<std::string> gap_scenarios = {"walk-line", "walk-circle", "run"};
  std::vector<std::string> gap_sensors;
};

// `mmocap reproduce --gaps`: the gap sweep alone.
void run_gap_sweep_command(ReproduceConfig c) {
  c.gap.scenarios.clear();
  for (const std::string& n : c.gap_scenarios) {
    const auto s = sim::find_scenario(n);
    if (!s) throw InputError("--gap-scenarios: unknown scenario '" + n + "' (see `mmocap simulate --help`)");
    c.gap.scenarios.push_back(*s);
  }
  if (!c.gap_sensors.empty()) {
    c.gap.sensors.clear();
    for (const std::string& n : c.gap_sensors) {
      const auto s = find_segment(n);
      if (!s) throw InputError("--gap-sensors: unknown sensor '" + n + "' (pelvis, thigh_l, ..., foot_r expected)");
      c.gap.sensors.push_back(*s);
    }
  }
  c.gap.sampling = *sim::find_sampling(c.sampling);
  for (const std::string& p : c.params) apply_param(c.gap.estimate, p, "--param");
  const auto t0 = std::chrono::steady_clock::now();
  fmt::print("{}", report::format_gap_sweep(report::run_gap_sweep(c.gap), c.gap));
  fmt::print("\n({:.1f} s)\n", std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
}

void run_reproduce_command(const ReproduceConfig& c) {
  if (c.gaps) {
    run_gap_sweep_command(c);
    return;
  }
  report::ReproduceOptions o;
  o.trials = c.trials;
  o.first_seed = c.seed;
  o.noise = c.noise;
  o.rate_hz = c.rate_hz;
  o.sampling = *sim::find_sampling(c.sampling);
  o.alignment = *evaluation::find_alignment(c.align);
  o.estimate.smooth_orientation = c.smooth;
  o.truth_orientations = c.truth_orientations;
  o.beyond_only = c.beyond_only;
  o.estimate.params.acc_compensation = c.acc_compensation;
  for (const std::string& p : c.params) apply_param(o.estimate, p, "--param");
  // The shared clips feed the "beyond the paper" table; a folder given with --bvh-dir also gets the paper's
  // per-axis layout, a section per file.
  const std::string shared_dir = std::string(MMOCAP_DEFAULT_BVH_DIR);
  if (!c.no_bvh && !c.bvh_dir.empty() && !c.beyond) {
    if (!std::filesystem::is_directory(c.bvh_dir)) throw InputError(c.bvh_dir + ": not a directory (--bvh-dir)");
    for (const auto& e : std::filesystem::directory_iterator(c.bvh_dir)) {
      if (e.path().extension() == ".bvh") o.bvh_files.push_back(e.path().string());
    }
    std::sort(o.bvh_files.begin(), o.bvh_files.end());
  }
  const std::string beyond_dir = c.no_bvh || !std::filesystem::is_directory(shared_dir) ? std::string() : shared_dir;
  const auto t0 = std::chrono::steady_clock::now();
  if (!c.beyond) fmt::print("{}", report::format_tables(report::run_reproduce(o), o));
  fmt::print("{}", report::format_beyond(report::run_beyond(o, beyond_dir), o));
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  fmt::print("\n({:.1f} s)\n", secs);
}

}  // namespace

void add_reproduce_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("reproduce", "Run the paper's experiments on the simulator (seeded trials) and "
                                              "print Tables I-III: RMSE per axis, ours and INT");
  auto c = std::make_shared<ReproduceConfig>();
  cmd->add_option("--trials", c->trials, "Seeded trials per experiment")->check(CLI::Range(1, 100))->capture_default_str();
  cmd->add_option("--seed", c->seed, "Seed of the first trial (trial k uses seed + k)")->capture_default_str();
  cmd->add_option("--align", c->align, "Alignment onto the truth: none, start or start+yaw")
      ->check(CLI::IsMember({"none", "start", "start+yaw"}))
      ->capture_default_str();
  cmd->add_option("--noise", c->noise, "Simulator noise preset: ideal, mems or consumer")->capture_default_str();
  cmd->add_option("--rate", c->rate_hz, "Sampling rate, Hz")->check(CLI::Range(20.0, 2000.0))->capture_default_str();
  cmd->add_option("--sampling", c->sampling,
                  "Simulated acc/gyr readings: mean (each sample interval's mean, as an anti-aliased or "
                  "strapdown-integrating sensor gives) or point (point samples, which alias)")
      ->check(CLI::IsMember({"mean", "point"}))
      ->capture_default_str();
  cmd->add_option("--bvh-dir", c->bvh_dir,
                  "Folder of BVH files, each run in the paper's layout as well (the shared CMU clips are always in "
                  "the table beyond the paper)");
  cmd->add_flag("--no-bvh", c->no_bvh, "Skip the BVH-driven experiments");
  cmd->add_flag("--beyond", c->beyond,
                "Only the table \"beyond the paper\": runs, backward and side steps, hops, jacks, jump rope, "
                "figure-eight, start-stop and the shared CMU clips, with the issue's targets");
  cmd->add_option("--motion", c->beyond_only,
                  "Only the rows of the table beyond the paper whose motion contains this text (e.g. \"CMU\", "
                  "\"run\")");
  cmd->add_flag("--smooth-orientation", c->smooth, "Offline forward-backward orientation smoother");
  cmd->add_flag("--truth-orientation", c->truth_orientations,
                "Use the simulator's true segment orientations (the method's own error, without the filters')");
  cmd->add_flag("--acc-compensation", c->acc_compensation,
                "Remove each sensor's own acceleration (from the chain) before its orientation filter (docs/METHOD.md)");
  cmd->add_option("--param", c->params, kParamHelp);
  cmd->add_flag("--gaps", c->gaps,
                "Only the gap sweep: one sensor cut out for a while, bridged from the others vs held as before vs "
                "no gap (docs/RELIABILITY.md)");
  cmd->add_option("--gap-scenarios", c->gap_scenarios, "Scenarios of the gap sweep")->capture_default_str();
  cmd->add_option("--gap-seeds", c->gap.seeds, "Seeds of the gap sweep")->capture_default_str();
  cmd->add_option("--gap-lengths", c->gap.lengths_s, "Gap lengths of the gap sweep, s")
      ->check(CLI::Range(0.01, 60.0))
      ->capture_default_str();
  cmd->add_option("--gap-sensors", c->gap_sensors, "Sensors of the gap sweep (default: all seven)");
  cmd->callback([c] { run_reproduce_command(*c); });
}

}  // namespace mmocap::cli
