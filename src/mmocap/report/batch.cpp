#include "mmocap/report/batch.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <exception>
#include <filesystem>
#include <mutex>
#include <optional>
#include <thread>

#include "mmocap/core/error.hpp"
#include "mmocap/core/sensor_configuration.hpp"
#include "mmocap/evaluation/metrics.hpp"
#include "mmocap/io/body_json.hpp"
#include "mmocap/io/output_file.hpp"
#include "mmocap/io/recording_input.hpp"
#include "mmocap/io/trajectory_csv.hpp"
#include "mmocap/pipeline/estimate_recording.hpp"

namespace mmocap::report {

namespace fs = std::filesystem;

BatchJob make_batch_job(const std::string& recording, const std::string& body, const std::string& out_dir) {
  fs::path rec(recording);
  if (!rec.has_filename()) rec = rec.parent_path();  // "exports/" names the folder
  std::string name = rec.filename().string();
  if (name.ends_with(".csv")) name.resize(name.size() - 4);
  const std::string beside = (rec.parent_path() / name).string();
  BatchJob job;
  job.name = name;
  job.recording = recording;
  job.body = body.empty() ? beside + ".body.json" : body;
  if (fs::exists(beside + ".truth.csv")) job.truth = beside + ".truth.csv";
  if (!out_dir.empty()) job.output = (fs::path(out_dir) / (name + ".traj.csv")).string();
  return job;
}

namespace {

double horizontal_length(const std::vector<Eigen::Vector3d>& p) {
  double d = 0;
  for (std::size_t i = 1; i < p.size(); ++i) d += (p[i] - p[i - 1]).head<2>().norm();
  return d;
}

}  // namespace

BatchRow run_batch_job(const BatchJob& job, const pipeline::EstimateOptions& options, bool force) {
  BatchRow row;
  row.name = job.name;
  try {
    RecordingInput in;
    in.paths = {job.recording};
    in.format = guess_recording_format(in.paths);
    const Recording rec = read_recording_input(in);
    row.warnings = rec.warnings;
    std::optional<Body> body;
    if (fs::exists(job.body)) {
      body = read_body_json(job.body);
    } else if (find_sensor_set(rec).configuration == SensorConfiguration::full_suit) {
      throw InputError(job.body + ": no such body file (a full suit needs one: NAME.body.json beside the "
                                  "recording, or --body)");
    }
    pipeline::EstimateOptions opt = options;
    opt.progress = nullptr;
    const pipeline::RecordingEstimate est = pipeline::estimate_recording(rec, body ? &*body : nullptr, opt);
    if (est.mountings_calibrated) row.warnings.emplace_back("sensor mountings calibrated from the recording");
    row.warnings.insert(row.warnings.end(), est.warnings.begin(), est.warnings.end());
    const Trajectory& traj = est.trajectory;
    if (!job.output.empty()) write_trajectory_csv(traj, job.output, WriteOptions{force});
    row.samples = traj.size();
    row.duration_s = traj.size() > 1 ? traj.time_s.back() - traj.time_s.front() : 0.0;
    if (traj.has_root()) {
      row.distance_m = horizontal_length(traj.p_W_root);
    } else {
      row.distance_m = horizontal_length(traj.p_W_foot[index(traj.has_foot(Side::left) ? Side::left : Side::right)]);
    }
    if (!job.truth.empty() && traj.has_root()) {
      const evaluation::Metrics m = evaluation::evaluate(traj, read_trajectory_csv(job.truth));
      row.rmse_horizontal_m = m.rmse_horizontal_m;
      row.rmse_3d_m = m.rmse_3d_m;
      row.end_error_m = m.end_error_m;
    }
    row.ok = true;
  } catch (const std::exception& e) {
    row.error = e.what();
  }
  return row;
}

std::vector<BatchRow> run_batch(const std::vector<BatchJob>& jobs, const pipeline::EstimateOptions& options,
                                bool force, unsigned threads, Progress& progress) {
  std::vector<BatchRow> rows(jobs.size());
  const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  const std::size_t n = std::min<std::size_t>(threads == 0 ? cores : threads, std::max<std::size_t>(jobs.size(), 1));
  std::atomic<std::size_t> next{0};
  std::size_t done = 0;  // guarded by `m`
  std::mutex m;
  std::condition_variable finished_one;
  progress.begin("estimating", jobs.size());
  {
    std::vector<std::jthread> pool;
    pool.reserve(n);
    for (std::size_t k = 0; k < n; ++k) {
      pool.emplace_back([&] {
        for (std::size_t i = next++; i < jobs.size(); i = next++) {
          rows[i] = run_batch_job(jobs[i], options, force);  // never throws
          const std::lock_guard lock(m);
          ++done;
          finished_one.notify_one();
        }
      });
    }
    std::unique_lock lock(m);
    while (done < jobs.size()) {
      finished_one.wait(lock);
      progress.set(done);
    }
  }  // the threads join here
  progress.finish();
  return rows;
}

namespace {

std::string csv_field(const std::string& text) {
  std::string out = "\"";
  for (char c : text) {
    if (c == '"') out += '"';
    out += c == '\n' || c == '\r' ? ' ' : c;
  }
  return out + "\"";
}

std::string metres(const std::optional<double>& v) { return v ? fmt::format("{:.4f}", *v) : ""; }

}  // namespace

void write_batch_summary_csv(const std::vector<BatchRow>& rows, const std::string& path, bool force) {
  OutputFile out(path, force);
  out.write("name,status,samples,duration_s,distance_m,rmse_horizontal_m,rmse_3d_m,end_error_m,warnings,error\n");
  for (const BatchRow& r : rows) {
    std::string warnings;
    for (const auto& w : r.warnings) warnings += (warnings.empty() ? "" : "; ") + w;
    fmt::format_to(std::back_inserter(out.buffer()), "{},{},{},{},{},{},{},{},{},{}\n", csv_field(r.name),
                   r.ok ? "ok" : "failed", r.ok ? std::to_string(r.samples) : "",
                   r.ok ? fmt::format("{:.3f}", r.duration_s) : "", r.ok ? fmt::format("{:.3f}", r.distance_m) : "",
                   metres(r.rmse_horizontal_m), metres(r.rmse_3d_m), metres(r.end_error_m), csv_field(warnings),
                   csv_field(r.error));
  }
  out.commit();
}

}  // namespace mmocap::report
