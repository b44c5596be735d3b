#pragma once
// The paper's three experiments (Section III) on the simulator, with seeded trials, and their Tables I-III:
// per-axis RMSE of the root, mean +- standard deviation over the trials, ours beside INT.
//   Table I    walking one lap of a 10 m-radius circle (X, Y)
//   Table II   jumping, vertical and forward (X, Y, Z)
//   Table III  compound: squats, walking about, jumps forward and backward (X, Y, Z)
// and the same for simulations driven by BVH files. Each trial is simulated with the default sensor errors,
// the heel-to-toe roll and the body-length (tape-measure) errors on, and estimated with the whole pipeline
// (orientation filters included). The library computes; the command line prints format_tables().

#include <cstdint>
#include <string>
#include <vector>

#include "mmocap/evaluation/jumps.hpp"
#include "mmocap/evaluation/metrics.hpp"
#include "mmocap/pipeline/estimate.hpp"
#include "mmocap/simulation/sampling.hpp"

namespace mmocap::report {

struct ReproduceOptions {
  int trials = 5;                        // seeded trials per experiment
  std::uint64_t first_seed = 1;          // trial k uses seed first_seed + k
  evaluation::Alignment alignment = evaluation::Alignment::start;
  double rate_hz = 100.0;
  sim::Sampling sampling = sim::Sampling::mean;  // the simulator's readings: interval means or point samples
  std::string noise = "mems";            // the simulator's noise preset
  std::vector<std::string> bvh_files;    // BVH-driven experiments (empty: none)
  bool squats = true;                    // also run the squat scenario to count false jumps
  pipeline::EstimateOptions estimate;    // the pipeline's settings
  // Use the truth's segment orientations instead of the filters' (what the method itself costs, without
  // orientation errors).
  bool truth_orientations = false;
  // run_beyond: only the rows whose motion name contains this text (empty: every row).
  std::string beyond_only;
};

struct Trial {
  std::uint64_t seed = 0;
  evaluation::Metrics ours;
  evaluation::Metrics integration;
  evaluation::Metrics zupt;              // the chain re-anchored on the feet (not in the paper)
  evaluation::JumpCounts jumps;
  double seconds = 0.0;                  // simulated duration
};

struct Experiment {
  std::string title;                     // "Table I: walking, one lap of a 10 m-radius circle"
  std::string scenario;                  // the simulator's scenario name, or the BVH file
  int axes = 3;                          // 2: X, Y only (Table I)
  std::vector<Trial> trials;
  std::string skipped;                   // why it could not run (a BVH file the simulator cannot drive yet)
};

// "Beyond the paper" (issue 12): every motion class the paper does not test, one row each: the simulator's
// scenarios (walk-backward, side-step, figure-eight, start-stop, run, hops, hop-one-leg, skip, jumping-jacks,
// jump-rope) and the shared real CMU clips (walks 16_15 and 131_01, runs 16_35 and 09_03, jump 16_06, hop 83_45)
// driving the simulator, each with Est+ZUPT (the default method), the paper's method (Est) and INT, and the
// issue's targets beside: horizontal RMSE <= 0.10 m for jumps, hops, jacks and rope; <= 0.15 m for walks and
// runs up to 10 m, 1.5 % of the distance beyond; vertical <= 0.05 m; INT at least 5 times worse than Est+ZUPT.
enum class MotionClass { walk, jump };

struct BeyondRow {
  std::string motion;        // "run (scenario)", "run 16_35 (CMU)"
  MotionClass kind = MotionClass::walk;
  std::vector<Trial> trials;
  std::string skipped;       // why it could not run
};

// The horizontal target for a class and a distance travelled (m).
double beyond_target_horizontal_m(MotionClass kind, double distance_m);
inline constexpr double kBeyondTargetVertical_m = 0.05;
inline constexpr double kBeyondTargetIntRatio = 5.0;

// Runs the rows; the CMU clips are read from bvh_dir (rows of files absent there are skipped; empty: none).
std::vector<BeyondRow> run_beyond(const ReproduceOptions& options, const std::string& bvh_dir);
std::string format_beyond(const std::vector<BeyondRow>& rows, const ReproduceOptions& options);

// Runs every experiment. Throws InputError for an unknown noise preset or a missing BVH file; a BVH file the
// simulator rejects becomes a skipped experiment with the simulator's message.
std::vector<Experiment> run_reproduce(const ReproduceOptions& options);

// The tables in the paper's layout, then support agreement and jump counts per experiment.
std::string format_tables(const std::vector<Experiment>& experiments, const ReproduceOptions& options);

}  // namespace mmocap::report
