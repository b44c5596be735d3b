#include "mmocap/report/gap_sweep.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <map>
#include <tuple>

#include "mmocap/evaluation/metrics.hpp"
#include "mmocap/simulation/simulate.hpp"

namespace mmocap::report {

namespace {

GapErrors errors_of(const sim::Simulation& s, const Recording& rec, const pipeline::EstimateOptions& options) {
  const Trajectory est = pipeline::estimate(rec, s.measured_body, options);
  const evaluation::Metrics m = evaluation::evaluate(est, s.truth);
  return {m.end_error_horizontal_m, m.rmse_horizontal_m};
}

}  // namespace

std::vector<GapCase> run_gap_sweep(const GapSweepOptions& options) {
  std::vector<GapCase> out;
  pipeline::EstimateOptions bridged = options.estimate;
  bridged.params.bridge_gaps = true;
  pipeline::EstimateOptions held = options.estimate;
  held.params.bridge_gaps = false;
  for (sim::Scenario scenario : options.scenarios) {
    for (std::uint64_t seed : options.seeds) {
      sim::SimulationConfig cfg;
      cfg.scenario = scenario;
      cfg.seed = seed;
      cfg.noise = sim::NoisePreset::mems;
      cfg.sampling = options.sampling;
      const sim::Simulation s = sim::simulate(cfg);
      const Recording& clean_rec = s.recording;
      const GapErrors clean = errors_of(s, clean_rec, bridged);
      const double t0 = clean_rec.time_s.front();
      const double start = t0 + options.start_fraction * (clean_rec.time_s.back() - t0);
      for (Segment sensor : options.sensors) {
        for (double length : options.lengths_s) {
          Recording rec = clean_rec;
          auto& samples = rec.find(name(sensor))->samples;
          for (std::size_t i = 0; i < rec.size(); ++i) {
            if (rec.time_s[i] >= start && rec.time_s[i] < start + length) samples[i] = ImuSample{};
          }
          out.push_back({scenario, seed, sensor, length, start, clean, errors_of(s, rec, bridged),
                         errors_of(s, rec, held)});
        }
      }
    }
  }
  return out;
}

std::string format_gap_sweep(const std::vector<GapCase>& cases, const GapSweepOptions& options) {
  std::string seeds;
  for (std::uint64_t s : options.seeds) seeds += (seeds.empty() ? "" : ", ") + std::to_string(s);
  std::string out = fmt::format(
      "Gap sweep: one sensor's samples cut out from {:.0f} % of each recording's duration; MEMS noise ({}), seeds {}; "
      "method {}; horizontal end error and RMSE (m), mean over the seeds (worst seed's end error in brackets).\n"
      "bridged: the gap carried by the other sensors (default); held: the filters' attitudes held, as before.\n\n",
      100.0 * options.start_fraction,
      sim::description(options.sampling), seeds,
      options.estimate.method == pipeline::Method::zupt ? "zupt" : options.estimate.method == pipeline::Method::paper
                                                                       ? "paper"
                                                                       : "int");
  out += fmt::format("| {:<12} | {:<7} | {:>5} | {:>15} | {:>15} | {:>15} | {:>6} | {:>6} | {:>6} |\n", "scenario",
                     "sensor", "gap s", "end clean", "end bridged", "end held", "rmse c", "rmse b", "rmse h");
  out += "| --- | --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: |\n";
  using Key = std::tuple<int, int, double>;
  std::map<Key, std::vector<const GapCase*>> rows;
  for (const GapCase& c : cases) {
    rows[{static_cast<int>(c.scenario), static_cast<int>(c.sensor), c.length_s}].push_back(&c);
  }
  double worst_vs_held = -1e9;
  const GapCase* worst_case = nullptr;
  int better = 0, worse = 0, worse_5cm = 0;  // bridged above held; by more than 5 cm
  for (const auto& [key, group] : rows) {
    GapErrors mc, mb, mh;
    double wc = 0, wb = 0, wh = 0;
    for (const GapCase* c : group) {
      mc.end_m += c->clean.end_m;
      mb.end_m += c->bridged.end_m;
      mh.end_m += c->held.end_m;
      mc.rmse_m += c->clean.rmse_m;
      mb.rmse_m += c->bridged.rmse_m;
      mh.rmse_m += c->held.rmse_m;
      wc = std::max(wc, c->clean.end_m);
      wb = std::max(wb, c->bridged.end_m);
      wh = std::max(wh, c->held.end_m);
      const double d = c->bridged.end_m - c->held.end_m;
      (d <= 0 ? better : worse) += 1;
      if (d > 0.05) ++worse_5cm;
      if (d > worst_vs_held) {
        worst_vs_held = d;
        worst_case = c;
      }
    }
    const double n = static_cast<double>(group.size());
    const GapCase& c = *group.front();
    out += fmt::format("| {:<12} | {:<7} | {:>5.1f} | {:>6.3f} ({:.3f}) | {:>6.3f} ({:.3f}) | {:>6.3f} ({:.3f}) | "
                       "{:>6.3f} | {:>6.3f} | {:>6.3f} |\n",
                       sim::name(c.scenario), name(c.sensor), c.length_s, mc.end_m / n, wc, mb.end_m / n, wb,
                       mh.end_m / n, wh, mc.rmse_m / n, mb.rmse_m / n, mh.rmse_m / n);
  }
  // Mean end errors per kind of sensor (feet, thighs and shanks, pelvis, all): clean, bridged, held, count.
  const std::array<const char*, 4> labels = {"feet", "thighs and shanks", "pelvis", "all"};
  std::array<std::array<double, 4>, 4> sums{};
  for (const GapCase& c : cases) {
    for (std::size_t k : {std::size_t{is_foot(c.sensor) ? 0u : c.sensor == Segment::pelvis ? 2u : 1u}, std::size_t{3}}) {
      sums[k][0] += c.clean.end_m;
      sums[k][1] += c.bridged.end_m;
      sums[k][2] += c.held.end_m;
      sums[k][3] += 1.0;
    }
  }
  out += "\nmean end error (m), clean / bridged / held:";
  for (std::size_t k = 0; k < labels.size(); ++k) {
    const auto& m = sums[k];
    if (m[3] > 0) out += fmt::format(" {} {:.3f} / {:.3f} / {:.3f};", labels[k], m[0] / m[3], m[1] / m[3], m[2] / m[3]);
  }
  out += fmt::format("\n{} cases: bridged end error <= held in {}, above in {} (by more than 5 cm in {})", cases.size(),
                     better, worse, worse_5cm);
  if (worst_case != nullptr) {
    out += fmt::format("; largest excess over held {:+.3f} m ({} seed {} {} {:.1f} s)", worst_vs_held,
                       sim::name(worst_case->scenario), worst_case->seed, name(worst_case->sensor),
                       worst_case->length_s);
  }
  out += "\n";
  return out;
}

}  // namespace mmocap::report
