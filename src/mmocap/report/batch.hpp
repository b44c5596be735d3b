#pragma once
// Many recordings at once (`mmocap batch`, and mmocap.batch in Python, which runs the same job on the workers of
// a dask.distributed cluster; docs/SDK.md, "Many recordings"): one recording's job (read it, estimate it as
// `mmocap estimate` does, pipeline/estimate_recording.hpp, write NAME.traj.csv, evaluate it against
// NAME.truth.csv where that exists) and a pool of threads that runs the jobs on all cores. A failed job is a row
// with its error; the other jobs go on. Units: seconds and metres.

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "mmocap/core/progress.hpp"
#include "mmocap/pipeline/estimate.hpp"

namespace mmocap::report {

struct BatchJob {
  std::string name;       // NAME: the recording's file name without ".csv" (a folder's name for Xsens MT exports)
  std::string recording;  // any format read_recording_input guesses from the path alone
  std::string body;       // NAME.body.json beside it, or the one body file given for all
  std::string truth;      // NAME.truth.csv beside it where that exists; empty: no evaluation
  std::string output;     // OUT_DIR/NAME.traj.csv; empty: nothing written
};

// The job for one recording: its body file is `body` where that is not empty, else NAME.body.json beside it;
// NAME.truth.csv beside it is its truth where it exists; OUT_DIR/NAME.traj.csv its output (none when out_dir is
// empty).
BatchJob make_batch_job(const std::string& recording, const std::string& body, const std::string& out_dir);

struct BatchRow {
  std::string name;  // the job's NAME
  bool ok = false;   // false: `error` says why
  std::string error;
  std::size_t samples = 0;
  double duration_s = 0;  // last minus first sample time, s
  double distance_m = 0;  // horizontal path length of the estimated root (the feet alone: of the first foot), m
  // Against the truth (aligned at the start, as `mmocap evaluate` does by default), m; none without a truth.
  std::optional<double> rmse_horizontal_m, rmse_3d_m, end_error_m;
  std::vector<std::string> warnings;  // degraded data, calibrated mountings, the heading fallback: one each
};

// One job; never throws for a bad recording, body or truth: the row says what went wrong. With an output it is
// written (refused where it exists and !force).
BatchRow run_batch_job(const BatchJob& job, const pipeline::EstimateOptions& options, bool force);

// Every job on `threads` threads (0: one per core), rows in the jobs' order. `progress` counts finished jobs
// (stage "estimating", one unit per recording) and is driven from the calling thread only; options.progress is
// ignored (the jobs run without one).
std::vector<BatchRow> run_batch(const std::vector<BatchJob>& jobs, const pipeline::EstimateOptions& options,
                                bool force, unsigned threads, Progress& progress);

// One row per recording: name,status,samples,duration_s,distance_m,rmse_horizontal_m,rmse_3d_m,end_error_m,
// warnings,error (a field is empty where it is not known; text fields quoted; warnings joined by "; ").
void write_batch_summary_csv(const std::vector<BatchRow>& rows, const std::string& path, bool force);

}  // namespace mmocap::report
