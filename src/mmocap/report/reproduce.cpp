#include "mmocap/report/reproduce.hpp"

#include <fmt/format.h>

#include <cmath>
#include <filesystem>

#include "mmocap/core/error.hpp"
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

MeanSd mean_sd(const std::vector<double>& v) {
  MeanSd r;
  if (v.empty()) return r;
  for (double x : v) r.mean += x;
  r.mean /= static_cast<double>(v.size());
  if (v.size() > 1) {
    double ss = 0.0;
    for (double x : v) ss += (x - r.mean) * (x - r.mean);
    r.sd = std::sqrt(ss / static_cast<double>(v.size() - 1));
  }
  return r;
}

std::string format_tables(const std::vector<Experiment>& experiments, const ReproduceOptions& o) {
  std::string s;
  auto out = std::back_inserter(s);
  fmt::format_to(out, "mmocap reproduce: {} seeded trials per experiment (seeds {}..{}), noise {}, {} Hz, "
                      "alignment {}\n",
                 o.trials, o.first_seed, o.first_seed + static_cast<std::uint64_t>(o.trials) - 1, o.noise, o.rate_hz,
                 evaluation::name(o.alignment));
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
