#pragma once
// The gap sweep (issue 14, docs/RELIABILITY.md "Bridging a gap"): seeded simulations with one sensor's samples
// cut out (set to NaN, as a lost radio link) for a while, estimated with the gap bridged from the other sensors
// (PipelineParams::bridge_gaps) and without (the filters' held attitudes, as before), beside the same recording
// without the gap. Horizontal end error and RMSE of the root against the truth (alignment: start), metres.
// `mmocap reproduce --gaps` prints it. The library computes; the command line prints format_gap_sweep().

#include <cstdint>
#include <string>
#include <vector>

#include "mmocap/core/segment.hpp"
#include "mmocap/pipeline/estimate.hpp"
#include "mmocap/simulation/sampling.hpp"
#include "mmocap/simulation/scenarios.hpp"

namespace mmocap::report {

struct GapSweepOptions {
  std::vector<sim::Scenario> scenarios = {sim::Scenario::walk_line, sim::Scenario::walk_circle, sim::Scenario::run};
  std::vector<std::uint64_t> seeds = {3, 8, 9};
  std::vector<double> lengths_s = {0.5, 1.0, 2.0, 4.0};
  std::vector<Segment> sensors = {kSegments.begin(), kSegments.end()};
  // Where the gap starts, as a fraction of the recording's duration (the rest of the motion follows it).
  double start_fraction = 0.4;
  sim::Sampling sampling = sim::Sampling::mean;  // the simulator's readings: interval means or point samples
  pipeline::EstimateOptions estimate = zupt();  // the method and its settings; bridge_gaps is set per row
  static pipeline::EstimateOptions zupt() {
    pipeline::EstimateOptions o;
    o.method = pipeline::Method::zupt;  // the command line's default
    return o;
  }
};

struct GapErrors {
  double end_m = 0.0;   // horizontal end error, m
  double rmse_m = 0.0;  // horizontal RMSE, m
};

struct GapCase {
  sim::Scenario scenario{};
  std::uint64_t seed = 0;
  Segment sensor{};
  double length_s = 0.0;
  double start_s = 0.0;
  GapErrors clean;    // the recording without the gap
  GapErrors bridged;  // with the gap, bridged (the default)
  GapErrors held;     // with the gap, bridge_gaps = false (the behaviour before)
};

std::vector<GapCase> run_gap_sweep(const GapSweepOptions& options);

// One row per scenario, sensor and gap length (the seeds' mean and worst), then the summary lines.
std::string format_gap_sweep(const std::vector<GapCase>& cases, const GapSweepOptions& options);

}  // namespace mmocap::report
