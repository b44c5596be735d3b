#include "mmocap/report/reproduce.hpp"

#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <optional>

#include "mmocap/core/error.hpp"
#include "mmocap/core/statistics.hpp"
#include "mmocap/simulation/simulate.hpp"

namespace mmocap::report {

namespace {

Trial run_trial(const sim::SimulationConfig& cfg, const ReproduceOptions& o) {
  const sim::Simulation s = sim::simulate(cfg);
  pipeline::EstimatePair est;
  if (o.truth_orientations && s.truth.has_orientations() && s.truth.size() == s.recording.size()) {
    std::vector<kinematics::Orientations> q_WB(s.truth.size());
    for (std::size_t i = 0; i < q_WB.size(); ++i) {
      for (std::size_t k = 0; k < kSegmentCount; ++k) q_WB[i][k] = s.truth.q_WB[k][i];
    }
    est = pipeline::estimate_both_with_orientations(s.recording, s.measured_body, q_WB, o.estimate);
  } else {
    est = pipeline::estimate_both(s.recording, s.measured_body, o.estimate);
  }
  Trial t;
  t.seed = cfg.seed;
  t.ours = evaluation::evaluate(est.paper, s.truth, o.alignment);
  t.integration = evaluation::evaluate(est.int_baseline, s.truth, o.alignment);
  t.zupt = evaluation::evaluate(est.zupt, s.truth, o.alignment);
  t.jumps = evaluation::match_jumps(est.paper, s.truth);
  t.seconds = s.recording.time_s.empty() ? 0.0 : s.recording.time_s.back() - s.recording.time_s.front();
  return t;
}

Experiment run_experiment(std::string title, std::string label, int axes, sim::SimulationConfig cfg,
                          const ReproduceOptions& o) {
  Experiment e{std::move(title), std::move(label), axes, {}, {}};
  for (int k = 0; k < o.trials; ++k) {
    cfg.seed = o.first_seed + static_cast<std::uint64_t>(k);
    e.trials.push_back(run_trial(cfg, o));
  }
  return e;
}

}  // namespace

std::vector<Experiment> run_reproduce(const ReproduceOptions& o) {
  const auto noise = sim::find_noise_preset(o.noise);
  if (!noise) throw InputError("--noise: unknown preset '" + o.noise + "' (expected ideal, mems or consumer)");
  sim::SimulationConfig base;
  base.rate_hz = o.rate_hz;
  base.sampling = o.sampling;
  base.noise = *noise;
  std::vector<Experiment> out;
  auto scenario = [&](sim::Scenario s) {
    sim::SimulationConfig c = base;
    c.scenario = s;
    return c;
  };
  sim::SimulationConfig circle = scenario(sim::Scenario::walk_circle);
  circle.options.radius_m = 10.0;
  out.push_back(run_experiment("Table I: walking, one lap of a 10 m-radius circle", "walk-circle", 2, circle, o));
  out.push_back(run_experiment("Table II (a): jumping, vertical", "jump-vertical", 3, scenario(sim::Scenario::jump_vertical), o));
  out.push_back(run_experiment("Table II (b): jumping, forward", "jump-forward", 3, scenario(sim::Scenario::jump_forward), o));
  out.push_back(run_experiment("Table III: compound (squats, walking about, jumps forward and backward)", "compound", 3,
                               scenario(sim::Scenario::compound), o));
  if (o.squats) out.push_back(run_experiment("Squats (no jump may be detected)", "squat", 3, scenario(sim::Scenario::squat), o));
  for (const std::string& path : o.bvh_files) {
    if (!std::filesystem::exists(path)) throw InputError(path + ": no such BVH file");
    sim::SimulationConfig c = base;
    c.bvh_path = path;
    const std::string title = "BVH: " + std::filesystem::path(path).filename().string();
    try {
      out.push_back(run_experiment(title, path, 3, c, o));
    } catch (const InputError& e) {
      out.push_back(Experiment{title, path, 3, {}, e.what()});
    }
  }
  return out;
}

double beyond_target_horizontal_m(MotionClass kind, double distance_m) {
  if (kind == MotionClass::jump) return 0.10;
  return distance_m <= 10.0 ? 0.15 : 0.015 * distance_m;
}

std::vector<BeyondRow> run_beyond(const ReproduceOptions& o, const std::string& bvh_dir) {
  const auto noise = sim::find_noise_preset(o.noise);
  if (!noise) throw InputError("--noise: unknown preset '" + o.noise + "' (expected ideal, mems or consumer)");
  sim::SimulationConfig base;
  base.rate_hz = o.rate_hz;
  base.sampling = o.sampling;
  base.noise = *noise;
  struct Case {
    std::string motion;
    MotionClass kind;
    sim::SimulationConfig cfg;
  };
  std::vector<Case> cases;
  auto scenario = [&](const char* name, sim::Scenario s, MotionClass kind) {
    sim::SimulationConfig c = base;
    c.scenario = s;
    cases.push_back({std::string(name) + " (scenario)", kind, c});
  };
  scenario("walk-backward", sim::Scenario::walk_backward, MotionClass::walk);
  scenario("side-step", sim::Scenario::side_step, MotionClass::walk);
  scenario("figure-eight", sim::Scenario::figure_eight, MotionClass::walk);
  scenario("start-stop", sim::Scenario::start_stop, MotionClass::walk);
  scenario("run", sim::Scenario::run, MotionClass::walk);
  scenario("hops", sim::Scenario::hops, MotionClass::jump);
  scenario("hop-one-leg", sim::Scenario::hop_one_leg, MotionClass::jump);
  scenario("skip", sim::Scenario::skip, MotionClass::jump);
  scenario("jumping-jacks", sim::Scenario::jumping_jacks, MotionClass::jump);
  scenario("jump-rope", sim::Scenario::jump_rope, MotionClass::jump);
  struct ClipCase {
    const char* motion;
    const char* file;
    MotionClass kind;
    std::optional<std::size_t> end_frame;
  };
  // 09_03's last four frames are a capture glitch (SOURCES.txt): the clip ends before them.
  for (const ClipCase& k : {ClipCase{"walk 16_15 (CMU)", "cmu_16_15_walk.bvh", MotionClass::walk, {}},
                            ClipCase{"walk 131_01 (CMU)", "cmu_131_01_start_walk_stop_meters.bvh", MotionClass::walk, {}},
                            ClipCase{"run 16_35 (CMU)", "cmu_16_35_run.bvh", MotionClass::walk, {}},
                            ClipCase{"run 09_03 (CMU)", "cmu_09_03_run.bvh", MotionClass::walk, 125},
                            ClipCase{"jump 16_06 (CMU)", "cmu_16_06_forward_jump.bvh", MotionClass::jump, {}},
                            ClipCase{"hop 83_45 (CMU)", "cmu_83_45_hop_forward.bvh", MotionClass::jump, {}}}) {
    if (bvh_dir.empty()) break;
    sim::SimulationConfig c = base;
    c.bvh_path = (std::filesystem::path(bvh_dir) / k.file).string();
    c.bvh.end_frame = k.end_frame;
    cases.push_back({k.motion, k.kind, c});
  }
  std::vector<BeyondRow> rows;
  for (const Case& c : cases) {
    if (c.motion.find(o.beyond_only) == std::string::npos) continue;
    BeyondRow row{c.motion, c.kind, {}, {}};
    if (!c.cfg.bvh_path.empty() && !std::filesystem::exists(c.cfg.bvh_path)) {
      row.skipped = c.cfg.bvh_path + ": no such file";
      rows.push_back(row);
      continue;
    }
    try {
      row.trials = run_experiment(c.motion, c.motion, 3, c.cfg, o).trials;
    } catch (const InputError& e) {
      row.skipped = e.what();
    }
    rows.push_back(row);
  }
  return rows;
}

std::string format_beyond(const std::vector<BeyondRow>& rows, const ReproduceOptions& o) {
  std::string s;
  auto out = std::back_inserter(s);
  fmt::format_to(out, "\nBeyond the paper (issue 12): RMSE in metres, mean over {} trials (seeds {}..{}), noise {}, "
                      "{} Hz {}, alignment {}\n",
                 o.trials, o.first_seed, o.first_seed + static_cast<std::uint64_t>(o.trials) - 1, o.noise, o.rate_hz,
                 sim::description(o.sampling), evaluation::name(o.alignment));
  fmt::format_to(out, "ZUPT = Est+ZUPT (estimate's default), Est = the paper's method, INT = double integration; "
                      "hor = horizontal; targets: hor <= 0.10 m (jumps, hops, jacks, rope), <= 0.15 m (walks, runs "
                      "up to 10 m, 1.5 % of the distance beyond), vertical <= {:.2f} m, INT >= {:.0f}x ZUPT's hor\n",
                 kBeyondTargetVertical_m, kBeyondTargetIntRatio);
  fmt::format_to(out, "  {:<25} {:>6} | {:>20} {:>6} | {:>20} {:>6} | {:>17} {:>6} | {:>6} {:>5} | {:>5} {:>5} | {}\n",
                 "motion", "dist", "ZUPT X / Y / Z", "hor", "Est X / Y / Z", "hor", "INT X / Y / Z", "hor", "target",
                 "INTx", "supp%", "phas%", "ZUPT meets");
  for (const BeyondRow& r : rows) {
    if (!r.skipped.empty()) {
      fmt::format_to(out, "  {:<25} skipped: {}\n", r.motion, r.skipped);
      continue;
    }
    auto mean = [&](auto get) {
      double sum = 0.0;
      for (const Trial& t : r.trials) sum += get(t);
      return r.trials.empty() ? 0.0 : sum / static_cast<double>(r.trials.size());
    };
    auto axes = [&](const evaluation::Metrics Trial::*m, const char* fmt_axis) {
      return fmt::format(fmt::runtime(fmt_axis), mean([&](const Trial& t) { return (t.*m).rmse_m.x(); }),
                         mean([&](const Trial& t) { return (t.*m).rmse_m.y(); }),
                         mean([&](const Trial& t) { return (t.*m).rmse_m.z(); }));
    };
    auto hor = [&](const evaluation::Metrics Trial::*m) { return mean([&](const Trial& t) { return (t.*m).rmse_horizontal_m; }); };
    auto agreement = [&](auto get) {
      std::vector<double> v;
      for (const Trial& t : r.trials) {
        if (const auto a = get(t)) v.push_back(*a);
      }
      return v.empty() ? std::string("-") : fmt::format("{:.1f}", 100.0 * mean_sd(v).mean);
    };
    const double dist = mean([](const Trial& t) { return t.zupt.distance_m; });
    const double target = beyond_target_horizontal_m(r.kind, dist);
    const double h_z = hor(&Trial::zupt), h_i = hor(&Trial::integration);
    const double v_z = mean([](const Trial& t) { return t.zupt.rmse_m.z(); });
    const double ratio = h_z > 0.0 ? h_i / h_z : 0.0;
    std::string misses;
    if (h_z > target) misses += " hor";
    if (v_z > kBeyondTargetVertical_m) misses += " vert";
    if (ratio < kBeyondTargetIntRatio) misses += " INTx";
    fmt::format_to(out, "  {:<25} {:>5.1f}m | {:>20} {:>6.3f} | {:>20} {:>6.3f} | {:>17} {:>6.2f} | {:>6.3f} {:>5.1f} | "
                        "{:>5} {:>5} | {}\n",
                   r.motion, dist, axes(&Trial::zupt, "{:.3f} {:.3f} {:.3f}"), h_z, axes(&Trial::ours, "{:.3f} {:.3f} {:.3f}"),
                   hor(&Trial::ours), axes(&Trial::integration, "{:.2f} {:.2f} {:.2f}"), h_i, target, ratio,
                   agreement([](const Trial& t) { return t.zupt.support_agreement; }),
                   agreement([](const Trial& t) { return t.zupt.phase_agreement; }), misses.empty() ? "yes" : "no:" + misses);
  }
  return s;
}

std::string format_tables(const std::vector<Experiment>& experiments, const ReproduceOptions& o) {
  std::string s;
  auto out = std::back_inserter(s);
  fmt::format_to(out, "mmocap reproduce: {} seeded trials per experiment (seeds {}..{}), noise {}, {} Hz {}, "
                      "alignment {}\n",
                 o.trials, o.first_seed, o.first_seed + static_cast<std::uint64_t>(o.trials) - 1, o.noise, o.rate_hz,
                 sim::description(o.sampling), evaluation::name(o.alignment));
  fmt::format_to(out, "CoM (root) RMSE, mean +- std over the trials, metres; Est is the paper's method, Est+ZUPT "
                      "the same chain re-anchored on the feet (estimate --method zupt; not in the paper)\n");
  const char* axis_names[] = {"X", "Y", "Z"};
  for (const Experiment& e : experiments) {
    fmt::format_to(out, "\n{}\n", e.title);
    if (!e.skipped.empty()) {
      fmt::format_to(out, "  skipped: {}\n", e.skipped);
      continue;
    }
    fmt::format_to(out, "  {:<5} {:>15} {:>15} {:>17}\n", "Axes", "Est(m)", "INT(m)", "Est+ZUPT(m)");
    for (int a = 0; a < e.axes; ++a) {
      std::vector<double> ours, integ, zupt;
      for (const Trial& t : e.trials) {
        ours.push_back(t.ours.rmse_m[a]);
        integ.push_back(t.integration.rmse_m[a]);
        zupt.push_back(t.zupt.rmse_m[a]);
      }
      const MeanSd mo = mean_sd(ours), mi = mean_sd(integ), mz = mean_sd(zupt);
      fmt::format_to(out, "  {:<5} {:>15} {:>15} {:>17}\n", axis_names[a], fmt::format("{:.3f}+-{:.3f}", mo.mean, mo.sd),
                     fmt::format("{:.2f}+-{:.2f}", mi.mean, mi.sd), fmt::format("{:.3f}+-{:.3f}", mz.mean, mz.sd));
    }
    std::vector<double> hor, end_pct, sup, phase;
    std::size_t jt = 0, jd = 0, jf = 0;
    double secs = 0.0, dist = 0.0;
    for (const Trial& t : e.trials) {
      hor.push_back(t.ours.rmse_horizontal_m);
      end_pct.push_back(t.ours.end_error_percent);
      if (t.ours.support_agreement) sup.push_back(*t.ours.support_agreement);
      if (t.ours.phase_agreement) phase.push_back(*t.ours.phase_agreement);
      jt += t.jumps.truth;
      jd += t.jumps.detected;
      jf += t.jumps.false_jumps;
      secs += t.seconds;
      dist += t.ours.distance_m;
    }
    const MeanSd h = mean_sd(hor), ep = mean_sd(end_pct);
    const double n_trials = static_cast<double>(std::max<std::size_t>(1, e.trials.size()));
    fmt::format_to(out, "  horizontal RMSE {:.3f}+-{:.3f} m; end error {:.2f}+-{:.2f} % of {:.1f} m travelled; {:.1f} s per trial\n",
                   h.mean, h.sd, ep.mean, ep.sd, dist / n_trials, secs / n_trials);
    if (!sup.empty()) {
      const MeanSd sp = mean_sd(sup);
      double worst = 1.0;
      for (double x : sup) worst = std::min(worst, x);
      fmt::format_to(out, "  support leg agrees with the truth on {:.1f} % of walking samples (worst trial {:.1f} %)\n",
                     100.0 * sp.mean, 100.0 * worst);
    }
    if (!phase.empty()) {
      const MeanSd ph = mean_sd(phase);
      fmt::format_to(out, "  phase label agrees with the truth on {:.1f} % of samples\n", 100.0 * ph.mean);
    }
    fmt::format_to(out, "  jumps: {} of {} detected, {} false\n", jd, jt, jf);
  }
  return s;
}

}  // namespace mmocap::report
