// mmocap reproduce: the paper's Tables I-III (and BVH-driven walks) from seeded simulations.

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <filesystem>

#include "commands.hpp"
#include "estimate_flags.hpp"
#include "mmocap/core/error.hpp"
#include "mmocap/report/reproduce.hpp"

namespace mmocap::cli {

namespace {

struct ReproduceConfig {
  int trials = 5;
  std::uint64_t seed = 1;
  std::string align = "start";
  std::string noise = "mems";
  double rate_hz = 100.0;
  std::string bvh_dir;
  bool no_bvh = false;
  bool smooth = false;
  bool truth_orientations = false;
  bool acc_compensation = false;
  std::vector<std::string> params;  // NAME=VALUE
};

void run_reproduce_command(const ReproduceConfig& c) {
  report::ReproduceOptions o;
  o.trials = c.trials;
  o.first_seed = c.seed;
  o.noise = c.noise;
  o.rate_hz = c.rate_hz;
  o.alignment = *evaluation::find_alignment(c.align);
  o.estimate.smooth_orientation = c.smooth;
  o.truth_orientations = c.truth_orientations;
  o.estimate.params.acc_compensation = c.acc_compensation;
  for (const std::string& p : c.params) apply_param(o.estimate, p, "--param");
  if (!c.no_bvh) {
    const std::string dir = c.bvh_dir.empty() ? std::string(MMOCAP_DEFAULT_BVH_DIR) : c.bvh_dir;
    if (!std::filesystem::is_directory(dir)) {
      if (!c.bvh_dir.empty()) throw InputError(dir + ": not a directory (--bvh-dir)");
    } else {
      for (const auto& e : std::filesystem::directory_iterator(dir)) {
        if (e.path().extension() == ".bvh") o.bvh_files.push_back(e.path().string());
      }
      std::sort(o.bvh_files.begin(), o.bvh_files.end());
    }
  }
  const auto t0 = std::chrono::steady_clock::now();
  const auto experiments = report::run_reproduce(o);
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  fmt::print("{}", report::format_tables(experiments, o));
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
  cmd->add_option("--bvh-dir", c->bvh_dir, "Folder of BVH files for BVH-driven experiments (default: the shared data)");
  cmd->add_flag("--no-bvh", c->no_bvh, "Skip the BVH-driven experiments");
  cmd->add_flag("--smooth-orientation", c->smooth, "Offline forward-backward orientation smoother");
  cmd->add_flag("--truth-orientation", c->truth_orientations,
                "Use the simulator's true segment orientations (the method's own error, without the filters')");
  cmd->add_flag("--acc-compensation", c->acc_compensation,
                "Remove each sensor's own acceleration (from the chain) before its orientation filter (docs/METHOD.md)");
  cmd->add_option("--param", c->params, kParamHelp);
  cmd->callback([c] { run_reproduce_command(*c); });
}

}  // namespace mmocap::cli
