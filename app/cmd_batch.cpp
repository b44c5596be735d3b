// mmocap batch REC... -o OUT_DIR [--body BODY.json] [--threads N]: every recording estimated as `estimate` does
// it, on a pool of threads (one per core), into OUT_DIR/NAME.traj.csv, with OUT_DIR/summary.csv. A recording that
// fails is reported and the others go on (report/batch.hpp); the exit code is 1 when any failed.

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <set>
#include <thread>

#include "commands.hpp"
#include "estimate_flags.hpp"
#include "mmocap/core/error.hpp"
#include "mmocap/io/output_file.hpp"
#include "mmocap/pipeline/estimate_recording.hpp"
#include "mmocap/report/batch.hpp"
#include "terminal_progress.hpp"

namespace mmocap::cli {

namespace {

struct BatchConfig {
  std::vector<std::string> recordings;
  std::string out_dir;
  std::string body;
  std::string method = "zupt";
  unsigned threads = 0;
  bool force = false;
  bool quiet = false;
  EstimateFlags flags;
};

void run_batch(const BatchConfig& c) {
  pipeline::EstimateOptions opt = c.flags.options();  // a bad --param is refused before any reading
  opt.method = *pipeline::find_method(c.method);      // CLI11 checked the name
  std::vector<report::BatchJob> jobs;
  std::set<std::string> names;
  for (const auto& r : c.recordings) {
    jobs.push_back(report::make_batch_job(r, c.body, c.out_dir));
    if (!names.insert(jobs.back().name).second) {
      throw InputError(r + ": another recording is also named '" + jobs.back().name + "' (both would write " +
                       jobs.back().output + ")");
    }
  }
  const std::string summary = (std::filesystem::path(c.out_dir) / "summary.csv").string();
  if (std::filesystem::exists(c.out_dir) && !std::filesystem::is_directory(c.out_dir)) {
    throw InputError(c.out_dir + ": exists and is not a folder");
  }
  // Refuse before the work, not after.
  check_can_write(summary, c.force);
  for (const auto& j : jobs) check_can_write(j.output, c.force);
  std::filesystem::create_directories(c.out_dir);

  const unsigned threads = static_cast<unsigned>(std::min<std::size_t>(
      c.threads == 0 ? std::max(1u, std::thread::hardware_concurrency()) : c.threads, jobs.size()));
  Progress progress = make_terminal_progress(c.quiet);
  const auto t0 = std::chrono::steady_clock::now();
  const auto rows = report::run_batch(jobs, opt, c.force, threads, progress);
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  report::write_batch_summary_csv(rows, summary, c.force);
  std::size_t failed = 0;
  for (const auto& r : rows) {
    if (r.ok) continue;
    ++failed;
    fmt::print(stderr, "batch: {} failed: {}\n", r.name, r.error);
  }
  fmt::print("batch: {} recordings, {} failed, {:.2f} s on {} threads; wrote {}\n", rows.size(), failed, wall_s,
             threads, summary);
  if (failed > 0) {
    throw InputError(fmt::format("batch: {} of {} recordings failed (their rows in {} say why)", failed,
                                 rows.size(), summary));
  }
}

}  // namespace

void add_batch_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("batch", "Estimate many recordings on all cores: OUT_DIR/NAME.traj.csv each and "
                                          "OUT_DIR/summary.csv (duration, distance, errors where NAME.truth.csv "
                                          "exists, warnings); a failed recording does not stop the others");
  auto c = std::make_shared<BatchConfig>();
  cmd->add_option("REC", c->recordings,
                  "Recordings (NAME.csv, or any file or folder estimate reads without --sensors); NAME.body.json "
                  "beside each unless --body")
      ->required();
  cmd->add_option("-o,--output", c->out_dir, "Folder for the trajectories and summary.csv (made if missing)")
      ->required();
  cmd->add_option("--body", c->body, "One body file for every recording");
  cmd->add_option("--method", c->method, "zupt, paper or int, as for estimate")
      ->check(CLI::IsMember({"paper", "int", "zupt"}))
      ->capture_default_str();
  cmd->add_option("--threads", c->threads, "Threads (0: one per core)")
      ->check(CLI::Range(0u, 1024u))
      ->capture_default_str();
  cmd->add_flag("--force", c->force, "Overwrite outputs that exist");
  cmd->add_flag("-q,--quiet", c->quiet, "No progress line (there is none anyway where stderr is not a terminal)");
  add_estimate_flags(cmd, c->flags);
  cmd->callback([c] { run_batch(*c); });
}

}  // namespace mmocap::cli
